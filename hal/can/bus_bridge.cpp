#include "hal/can/bus_bridge.hpp"

#include <utility>
#include <vector>

namespace tandem::hal::can {

BusBridge::BusBridge(InProcessBus& bus, CanTransport& wire, Filter out)
    : endpoint_(bus.attach()), wire_(wire), out_(std::move(out)) {}

void BusBridge::pump() {
  const std::vector<CanFrame> in = wire_.receive();
  if (!in.empty()) (void)endpoint_->send_all(in);
  std::vector<CanFrame> out = endpoint_->receive();
  if (out_) std::erase_if(out, [&](const CanFrame& f) { return !out_(f); });
  if (!out.empty()) (void)wire_.send_all(out);
}

}  // namespace tandem::hal::can
