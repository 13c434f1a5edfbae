#include "hal/can/link.hpp"

namespace tandem::hal::can {

MessageLink::MessageLink(CanTransport& transport, std::uint8_t address)
    : transport_(transport), address_(address) {}

std::vector<CanFrame> MessageLink::frames_of(const WireMessage& message, std::uint8_t destination) {
  const std::uint8_t pf = pdu_format_of(*message.spec);
  std::vector<std::uint8_t> bytes = message.bytes;
  std::uint8_t& counter = counters_[{destination, pf}];
  protect(bytes, pf, counter);
  counter = static_cast<std::uint8_t>((counter + 1) & 0x0Fu);
  J1939Id id{priority_of(*message.spec), pf, destination, address_};
  if (bytes.size() > 8) return segment(id, bytes);
  CanFrame f;
  f.id = encode_id(id);
  f.size = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), f.data.begin());
  return {f};
}

bool MessageLink::send(const WireMessage& message, std::uint8_t destination) {
  return transport_.send_all(frames_of(message, destination));
}

bool MessageLink::send_all(const std::vector<WireMessage>& messages, std::uint8_t destination) {
  std::vector<CanFrame> frames;
  for (const WireMessage& m : messages) {
    std::vector<CanFrame> more = frames_of(m, destination);
    frames.insert(frames.end(), more.begin(), more.end());
  }
  return transport_.send_all(frames);
}

std::vector<Incoming> MessageLink::poll(double now_s) {
  std::vector<Incoming> out;
  for (const CanFrame& frame : transport_.receive()) {
    if (!frame.extended) {
      ++unknown_;
      continue;
    }
    const J1939Id id = decode_id(frame.id);
    if (id.destination != address_) {
      ++not_for_us_;
      continue;
    }
    Incoming in;
    in.source = id.source;
    std::uint8_t pf = id.pdu_format;
    if (pf == kTpConnection || pf == kTpData) {
      std::optional<Reassembled> done = reassembler_.feed(frame, now_s);
      if (!done) continue;
      pf = done->pdu_format;
      in.bytes = std::move(done->bytes);
    } else {
      in.bytes.assign(frame.data.begin(),
                      frame.data.begin() + std::min<std::uint8_t>(frame.size, 8));
    }
    in.spec = message_with_pdu_format(pf);
    // A fixed-size message must have its size; the variable ones (waypoints, a reason)
    // at least their header and E2E bytes.
    const bool variable =
        in.spec && (in.spec->name == "FOLLOW_WAYPOINTS" || in.spec->name == "COMMAND_REASON");
    if (in.spec == nullptr ||
        (variable ? in.bytes.size() < static_cast<std::size_t>(in.spec->size)
                  : in.bytes.size() != static_cast<std::size_t>(in.spec->size))) {
      ++unknown_;
      continue;
    }
    if (e2e_.check(in.source, pf, in.bytes) != E2eVerdict::kOk) continue;
    out.push_back(std::move(in));
  }
  return out;
}

LinkStats MessageLink::stats() const {
  LinkStats s;
  s.transport = transport_.stats();
  s.e2e = e2e_.stats();
  s.reassembly = reassembler_.stats();
  s.not_for_us = not_for_us_;
  s.unknown = unknown_;
  return s;
}

}  // namespace tandem::hal::can
