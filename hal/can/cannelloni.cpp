#include "hal/can/cannelloni.hpp"

namespace tandem::hal::can {
namespace {

constexpr std::uint8_t kVersion = 2;
constexpr std::uint8_t kData = 0;
constexpr std::uint32_t kExtendedFlag = 0x80000000u;
constexpr std::uint32_t kRemoteFlag = 0x40000000u;
constexpr std::uint32_t kErrorFlag = 0x20000000u;

}  // namespace

std::vector<std::uint8_t> encode_cannelloni(std::uint8_t sequence,
                                            const std::vector<CanFrame>& frames) {
  std::vector<std::uint8_t> out = {kVersion, kData, sequence,
                                   static_cast<std::uint8_t>(frames.size() >> 8),
                                   static_cast<std::uint8_t>(frames.size() & 0xFFu)};
  for (const CanFrame& f : frames) {
    const std::uint32_t id = f.extended ? (f.id & 0x1FFFFFFFu) | kExtendedFlag : f.id & 0x7FFu;
    for (int shift = 24; shift >= 0; shift -= 8)
      out.push_back(static_cast<std::uint8_t>((id >> shift) & 0xFFu));
    const std::uint8_t size = f.size > 8 ? 8 : f.size;
    out.push_back(size);
    out.insert(out.end(), f.data.begin(), f.data.begin() + size);
  }
  return out;
}

std::optional<CannelloniPacket> decode_cannelloni(const std::uint8_t* bytes, std::size_t size,
                                                  std::string& error) {
  if (size < 5) {
    error = "a packet of " + std::to_string(size) + " bytes is shorter than the 5-byte header";
    return std::nullopt;
  }
  if (bytes[0] != kVersion) {
    error = "cannelloni version " + std::to_string(bytes[0]) + " (2 is read)";
    return std::nullopt;
  }
  if (bytes[1] != kData) {
    error = "op code " + std::to_string(bytes[1]) + " is not DATA";
    return std::nullopt;
  }
  CannelloniPacket p;
  p.sequence = bytes[2];
  const std::size_t count = (static_cast<std::size_t>(bytes[3]) << 8) | bytes[4];
  std::size_t at = 5;
  for (std::size_t k = 0; k < count; ++k) {
    if (at + 5 > size) {
      error = "frame " + std::to_string(k + 1) + " of " + std::to_string(count) +
              " is cut off after " + std::to_string(size) + " bytes";
      return std::nullopt;
    }
    const std::uint32_t id = (static_cast<std::uint32_t>(bytes[at]) << 24) |
                             (static_cast<std::uint32_t>(bytes[at + 1]) << 16) |
                             (static_cast<std::uint32_t>(bytes[at + 2]) << 8) | bytes[at + 3];
    const std::uint8_t length = bytes[at + 4];
    at += 5;
    if (length & 0x80u) {
      error = "frame " + std::to_string(k + 1) + " is CAN FD, which tandem does not read";
      return std::nullopt;
    }
    if (length > 8) {
      error = "frame " + std::to_string(k + 1) + " claims " + std::to_string(length) + " bytes";
      return std::nullopt;
    }
    if (id & (kRemoteFlag | kErrorFlag)) {
      error = "frame " + std::to_string(k + 1) + " is a remote or error frame";
      return std::nullopt;
    }
    if (at + length > size) {
      error = "frame " + std::to_string(k + 1) + "'s data is cut off";
      return std::nullopt;
    }
    CanFrame f;
    f.extended = (id & kExtendedFlag) != 0;
    f.id = f.extended ? id & 0x1FFFFFFFu : id & 0x7FFu;
    f.size = length;
    for (std::uint8_t b = 0; b < length; ++b) f.data[b] = bytes[at + b];
    at += length;
    p.frames.push_back(f);
  }
  if (at != size) {
    error =
        std::to_string(size - at) + " bytes after the last of " + std::to_string(count) + " frames";
    return std::nullopt;
  }
  return p;
}

}  // namespace tandem::hal::can
