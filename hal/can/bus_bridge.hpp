#pragma once
// Joins a transport (UDP to another process, SocketCAN) to an in-process bus, as a
// gateway joins two buses: what arrives on the wire goes onto the bus, and what the
// bus's other endpoints send goes out on the wire. The nodes of one process (the ECUs
// behind one twin, the machines of one controller) share one link this way, each on
// its own endpoint and seeing every frame, as on a real bus.

#include <functional>
#include <memory>

#include "hal/can/in_process_bus.hpp"
#include "hal/can/transport.hpp"

namespace tandem::hal::can {

class BusBridge {
 public:
  /// Which of the bus's frames go out on the wire (a gateway's acceptance filter);
  /// unset: all of them.
  using Filter = std::function<bool(const CanFrame&)>;
  /// `bus` and `wire` must outlive the bridge.
  BusBridge(InProcessBus& bus, CanTransport& wire, Filter out = {});
  /// Moves what has arrived on either side to the other; never blocks. Call it often.
  void pump();

 private:
  std::unique_ptr<CanTransport> endpoint_;
  CanTransport& wire_;
  Filter out_;
};

}  // namespace tandem::hal::can
