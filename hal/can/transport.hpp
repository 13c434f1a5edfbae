#pragma once
// Where CAN frames go: an in-process bus for tests, UDP in cannelloni's framing, or
// SocketCAN. A transport never blocks: send queues or drops (and counts), receive
// returns what has arrived.

#include <cstdint>
#include <string>
#include <vector>

#include "hal/can/frame.hpp"

namespace tandem::hal::can {

struct TransportStats {
  long frames_sent = 0, frames_received = 0;
  long send_errors = 0;     ///< frames the medium would not take
  long receive_errors = 0;  ///< packets or frames that could not be read
  long bytes_sent = 0, bytes_received = 0;
  std::string last_error;
};

class CanTransport {
 public:
  virtual ~CanTransport() = default;
  /// False when the frame could not be handed to the medium (counted).
  virtual bool send(const CanFrame& frame) = 0;
  /// Sends several frames at once where the medium can (one UDP packet).
  virtual bool send_all(const std::vector<CanFrame>& frames) {
    bool ok = true;
    for (const CanFrame& f : frames) ok = send(f) && ok;
    return ok;
  }
  /// Every frame that arrived since the last call, oldest first.
  [[nodiscard]] virtual std::vector<CanFrame> receive() = 0;
  [[nodiscard]] virtual TransportStats stats() const = 0;
};

}  // namespace tandem::hal::can
