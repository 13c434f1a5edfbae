#include "hal/can/multi_frame.hpp"

namespace tandem::hal::can {
namespace {

constexpr std::uint8_t kBam = 32;
constexpr double kT1_s = 0.75;

}  // namespace

std::vector<CanFrame> segment(const J1939Id& from, const std::vector<std::uint8_t>& message) {
  std::vector<CanFrame> out;
  if (message.size() <= 8 || message.size() > kMaxMessageBytes) return out;
  const auto packets = static_cast<std::uint8_t>((message.size() + 6) / 7);
  J1939Id cm = from;
  cm.pdu_format = kTpConnection;
  CanFrame announce;
  announce.id = encode_id(cm);
  announce.size = 8;
  announce.data = {kBam,
                   static_cast<std::uint8_t>(message.size() & 0xFFu),
                   static_cast<std::uint8_t>(message.size() >> 8),
                   packets,
                   0xFF,
                   0x00,
                   from.pdu_format,
                   0x00};
  out.push_back(announce);
  J1939Id dt = from;
  dt.pdu_format = kTpData;
  for (std::uint8_t p = 0; p < packets; ++p) {
    CanFrame f;
    f.id = encode_id(dt);
    f.size = 8;
    f.data.fill(0xFF);
    f.data[0] = static_cast<std::uint8_t>(p + 1);
    for (std::size_t k = 0; k < 7; ++k) {
      const std::size_t at = static_cast<std::size_t>(p) * 7 + k;
      if (at < message.size()) f.data[k + 1] = message[at];
    }
    out.push_back(f);
  }
  return out;
}

std::optional<Reassembled> Reassembler::feed(const CanFrame& frame, double now_s) {
  if (!frame.extended) return std::nullopt;
  const J1939Id id = decode_id(frame.id);
  if (id.pdu_format != kTpConnection && id.pdu_format != kTpData) return std::nullopt;
  // A message whose packets stopped coming is dropped before this frame is read.
  if (auto it = pending_.find(id.source);
      it != pending_.end() && now_s - it->second.last_s > kT1_s) {
    ++stats_.timed_out;
    pending_.erase(it);
  }
  if (frame.size != 8) {
    ++stats_.malformed;
    return std::nullopt;
  }
  if (id.pdu_format == kTpConnection) {
    const std::size_t size = frame.data[1] | (static_cast<std::size_t>(frame.data[2]) << 8);
    const int packets = frame.data[3];
    if (frame.data[0] != kBam || size <= 8 || size > kMaxMessageBytes ||
        packets != static_cast<int>((size + 6) / 7)) {
      ++stats_.malformed;
      return std::nullopt;
    }
    if (pending_.count(id.source)) ++stats_.interrupted;
    Pending p;
    p.message.source = id.source;
    p.message.destination = id.destination;
    p.message.pdu_format = frame.data[6];
    p.size = size;
    p.packets = packets;
    p.last_s = now_s;
    p.message.bytes.reserve(size);
    pending_[id.source] = std::move(p);
    return std::nullopt;
  }
  const auto it = pending_.find(id.source);
  if (it == pending_.end()) return std::nullopt;  // a packet of nothing announced
  Pending& p = it->second;
  if (frame.data[0] != p.next) {
    ++stats_.out_of_sequence;
    pending_.erase(it);
    return std::nullopt;
  }
  p.last_s = now_s;
  for (std::size_t k = 1; k < 8 && p.message.bytes.size() < p.size; ++k)
    p.message.bytes.push_back(frame.data[k]);
  if (p.next++ < p.packets) return std::nullopt;
  Reassembled done = std::move(p.message);
  pending_.erase(it);
  ++stats_.completed;
  return done;
}

}  // namespace tandem::hal::can
