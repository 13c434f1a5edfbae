#pragma once
// Messages over a transport, for one node of the bus (the controller, or one machine's
// ECU): each message protected (hal/can/e2e.hpp) and sent as one frame or, when longer,
// by the multi-frame transport; what arrives for this node is reassembled and checked,
// and only messages that pass reach the caller. Everything rejected is counted.

#include <cstdint>
#include <vector>

#include "hal/can/e2e.hpp"
#include "hal/can/messages.hpp"
#include "hal/can/multi_frame.hpp"
#include "hal/can/transport.hpp"

namespace tandem::hal::can {

struct LinkStats {
  TransportStats transport;
  E2eStats e2e;
  ReassemblyStats reassembly;
  long not_for_us = 0;  ///< frames for another address
  long unknown = 0;     ///< messages the catalog does not have, or of the wrong size
};

struct Incoming {
  std::uint8_t source = 0;
  const DbcMessage* spec = nullptr;
  std::vector<std::uint8_t> bytes;  ///< with the E2E bytes, already checked
};

class MessageLink {
 public:
  /// `transport` must outlive the link.
  MessageLink(CanTransport& transport, std::uint8_t address);

  /// Protects a copy of `message` with this destination's next counter and sends it.
  bool send(const WireMessage& message, std::uint8_t destination);
  /// Several messages at once (one UDP packet where they fit).
  bool send_all(const std::vector<WireMessage>& messages, std::uint8_t destination);
  /// The messages for this node that arrived and passed, oldest first.
  [[nodiscard]] std::vector<Incoming> poll(double now_s);
  /// A node that fell silent starts its counters afresh when it comes back.
  void forget(std::uint8_t source) { e2e_.reset(source); }

  [[nodiscard]] LinkStats stats() const;
  [[nodiscard]] std::uint8_t address() const { return address_; }

 private:
  std::vector<CanFrame> frames_of(const WireMessage& message, std::uint8_t destination);

  CanTransport& transport_;
  std::uint8_t address_;
  std::map<std::pair<std::uint8_t, std::uint8_t>, std::uint8_t> counters_;  // destination, PF
  E2eReceiver e2e_;
  Reassembler reassembler_;
  long not_for_us_ = 0, unknown_ = 0;
};

}  // namespace tandem::hal::can
