// The synchronization rules watched on the twin: machines driven straight through
// hal::Machine, with no tree to keep the protocol.

#include <gtest/gtest.h>

#include "rehearsal/safety_monitor.hpp"
#include "site/site_loader.hpp"
#include "twin/record_commands.hpp"

namespace tandem::rehearsal {
namespace {

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

template <typename T>
const T& record(const std::string& model, const std::string& name) {
  return std::get<T>(paper_site().find_record(model, name)->value);
}

// Steps the world until the command ends, checking at 10 Hz.
void run(twin::World& w, SafetyMonitor& monitor, hal::Machine& m, const hal::CommandBody& body) {
  const hal::CommandId id = m.send({body, false});
  for (int k = 0; k < 60000 && m.status(id).state == hal::CommandState::kRunning; ++k) {
    w.step();
    if (k % 10 == 9) monitor.check();
  }
  ASSERT_EQ(m.status(id).state, hal::CommandState::kSucceeded) << m.status(id).reason;
}

TEST(SafetyMonitor, ATruckDrivingInWhileTheExcavatorDigsIsAViolation) {
  twin::World w(paper_site(), {});
  SafetyMonitor monitor(paper_site(), w);
  hal::Machine& excavator = w.machine("excavator");
  hal::Machine& truck = w.machine("dump_truck");
  run(w, monitor, excavator, twin::pose_command(record<site::JointPose>("zx200", "initial_pose")));
  EXPECT_TRUE(monitor.violations().empty()) << monitor.violations().front().detail;
  // Out of the initial pose (over the truck's place), then the truck comes in.
  run(w, monitor, excavator,
      twin::pose_command(record<site::JointPose>("zx200", "hold_soil_while_turning_pose")));
  run(w, monitor, truck, twin::path_command(record<site::Waypoints>("mst110cr_2", "LOAD_PATH")));
  ASSERT_EQ(monitor.violations().size(), 1u) << "reported once, when it starts";
  EXPECT_EQ(monitor.violations()[0].kind, "truck_moved_near_working_excavator");
  EXPECT_EQ(monitor.violations()[0].detail,
            "dump_truck drives in loading_site while excavator is out of its initial pose");
}

TEST(SafetyMonitor, TheSameDriveWithTheExcavatorInItsInitialPoseIsNone) {
  twin::World w(paper_site(), {});
  SafetyMonitor monitor(paper_site(), w);
  run(w, monitor, w.machine("excavator"),
      twin::pose_command(record<site::JointPose>("zx200", "initial_pose")));
  run(w, monitor, w.machine("dump_truck"),
      twin::path_command(record<site::Waypoints>("mst110cr_2", "LOAD_PATH")));
  EXPECT_TRUE(monitor.violations().empty()) << monitor.violations().front().detail;
}

}  // namespace
}  // namespace tandem::rehearsal
