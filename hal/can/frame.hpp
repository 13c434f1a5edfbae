#pragma once
// A classic CAN frame and the 29-bit J1939-style identifier tandem's messages use:
// priority (0 highest), the PDU format that names the message, the destination address
// (PDU1: every message of tandem is addressed) and the source address.

#include <array>
#include <cstdint>
#include <string>

namespace tandem::hal::can {

struct CanFrame {
  std::uint32_t id = 0;  ///< 29 bits when extended, else 11
  bool extended = true;
  std::uint8_t size = 0;  ///< 0..8 data bytes
  std::array<std::uint8_t, 8> data{};

  [[nodiscard]] bool operator==(const CanFrame&) const = default;
};

struct J1939Id {
  std::uint8_t priority = 6;     ///< 0..7
  std::uint8_t pdu_format = 0;   ///< below 240: addressed (PDU1)
  std::uint8_t destination = 0;  ///< PDU specific: the address it is for
  std::uint8_t source = 0;

  [[nodiscard]] bool operator==(const J1939Id&) const = default;
};

/// priority << 26 | data page 0 | PF << 16 | PS << 8 | SA.
[[nodiscard]] std::uint32_t encode_id(const J1939Id& id);
/// The fields of a 29-bit identifier (bits above 28 are ignored).
[[nodiscard]] J1939Id decode_id(std::uint32_t id);

/// "18EF2001 [8] 01 02 ...": for logs and test messages.
[[nodiscard]] std::string to_string(const CanFrame& frame);

}  // namespace tandem::hal::can
