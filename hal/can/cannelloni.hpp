#pragma once
// CAN frames in UDP as cannelloni (github.com/mguentner/cannelloni) frames them,
// version 2, so that a real cannelloni gateway bridging `can0` interoperates: a 5-byte
// header (version 2, op code 0 = DATA, a sequence number, the frame count as 16 bits
// big-endian), then per frame the 32-bit can_id big-endian as <linux/can.h> has it
// (bit 31 set for a 29-bit identifier), the length, and the data. CAN FD frames (the
// length's top bit) are refused.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hal/can/frame.hpp"

namespace tandem::hal::can {

inline constexpr std::size_t kCannelloniMaxPacket = 1472;  ///< fits one Ethernet frame

[[nodiscard]] std::vector<std::uint8_t> encode_cannelloni(std::uint8_t sequence,
                                                          const std::vector<CanFrame>& frames);

struct CannelloniPacket {
  std::uint8_t sequence = 0;
  std::vector<CanFrame> frames;
};

/// The packet's frames, or nullopt with `error` saying what is wrong with it.
[[nodiscard]] std::optional<CannelloniPacket> decode_cannelloni(const std::uint8_t* bytes,
                                                                std::size_t size,
                                                                std::string& error);

}  // namespace tandem::hal::can
