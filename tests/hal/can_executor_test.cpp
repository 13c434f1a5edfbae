// A behavior tree driving a machine over CAN: the executor's machine node runs its
// command through CanMachine and an ECU, and when the ECU falls silent mid-command the
// node fails with "link lost" and the machine's address in the executor's log.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "executor/services.hpp"
#include "executor/xml_loader.hpp"
#include "hal/can/can_machine.hpp"
#include "hal/can/ecu.hpp"
#include "hal/can/in_process_bus.hpp"
#include "hal/scripted_machine.hpp"
#include "site/site_loader.hpp"

namespace tandem::hal::can {
namespace {

using ::testing::HasSubstr;

constexpr const char* kTree =
    "<root BTCPP_format='4' main_tree_to_execute='T'><BehaviorTree ID='T'><Sequence>"
    "<MachineCommand model_name='zx200' record_name='initial_pose' command='change_pose'/>"
    "<MachineCommand model_name='zx200' record_name='initial_pose' command='change_pose'/>"
    "</Sequence></BehaviorTree></root>";

struct CanTree {
  ManualClock clock;
  ScriptedMachine machine{"zx200", clock, 1.0};
  InProcessBus bus;
  std::unique_ptr<CanTransport> controller_end = bus.attach(), ecu_end = bus.attach();
  CanMachine controller{"zx200", *controller_end, clock};
  Ecu ecu{machine, *ecu_end, clock};
  site::Site site = *site::load_site_file("assets/sites/paper_site.json").site;
  executor::ExecutorServices services;
  std::unique_ptr<executor::Tree> tree;
  bool ecu_alive = true;

  CanTree() {
    executor::TreeLoadResult r = executor::load_tree_xml(kTree, "t.xml");
    for (const auto& d : r.diagnostics) ADD_FAILURE() << d.format();
    tree = std::move(r.tree);
    services.site = &site;
    services.machines = {{"zx200", &controller}};
    tree->context().clock = &clock;
    tree->context().services = &services;
  }
  /// Ticks the tree at 10 Hz (the bus at 100 Hz) until it ends or `limit_s` passes.
  executor::NodeStatus run(double limit_s) {
    executor::NodeStatus s = executor::NodeStatus::kRunning;
    for (int k = 0; clock.now() < limit_s; ++k) {
      if (ecu_alive) ecu.step();
      controller.poll();
      if (k % 10 == 0) {
        s = tree->tick();
        if (s != executor::NodeStatus::kRunning) return s;
      }
      clock.advance(0.01);
    }
    return s;
  }
};

TEST(CanExecutor, ATreeRunsItsCommandsOverCan) {
  CanTree t;
  EXPECT_EQ(t.run(10.0), executor::NodeStatus::kSuccess);
  EXPECT_EQ(t.machine.received().size(), 2u);
}

TEST(CanExecutor, ASilentEcuFailsTheTreeWithLinkLostInTheLog) {
  CanTree t;
  (void)t.run(0.5);  // the first command under way
  t.ecu_alive = false;
  EXPECT_EQ(t.run(5.0), executor::NodeStatus::kFailure);
  std::string log;
  for (const std::string& line : t.services.log) log += line + "\n";
  EXPECT_THAT(log, HasSubstr("link lost: no heartbeat from the machine at 0x20"));
}

}  // namespace
}  // namespace tandem::hal::can
