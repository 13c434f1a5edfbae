// Sensing closed on the twin: the Global Blackboard's SENSING_* flags follow what the
// LiDAR sees, at each rule's rate and latency.

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "executor/global_blackboard.hpp"
#include "rehearsal/sensing_loop.hpp"
#include "sensing/flag_rules.hpp"
#include "sensing/pcd_io.hpp"
#include "site/site_loader.hpp"
#include "twin/record_commands.hpp"

namespace tandem::rehearsal {
namespace {

template <typename T>
const T& rec(const site::Site& s, const char* model, const char* name) {
  return std::get<T>(s.find_record(model, name)->value);
}

bool flag(executor::GlobalBlackboard& bb, const char* name) {
  const auto r = bb.read(name);
  return r && std::get<bool>(r->value);
}

TEST(SensingLoop, LoadedTurnsTrueWithinOnePeriodOfTheLoadLandingAndFalseAfterDumping) {
  const site::Site site = *site::load_site_file("assets/sites/paper_site.json").site;
  twin::World world(site, {});
  executor::MemoryGlobalBlackboard bb(&site);
  SensingLoop loop(site, world, bb, 7);
  const site::SensingRule& rule = *site.find_default_flag("SENSING_LOADED_FLG")->rule;
  const double period = 1 / rule.rate_hz, latency = rule.latency_s;
  hal::Machine& ex = world.machine("zx200");
  hal::Machine& truck = world.machine("mst110cr_2");
  // Runs a command to its end with sensing in the loop; returns when it ended.
  auto run = [&](hal::Machine& m, const hal::CommandBody& body) {
    const hal::CommandId id = m.send({body, false});
    while (m.status(id).state == hal::CommandState::kRunning) {
      world.step();
      loop.update();
    }
    EXPECT_EQ(m.status(id).state, hal::CommandState::kSucceeded) << m.status(id).reason;
  };
  run(ex, twin::pose_command(rec<site::JointPose>(site, "zx200", "initial_pose")));
  EXPECT_FALSE(flag(bb, "SENSING_ARRIVAL_FLG"));
  run(truck, twin::path_command(rec<site::Waypoints>(site, "mst110cr_2", "LOAD_PATH")));
  run(truck,
      hal::Swing{rec<site::TargetAngle>(site, "mst110cr_2", "SWING_ANGLE_LOADING").target_angle});
  EXPECT_TRUE(flag(bb, "SENSING_ARRIVAL_FLG"));
  run(ex, twin::dig_command(rec<site::PositionWithAngle>(site, "zx200", "target_excavate_pose")));
  run(ex,
      twin::pose_command(rec<site::JointPose>(site, "zx200", "hold_soil_while_elevating_pose")));
  run(ex, twin::pose_command(rec<site::JointPose>(site, "zx200", "target_release_pose")));
  EXPECT_FALSE(flag(bb, "SENSING_LOADED_FLG"));
  // Open the bucket; watch for the soil landing, then for the flag.
  const hal::CommandId open = ex.send(
      {hal::ReleaseBucket{rec<site::TargetAngle>(site, "zx200", "release_angle").target_angle},
       false});
  double landed = -1, seen = -1;
  while (world.time() < 60 && seen < 0) {
    world.step();
    loop.update();
    if (landed < 0 && truck.state().bed_soil_m3 >= rule.threshold_m3) landed = world.time();
    if (flag(bb, "SENSING_LOADED_FLG")) seen = world.time();
    // The excavator swings back once the bucket is open, as the trees do.
    if (ex.status(open).state == hal::CommandState::kSucceeded && landed >= 0) {
      (void)ex.send(
          {twin::pose_command(rec<site::JointPose>(site, "zx200", "initial_pose")), false});
    }
  }
  ASSERT_GE(landed, 0);
  ASSERT_GE(seen, 0) << "SENSING_LOADED_FLG never turned true";
  // Within one sensing period plus the stated processing latency.
  EXPECT_LE(seen - landed, period + latency + 0.05);
  std::printf(
      "load landed at %.2f s, SENSING_LOADED_FLG true at %.2f s (period %.1f s, latency %.1f s)\n",
      landed, seen, period, latency);
  run(truck,
      hal::Swing{rec<site::TargetAngle>(site, "mst110cr_2", "SWING_ANGLE_FRONT").target_angle});
  run(truck, twin::path_command(rec<site::Waypoints>(site, "mst110cr_2", "RELEASE_PATH")));
  EXPECT_TRUE(flag(bb, "SENSING_LOADED_FLG")) << "out of view, the flag keeps its value";
  run(truck, hal::SetVesselAngle{
                 rec<site::TargetAngle>(site, "mst110cr_2", "release_angle_1").target_angle});
  run(truck, hal::SetVesselAngle{
                 rec<site::TargetAngle>(site, "mst110cr_2", "release_angle_2").target_angle});
  run(truck, twin::path_command(rec<site::Waypoints>(site, "mst110cr_2", "RETURN_PATH")));
  run(truck,
      hal::Swing{rec<site::TargetAngle>(site, "mst110cr_2", "SWING_ANGLE_LOADING").target_angle});
  for (int k = 0; k < static_cast<int>((period + latency + 0.5) / world.options().step_s); ++k) {
    world.step();
    loop.update();
  }
  EXPECT_FALSE(flag(bb, "SENSING_LOADED_FLG")) << "back in view, empty";
  EXPECT_GT(loop.scans(), 10u);
}

// A cloud that says which sensor saw each point: each rule reads its own sensors'
// points, and a cloud from the loading poles alone says nothing of the mound.
TEST(SensingLoop, EachRuleReadsOnlyItsOwnSensorsPoints) {
  const site::Site site = *site::load_site_file("assets/sites/paper_site.json").site;
  twin::World world(site, {});
  std::vector<site::LidarSpec> loading_poles;
  for (const site::LidarSpec& l : site.sensors) {
    if (l.name != "mound_lidar") loading_poles.push_back(l);
  }
  std::mt19937_64 rng(3);
  const sensing::Cloud tagged = scan_all(world, loading_poles, rng);
  ASSERT_EQ(tagged.point_sensor.size(), tagged.points.size());
  ASSERT_EQ(tagged.sensor_names, (std::vector<std::string>{"loading_lidar", "loading_lidar_west"}));
  const auto mound = [&](const sensing::Cloud& cloud) {
    sensing::FlagEvaluator evaluator(site);
    return *evaluator.evaluate_flag("SENSING_CHECK_MOUND_FLG", cloud);
  };
  const sensing::FlagReading own = mound(tagged);
  EXPECT_FALSE(own.updated);
  EXPECT_EQ(own.detail, "no points from its sensors (mound_lidar) in this cloud");
  // Untagged, the same points are read as the mound pole's: what the tags prevent.
  sensing::Cloud untagged = tagged;
  untagged.point_sensor.clear();
  untagged.sensor_names.clear();
  EXPECT_TRUE(mound(untagged).updated) << mound(untagged).detail;
  // Through a PCD file and back, the tags and names hold.
  const std::filesystem::path pcd =
      std::filesystem::path(::testing::TempDir()) / "loading_poles.pcd";
  sensing::write_pcd(pcd, tagged, sensing::PcdFormat::kBinaryCompressed);
  const sensing::Cloud back = sensing::read_pcd(pcd);
  EXPECT_EQ(back.point_sensor, tagged.point_sensor);
  EXPECT_EQ(back.sensor_names, tagged.sensor_names);
  EXPECT_FALSE(mound(back).updated);
}

}  // namespace
}  // namespace tandem::rehearsal
