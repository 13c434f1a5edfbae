#include "hal/can/frame.hpp"

#include <cstdio>

namespace tandem::hal::can {

std::uint32_t encode_id(const J1939Id& id) {
  return (static_cast<std::uint32_t>(id.priority & 0x7u) << 26) |
         (static_cast<std::uint32_t>(id.pdu_format) << 16) |
         (static_cast<std::uint32_t>(id.destination) << 8) | id.source;
}

J1939Id decode_id(std::uint32_t id) {
  J1939Id out;
  out.priority = static_cast<std::uint8_t>((id >> 26) & 0x7u);
  out.pdu_format = static_cast<std::uint8_t>((id >> 16) & 0xFFu);
  out.destination = static_cast<std::uint8_t>((id >> 8) & 0xFFu);
  out.source = static_cast<std::uint8_t>(id & 0xFFu);
  return out;
}

std::string to_string(const CanFrame& frame) {
  char head[32];
  std::snprintf(head, sizeof head, frame.extended ? "%08X [%u]" : "%03X [%u]",
                static_cast<unsigned>(frame.id), static_cast<unsigned>(frame.size));
  std::string out = head;
  for (std::uint8_t k = 0; k < frame.size && k < 8; ++k) {
    char byte[4];
    std::snprintf(byte, sizeof byte, " %02X", static_cast<unsigned>(frame.data[k]));
    out += byte;
  }
  return out;
}

}  // namespace tandem::hal::can
