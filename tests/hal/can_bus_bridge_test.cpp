// A gateway between an in-process bus and a wire: everything both ways, or, with an
// acceptance filter, only the bus's frames the filter passes out onto the wire.

#include <gtest/gtest.h>

#include "hal/can/bus_bridge.hpp"
#include "hal/can/in_process_bus.hpp"

namespace tandem::hal::can {
namespace {

CanFrame to(std::uint8_t destination) {
  CanFrame f;
  f.id = encode_id({6, 0x10, destination, 0x20});
  f.size = 1;
  f.data[0] = destination;
  return f;
}

TEST(BusBridge, CarriesEverythingBothWaysWithoutAFilter) {
  InProcessBus bus, wire_bus;
  const std::unique_ptr<CanTransport> wire = wire_bus.attach(), far = wire_bus.attach();
  BusBridge bridge(bus, *wire);
  const std::unique_ptr<CanTransport> node = bus.attach();
  ASSERT_TRUE(node->send_all({to(0x10), to(0x11)}));
  ASSERT_TRUE(far->send_all({to(0x20)}));
  bridge.pump();
  EXPECT_EQ(far->receive(), (std::vector<CanFrame>{to(0x10), to(0x11)}));
  EXPECT_EQ(node->receive(), (std::vector<CanFrame>{to(0x20)}));
}

TEST(BusBridge, AFilterPassesOnlyItsFramesOut) {
  InProcessBus bus, wire_bus;
  const std::unique_ptr<CanTransport> wire = wire_bus.attach(), far = wire_bus.attach();
  BusBridge bridge(bus, *wire,
                   [](const CanFrame& f) { return decode_id(f.id).destination == 0x11; });
  const std::unique_ptr<CanTransport> node = bus.attach();
  ASSERT_TRUE(node->send_all({to(0x10), to(0x11), to(0x12)}));
  ASSERT_TRUE(far->send_all({to(0x20)}));
  bridge.pump();
  EXPECT_EQ(far->receive(), (std::vector<CanFrame>{to(0x11)}));
  EXPECT_EQ(node->receive(), (std::vector<CanFrame>{to(0x20)})) << "what comes in is not filtered";
}

}  // namespace
}  // namespace tandem::hal::can
