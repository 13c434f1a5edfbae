// The synchronization rules watched on the twin: machines driven straight through
// hal::Machine, with no tree to keep the protocol.

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <cstdio>

#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "rehearsal/rehearsal.hpp"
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

// The paper site with its truck rated for `payload_t`: a smaller truck than the plan
// was made for.
site::Site with_payload(double payload_t) {
  site::Site s = paper_site();
  for (site::Machine& m : s.machines) {
    if (m.id == "dump_truck") m.payload_t = payload_t;
  }
  return s;
}

TEST(SafetyMonitor, ABedHeavierThanItsPayloadIsAnOverloadReportedOnce) {
  const site::Site site = with_payload(6.0);
  twin::World w(site, {});
  SafetyMonitor monitor(site, w);
  monitor.check();
  EXPECT_TRUE(monitor.violations().empty());
  const double m3 = 4.0;  // 7.2 t at 1.8 t/m3, less what the heap sheds over the walls
  EXPECT_LT(w.load_bed("dump_truck", m3), 0.05);
  const double held = w.machine("dump_truck").state().bed_soil_m3;
  monitor.check();
  monitor.check();
  ASSERT_EQ(monitor.violations().size(), 1u);
  EXPECT_EQ(monitor.violations()[0].kind, "overload");
  char expected[160];
  std::snprintf(expected, sizeof expected,
                "dump_truck holds %.1f t (%.2f m3 at 1.80 t/m3), over its payload of 6.0 t",
                held * 1.8, held);
  EXPECT_EQ(monitor.violations()[0].detail, expected);
  // The same load on the truck it was made for is none.
  twin::World rated(paper_site(), {});
  SafetyMonitor at_rating(paper_site(), rated);
  EXPECT_LT(rated.load_bed("dump_truck", m3), 0.05);
  at_rating.check();
  EXPECT_TRUE(at_rating.violations().empty());
}

TEST(SafetyMonitor, ARehearsalThatOverloadsATruckFails) {
  // Planned for the 11 t truck, rehearsed with a 4 t one: four buckets weigh 5.8 t.
  const planner::OfflinePlan plan = planner::plan_offline(
      "Load the truck with four buckets and send it to the dumping site.", paper_site());
  ASSERT_TRUE(plan.sequence);
  const planner::CompileResult trees = planner::compile_trees(
      planner::check_plan(*plan.sequence, paper_site()).explicit_sequence, paper_site());
  std::vector<TreeSource> sources;
  for (const planner::CompiledTree& t : trees.trees) sources.push_back({t.machine + ".xml", t.xml});
  const RehearsalResult r = rehearse(with_payload(4.0), sources);
  EXPECT_FALSE(r.success);
  EXPECT_THAT(r.outcome, ::testing::HasSubstr("every tree succeeded, but with 1 overload"));
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.front().kind, "overload");
  EXPECT_THAT(r.violations.front().detail, ::testing::HasSubstr("over its payload of 4.0 t"));
  EXPECT_TRUE(rehearse(paper_site(), sources).success);
}

}  // namespace
}  // namespace tandem::rehearsal
