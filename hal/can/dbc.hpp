#pragma once
// The message catalog as a DBC file (hal/can/tandem.dbc, built into the program) and
// the signal codec that packs and unpacks a message's bytes from it: each signal's
// start bit, length, byte order, sign, factor, offset and range are the DBC's, so the
// file and the code cannot drift apart.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::hal::can {

struct DbcSignal {
  std::string name;
  int start = 0;   ///< the least significant bit (little-endian, "@1")
  int length = 0;  ///< 1..64 bits
  bool is_signed = false;
  double factor = 1, offset = 0;
  double minimum = 0, maximum = 0;
  std::string unit;
};

struct DbcMessage {
  std::uint32_t id = 0;  ///< 29 bits (the DBC's bit 31, extended, taken off)
  std::string name;
  int size = 0;  ///< bytes (above 8: carried by the multi-frame transport)
  std::string sender;
  std::vector<DbcSignal> signals;

  [[nodiscard]] const DbcSignal* signal(std::string_view name) const;
};

struct DbcCatalog {
  std::vector<DbcMessage> messages;
  [[nodiscard]] const DbcMessage* message(std::string_view name) const;
};

struct DbcParse {
  std::optional<DbcCatalog> catalog;  ///< set when there were no errors
  std::vector<std::string> errors;    ///< "line N: ..."
};

/// Reads the subset of DBC tandem's catalog uses (VERSION, NS_, BS_, BU_, BO_, SG_ with
/// little-endian signals, CM_). Anything else, and any malformed line, is an error.
[[nodiscard]] DbcParse parse_dbc(std::string_view text);

/// tandem's own catalog (tandem.dbc as built in).
[[nodiscard]] const DbcCatalog& protocol();
/// The text of tandem.dbc as built in.
[[nodiscard]] std::string_view protocol_text();

using SignalValues = std::map<std::string, double>;

/// Packs the signals into `bytes` (at least the message's size; other bytes kept).
/// A value outside its signal's range, or a signal the message lacks, is the error.
[[nodiscard]] std::optional<std::string> pack(const DbcMessage& message, const SignalValues& values,
                                              std::vector<std::uint8_t>& bytes);
/// Every signal of the message read from `bytes` (physical values); bytes shorter than
/// a signal's end read that signal as absent.
[[nodiscard]] SignalValues unpack(const DbcMessage& message, const std::vector<std::uint8_t>& bytes,
                                  std::size_t offset = 0);

/// The raw bits of one signal, and the signal written back: for records that repeat
/// (WAYPOINT) at an offset in a longer payload.
[[nodiscard]] std::optional<std::string> pack_signal(const DbcSignal& signal, double value,
                                                     std::vector<std::uint8_t>& bytes,
                                                     std::size_t offset = 0);
[[nodiscard]] std::optional<double> unpack_signal(const DbcSignal& signal,
                                                  const std::vector<std::uint8_t>& bytes,
                                                  std::size_t offset = 0);

}  // namespace tandem::hal::can
