// A machine over CAN end to end: the controller's CanMachine and an ECU in front of a
// scripted machine, on the in-process bus and over real UDP sockets, on a simulated
// clock. Commands run once and report how they ended with the machine's own words;
// lost, corrupted, repeated and reordered frames and a flooded bus change nothing the
// tree sees; a silent ECU fails the running command as link lost within the bound, and
// a silent controller stops the machine within it.

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hal/can/can_machine.hpp"
#include "hal/can/ecu.hpp"
#include "hal/can/in_process_bus.hpp"
#include "hal/can/udp_transport.hpp"
#include "hal/scripted_machine.hpp"

namespace tandem::hal::can {
namespace {

using ::testing::HasSubstr;

constexpr double kStep = 0.01;

// A transport that loses, corrupts, repeats and reorders what it receives, from a seed.
class FaultyTransport final : public CanTransport {
 public:
  struct Faults {
    double drop = 0, corrupt = 0, repeat = 0, reorder = 0;
  };
  FaultyTransport(CanTransport& inner, Faults faults, std::uint64_t seed)
      : inner_(inner), faults_(faults), random_(seed) {}
  bool send(const CanFrame& f) override { return inner_.send(f); }
  bool send_all(const std::vector<CanFrame>& f) override { return inner_.send_all(f); }
  std::vector<CanFrame> receive() override {
    std::vector<CanFrame> out;
    for (CanFrame f : inner_.receive()) {
      if (chance(faults_.drop)) continue;
      if (chance(faults_.corrupt))
        f.data[random_() % 8] ^= static_cast<std::uint8_t>(1u << (random_() % 8));
      out.push_back(f);
      if (chance(faults_.repeat)) out.push_back(f);
    }
    for (std::size_t k = 1; k < out.size(); ++k) {
      if (chance(faults_.reorder)) std::swap(out[k - 1], out[k]);
    }
    return out;
  }
  TransportStats stats() const override { return inner_.stats(); }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(random_) < p; }
  CanTransport& inner_;
  Faults faults_;
  std::mt19937_64 random_;
};

// The controller and an ECU with a scripted machine (commands take 1 s) on one bus.
struct Rig {
  ManualClock clock;
  ScriptedMachine machine{"zx200", clock, 1.0};
  InProcessBus bus;
  std::unique_ptr<CanTransport> controller_end = bus.attach();
  std::unique_ptr<CanTransport> ecu_end = bus.attach();
  std::unique_ptr<FaultyTransport> controller_faults, ecu_faults;
  std::unique_ptr<CanMachine> controller;
  std::unique_ptr<Ecu> ecu;
  bool ecu_alive = true, controller_alive = true;

  explicit Rig(FaultyTransport::Faults faults = {}, std::uint64_t seed = 1) {
    controller_faults = std::make_unique<FaultyTransport>(*controller_end, faults, seed);
    ecu_faults = std::make_unique<FaultyTransport>(*ecu_end, faults, seed + 1);
    controller = std::make_unique<CanMachine>("zx200", *controller_faults, clock);
    ecu = std::make_unique<Ecu>(machine, *ecu_faults, clock);
  }
  void step() {
    if (ecu_alive) ecu->step();
    if (controller_alive) controller->poll();
    clock.advance(kStep);
  }
  /// Steps until the command has ended, or `limit_s` of clock time.
  CommandStatus run(CommandId id, double limit_s = 5.0) {
    const double end = clock.now() + limit_s;
    while (clock.now() < end && controller->status(id).state == CommandState::kRunning) step();
    return controller->status(id);
  }
};

TEST(CanMachine, ACommandRunsOnceAndSucceeds) {
  Rig rig;
  for (int k = 0; k < 10; ++k) rig.step();
  EXPECT_TRUE(rig.controller->link_up());
  const CommandId id = rig.controller->send({ChangePose{{0.5, -0.2, 0.3, 0.1}}, false});
  const double start = rig.clock.now();
  EXPECT_EQ(rig.run(id).state, CommandState::kSucceeded);
  EXPECT_NEAR(rig.clock.now() - start, 1.0, 0.15);  // the machine's 1 s, plus the bus
  ASSERT_EQ(rig.machine.received().size(), 1u);
  const auto& pose = std::get<ChangePose>(rig.machine.received()[0].body);
  EXPECT_NEAR(pose.targets.swing, 0.5, 1e-9);
  EXPECT_TRUE(rig.controller->state().valid);
  EXPECT_GT(rig.controller->state().stamp_s, start);
}

TEST(CanMachine, AFailureArrivesWithTheMachinesReason) {
  Rig rig;
  rig.machine.fail_commands("excavate", "the dig point is 9.4 m away, beyond the reach of 8.9 m");
  Excavate dig;
  dig.x = 3;
  const CommandId id = rig.controller->send({dig, false});
  const CommandStatus s = rig.run(id);
  EXPECT_EQ(s.state, CommandState::kFailed);
  EXPECT_EQ(s.reason, "the dig point is 9.4 m away, beyond the reach of 8.9 m");
}

TEST(CanMachine, ACancelStopsTheMachinesCommand) {
  Rig rig;
  const CommandId id = rig.controller->send({Swing{1.0}, false});
  for (int k = 0; k < 20; ++k) rig.step();
  rig.controller->cancel(id);
  EXPECT_EQ(rig.controller->status(id).state, CommandState::kCancelled);
  for (int k = 0; k < 10; ++k) rig.step();
  EXPECT_EQ(rig.machine.status(1).state, CommandState::kCancelled);
}

TEST(CanMachine, ACommandTheWireCannotCarryIsRejectedAndNothingIsSent) {
  Rig rig;
  const CommandId id = rig.controller->send({Swing{4.0}, false});
  EXPECT_EQ(rig.controller->status(id).state, CommandState::kRejected);
  EXPECT_THAT(rig.controller->status(id).reason, HasSubstr("outside"));
  for (int k = 0; k < 10; ++k) rig.step();
  EXPECT_TRUE(rig.machine.received().empty());
}

TEST(CanMachine, ASilentEcuFailsTheRunningCommandAsLinkLostWithinTheBound) {
  Rig rig;
  const CommandId id = rig.controller->send({Swing{1.0}, false});
  for (int k = 0; k < 30; ++k) rig.step();
  ASSERT_EQ(rig.controller->status(id).state, CommandState::kRunning);
  rig.ecu_alive = false;  // the emulator is killed mid-action
  const double killed = rig.clock.now();
  const CommandStatus s = rig.run(id);
  EXPECT_EQ(s.state, CommandState::kLinkLost);
  EXPECT_LE(rig.clock.now() - killed, 0.2 + 2 * kStep);
  EXPECT_THAT(s.reason, HasSubstr("no heartbeat from the machine at 0x20"));
  EXPECT_FALSE(rig.controller->state().valid);
  // A command sent while the link is down ends at once, as link lost.
  EXPECT_EQ(rig.controller->status(rig.controller->send({Swing{0.0}, false})).state,
            CommandState::kLinkLost);
}

TEST(CanMachine, ASilentControllerStopsTheMachineWithinTheBound) {
  Rig rig;
  (void)rig.controller->send({Swing{1.0}, false});
  for (int k = 0; k < 30; ++k) rig.step();
  rig.controller_alive = false;  // the controller is killed
  const double killed = rig.clock.now();
  while (rig.ecu->mode() == EcuMode::kActive && rig.clock.now() - killed < 1.0) rig.step();
  EXPECT_EQ(rig.ecu->mode(), EcuMode::kControllerLost);
  EXPECT_LE(rig.clock.now() - killed, 0.2 + 2 * kStep);
  EXPECT_EQ(rig.machine.status(1).state, CommandState::kCancelled);
  ASSERT_EQ(rig.machine.received().size(), 2u);
  EXPECT_TRUE(std::holds_alternative<Stop>(rig.machine.received()[1].body));
  // The controller comes back: the machine takes commands again, nothing resumes.
  rig.controller_alive = true;
  for (int k = 0; k < 5; ++k) rig.step();
  EXPECT_EQ(rig.ecu->mode(), EcuMode::kActive);
  EXPECT_EQ(rig.machine.received().size(), 2u);
}

TEST(CanMachine, AnEmergencyStopHaltsTheMachineAndRefusesWhatFollows) {
  Rig rig;
  const CommandId id = rig.controller->send({Swing{1.0}, false});
  for (int k = 0; k < 20; ++k) rig.step();
  rig.controller->emergency_stop();
  EXPECT_EQ(rig.controller->status(id).state, CommandState::kCancelled);
  for (int k = 0; k < 5; ++k) rig.step();
  EXPECT_EQ(rig.ecu->mode(), EcuMode::kEmergencyStopped);
  EXPECT_EQ(rig.controller->machine_mode(), EcuMode::kEmergencyStopped);
  const CommandStatus s = rig.run(rig.controller->send({Swing{0.0}, false}));
  EXPECT_EQ(s.state, CommandState::kRejected);
  EXPECT_EQ(s.reason, "emergency stop");
}

// Each fault at a rate, over ten commands: every one runs exactly once and succeeds.
TEST(CanMachine, LostCorruptedRepeatedAndReorderedFramesChangeNothingTheTreeSees) {
  const struct {
    const char* name;
    FaultyTransport::Faults faults;
  } cases[] = {{"1% dropped", {0.01, 0, 0, 0}},    {"10% dropped", {0.10, 0, 0, 0}},
               {"5% corrupted", {0, 0.05, 0, 0}},  {"10% repeated", {0, 0, 0.10, 0}},
               {"10% reordered", {0, 0, 0, 0.10}}, {"all at once", {0.05, 0.02, 0.05, 0.05}}};
  for (const auto& c : cases) {
    Rig rig(c.faults, 42);
    for (int k = 0; k < 10; ++k) rig.step();
    for (int n = 0; n < 10; ++n) {
      const CommandId id = rig.controller->send({Swing{0.1 * n}, false});
      const CommandStatus s = rig.run(id);
      EXPECT_EQ(s.state, CommandState::kSucceeded)
          << c.name << ", command " << n << ": " << s.reason;
    }
    EXPECT_EQ(rig.machine.received().size(), 10u) << c.name << ": each command ran once";
    if (c.faults.corrupt > 0) {
      EXPECT_GT(rig.ecu->link_stats().e2e.bad_crc, 0) << c.name;
    }
  }
}

TEST(CanMachine, AFloodedBusIsReadThroughWithoutEffect) {
  Rig rig;
  std::unique_ptr<CanTransport> flood = rig.bus.attach();
  const CommandId id = rig.controller->send({Swing{1.0}, false});
  std::mt19937_64 random(7);
  const double end = rig.clock.now() + 5;
  while (rig.clock.now() < end && rig.controller->status(id).state == CommandState::kRunning) {
    std::vector<CanFrame> junk(500);
    for (CanFrame& f : junk) {
      f.id = static_cast<std::uint32_t>(random()) & 0x1FFFFFFFu;
      f.size = 8;
      for (auto& b : f.data) b = static_cast<std::uint8_t>(random());
    }
    flood->send_all(junk);
    rig.step();
  }
  EXPECT_EQ(rig.controller->status(id).state, CommandState::kSucceeded);
  EXPECT_EQ(rig.machine.received().size(), 1u);
}

TEST(CanMachine, TheSameOverUdpSockets) {
  ManualClock clock;
  ScriptedMachine machine("mst110cr_2", clock, 0.5);
  std::string error;
  UdpTransport ecu_end(*parse_udp_bus("udp://127.0.0.1:0", error));
  UdpTransport controller_end(
      *parse_udp_bus("udp://127.0.0.1:0,127.0.0.1:" + std::to_string(ecu_end.local_port()), error));
  CanMachine controller("mst110cr_2", controller_end, clock);
  Ecu ecu(machine, ecu_end, clock);
  FollowWaypoints path;
  for (int k = 0; k < 12; ++k) {
    Pose3 p;
    p.x = k;
    path.waypoints.push_back(p);
  }
  const CommandId id = controller.send({path, false});
  for (int k = 0; k < 500 && controller.status(id).state == CommandState::kRunning; ++k) {
    controller.poll();
    ecu.step();
    clock.advance(kStep);
  }
  EXPECT_EQ(controller.status(id).state, CommandState::kSucceeded);
  ASSERT_EQ(machine.received().size(), 1u);
  EXPECT_EQ(std::get<FollowWaypoints>(machine.received()[0].body).waypoints.size(), 12u);
}

}  // namespace
}  // namespace tandem::hal::can
