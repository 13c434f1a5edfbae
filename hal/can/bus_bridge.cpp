#include "hal/can/bus_bridge.hpp"

#include <vector>

namespace tandem::hal::can {

BusBridge::BusBridge(InProcessBus& bus, CanTransport& wire)
    : endpoint_(bus.attach()), wire_(wire) {}

void BusBridge::pump() {
  const std::vector<CanFrame> in = wire_.receive();
  if (!in.empty()) (void)endpoint_->send_all(in);
  const std::vector<CanFrame> out = endpoint_->receive();
  if (!out.empty()) (void)wire_.send_all(out);
}

}  // namespace tandem::hal::can
