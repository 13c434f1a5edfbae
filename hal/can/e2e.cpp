#include "hal/can/e2e.hpp"

namespace tandem::hal::can {
namespace {

std::uint8_t step(std::uint8_t crc, std::uint8_t byte) {
  crc = static_cast<std::uint8_t>(crc ^ byte);
  for (int bit = 0; bit < 8; ++bit) {
    crc = (crc & 0x80u) ? static_cast<std::uint8_t>((crc << 1) ^ 0x1Du)
                        : static_cast<std::uint8_t>(crc << 1);
  }
  return crc;
}

}  // namespace

std::uint8_t crc8_j1850(const std::uint8_t* bytes, std::size_t size,
                        std::optional<std::uint8_t> pdu_format) {
  std::uint8_t crc = 0xFF;
  if (pdu_format) crc = step(crc, *pdu_format);
  for (std::size_t k = 0; k < size; ++k) crc = step(crc, bytes[k]);
  return static_cast<std::uint8_t>(crc ^ 0xFFu);
}

void protect(std::vector<std::uint8_t>& message, std::uint8_t pdu_format, std::uint8_t counter) {
  if (message.size() < 2) message.resize(2, 0);
  std::uint8_t& with_counter = message[message.size() - 2];
  with_counter = static_cast<std::uint8_t>((with_counter & 0xF0u) | (counter & 0x0Fu));
  message.back() = crc8_j1850(message.data(), message.size() - 1, pdu_format);
}

E2eVerdict E2eReceiver::check(std::uint8_t source, std::uint8_t pdu_format,
                              const std::vector<std::uint8_t>& message) {
  if (message.size() < 2) {
    ++stats_.too_short;
    return E2eVerdict::kTooShort;
  }
  if (crc8_j1850(message.data(), message.size() - 1, pdu_format) != message.back()) {
    ++stats_.bad_crc;
    return E2eVerdict::kBadCrc;
  }
  const auto counter = static_cast<std::uint8_t>(message[message.size() - 2] & 0x0Fu);
  const auto key = std::make_pair(source, pdu_format);
  const auto it = last_.find(key);
  if (it != last_.end()) {
    const int delta = (counter - it->second + 16) % 16;
    if (delta == 0) {
      ++stats_.repeated;
      return E2eVerdict::kRepeated;
    }
    if (delta > max_lost_ + 1) {
      ++stats_.stale;
      return E2eVerdict::kStale;
    }
    stats_.lost += delta - 1;
  }
  last_[key] = counter;
  ++stats_.accepted;
  return E2eVerdict::kOk;
}

void E2eReceiver::reset(std::uint8_t source) {
  for (auto it = last_.begin(); it != last_.end();) {
    it = it->first.first == source ? last_.erase(it) : std::next(it);
  }
}

}  // namespace tandem::hal::can
