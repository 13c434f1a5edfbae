#pragma once
// End-to-end protection of every message: a 4-bit rolling counter in the low nibble of
// its second-to-last byte and a CRC-8 (SAE J1850: polynomial 0x1D, initial 0xFF, final
// xor 0xFF) in its last byte, computed over the message's PDU format and every byte
// before the CRC, so a frame delivered under another message's identifier fails too.
// The receiver rejects a corrupted message, a repeated one (the same counter again)
// and a stale one (a counter from before the last accepted), and counts each.

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace tandem::hal::can {

/// CRC-8 SAE J1850 of `bytes[0, size)`, seeded with `pdu_format` first.
[[nodiscard]] std::uint8_t crc8_j1850(const std::uint8_t* bytes, std::size_t size,
                                      std::optional<std::uint8_t> pdu_format = std::nullopt);

/// Writes `counter` (mod 16) and the CRC into the last two bytes of `message` (at least 2).
void protect(std::vector<std::uint8_t>& message, std::uint8_t pdu_format, std::uint8_t counter);

enum class E2eVerdict { kOk, kTooShort, kBadCrc, kRepeated, kStale };

struct E2eStats {
  long accepted = 0, bad_crc = 0, repeated = 0, stale = 0, too_short = 0;
  long lost = 0;  ///< counters skipped between two accepted messages
};

/// One receiver's counters, per sender and message.
class E2eReceiver {
 public:
  /// At most this many messages may be lost between two accepted ones; a counter
  /// further ahead is taken as older than the last one (stale).
  explicit E2eReceiver(int max_lost = 6) : max_lost_(max_lost) {}

  [[nodiscard]] E2eVerdict check(std::uint8_t source, std::uint8_t pdu_format,
                                 const std::vector<std::uint8_t>& message);
  /// Forgets a sender's counters (its link was lost: the next message starts afresh).
  void reset(std::uint8_t source);
  [[nodiscard]] const E2eStats& stats() const { return stats_; }

 private:
  int max_lost_;
  std::map<std::pair<std::uint8_t, std::uint8_t>, std::uint8_t> last_;
  E2eStats stats_;
};

}  // namespace tandem::hal::can
