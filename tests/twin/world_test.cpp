// The twin end to end through hal::Machine: soil leaves the mound only when the bucket
// digs it, lands in the bed only when the bucket opens over it, and ends where the
// vessel pours it; the total never changes.

#include <cmath>

#include <gtest/gtest.h>

#include "twin/world.hpp"
#include "twin_harness.hpp"

namespace tandem::twin {
namespace {

using harness::TwinRun;

constexpr double kConserved = 1e-9;  // relative

double relative_change(double before, double after) { return std::abs(after - before) / before; }

TEST(World, FullCycleMovesSoilFromTheMoundIntoTheBedAndOntoTheDumpingSite) {
  TwinRun run;
  World& w = run.world();
  const double total = w.soil().total();
  const double mound = w.ground_soil_in("mound");
  // The site file's cone, pi r^2 h / 3, on the terrain's grid.
  const site::Pile& pile = run.site().terrain.piles.at(0);
  EXPECT_NEAR(mound, M_PI * pile.radius_m * pile.radius_m * pile.height_m / 3, 0.01 * mound);

  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "LOAD_PATH")));
  run.expect_ok(run.run("mst110cr_2", run.swing("mst110cr_2", "SWING_ANGLE_LOADING")));
  const hal::MachineState truck = w.machine("mst110cr_2").state();
  EXPECT_NEAR(truck.x, 0.5, 0.15);
  EXPECT_NEAR(truck.y, -6.5, 0.15);

  run.expect_ok(run.run("zx200", run.excavate("target_excavate_pose")));
  const double in_bucket = w.machine("zx200").state().bucket_soil_m3;
  EXPECT_GT(in_bucket, 0.7);  // 0.8 m3 heaped
  EXPECT_LE(in_bucket, 0.8 + 1e-12);
  // The edge cut only what the bucket took.
  EXPECT_NEAR(w.ground_soil_in("mound"), mound - in_bucket, 1e-9 * mound);
  EXPECT_LT(relative_change(total, w.soil().total()), kConserved);

  run.expect_ok(run.run("zx200", run.pose("hold_soil_while_elevating_pose")));
  run.expect_ok(run.run("zx200", run.pose("target_release_pose")));
  EXPECT_NEAR(w.machine("zx200").state().bucket_soil_m3, in_bucket, 1e-9)
      << "nothing spills on the way";
  run.expect_ok(run.run("zx200", run.release()));
  EXPECT_LT(w.machine("zx200").state().bucket_soil_m3, 1e-9);
  const double in_bed = w.machine("mst110cr_2").state().bed_soil_m3;
  EXPECT_NEAR(in_bed, in_bucket, 1e-6) << "all of it lands in the bed";
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));

  run.expect_ok(run.run("mst110cr_2", run.swing("mst110cr_2", "SWING_ANGLE_FRONT")));
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "RELEASE_PATH")));
  EXPECT_NEAR(w.machine("mst110cr_2").state().bed_soil_m3, in_bed, 1e-9)
      << "nothing falls off on the road";
  run.expect_ok(run.run("mst110cr_2", run.vessel("mst110cr_2", "release_angle_1")));
  run.expect_ok(run.run("mst110cr_2", run.vessel("mst110cr_2", "release_angle_2")));
  EXPECT_LT(w.machine("mst110cr_2").state().bed_soil_m3, 1e-9);
  EXPECT_NEAR(w.ground_soil_in("dumping_site"), in_bed, 1e-6);
  EXPECT_LT(relative_change(total, w.soil().total()), kConserved);
  for (const Event& e : w.events())
    ADD_FAILURE() << e.time << " " << e.kind << " " << e.part_a << " " << e.part_b << " "
                  << e.detail;
  std::printf("cycle: %.1f s simulated, %.3f m3 moved\n", w.time(), in_bed);
}

}  // namespace
}  // namespace tandem::twin

namespace tandem::twin {
namespace {

using harness::TwinRun;

TEST(World, ADigRecordAboveTheGroundLeavesTheBedEmpty) {
  TwinRun run;
  World& w = run.world();
  const double mound = w.ground_soil_in("mound");
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "LOAD_PATH")));
  run.expect_ok(run.run("mst110cr_2", run.swing("mst110cr_2", "SWING_ANGLE_LOADING")));
  // A record 0.3 m over the mound's crest: the stroke passes over it.
  const double over = run.site().terrain.piles.at(0).height_m + 0.3;
  run.expect_ok(run.run("zx200", hal::Excavate{7.5, 0.0, over, -0.8, 0, {}}));
  EXPECT_EQ(w.machine("zx200").state().bucket_soil_m3, 0.0);
  run.expect_ok(run.run("zx200", run.pose("target_release_pose")));
  run.expect_ok(run.run("zx200", run.release()));
  EXPECT_EQ(w.machine("mst110cr_2").state().bed_soil_m3, 0.0);
  EXPECT_EQ(w.ground_soil_in("mound"), mound) << "not a grain moved";
}

TEST(World, AReleaseWithTheTruckElsewherePutsTheSoilOnTheGround) {
  TwinRun run;
  World& w = run.world();
  const double total = w.soil().total();
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("zx200", run.excavate("target_excavate_pose")));
  const double held = w.machine("zx200").state().bucket_soil_m3;
  ASSERT_GT(held, 0.7);
  run.expect_ok(run.run("zx200", run.pose("target_release_pose")));
  const double loading_before = w.ground_soil_in("loading_site");
  run.expect_ok(run.run("zx200", run.release()));
  EXPECT_EQ(w.machine("mst110cr_2").state().bed_soil_m3, 0.0) << "the truck is still parked";
  EXPECT_NEAR(w.ground_soil_in("loading_site") - loading_before, held, 1e-6);
  EXPECT_LT(std::abs(w.soil().total() - total) / total, kConserved);
}

TEST(World, SameInputsGiveTheSameStateHashAndRestoreResumesExactly) {
  auto cycle_hash = [](std::uint64_t seed) {
    TwinOptions o;
    o.seed = seed;
    TwinRun run("assets/sites/paper_site.json", o);
    run.full_cycle();
    return run.world().state_hash();
  };
  const std::uint64_t a = cycle_hash(7);
  EXPECT_EQ(a, cycle_hash(7));
  EXPECT_NE(a, cycle_hash(8)) << "track slip is seeded";

  TwinRun run;
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  const WorldState saved = run.world().snapshot();
  const std::uint64_t at_save = run.world().state_hash();
  run.expect_ok(run.run("zx200", run.excavate("target_excavate_pose")));
  const std::uint64_t after_dig = run.world().state_hash();
  run.world().restore(saved);
  EXPECT_EQ(run.world().state_hash(), at_save);
  EXPECT_GT(run.world().ground_soil_in("mound"), 9.0) << "the dug soil is back";
  run.expect_ok(run.run("zx200", run.excavate("target_excavate_pose")));
  EXPECT_EQ(run.world().state_hash(), after_dig);
}

TEST(World, SwingingTheBucketLowIntoTheTruckIsReportedAsACollision) {
  TwinRun run;
  World& w = run.world();
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "LOAD_PATH")));
  ASSERT_TRUE(w.events().empty());
  // The travel pose (bucket hanging at 0.2 m) swung toward the loading site.
  const auto& p = std::get<site::JointPose>(run.record("zx200", "initial_pose"));
  (void)run.run("zx200", hal::ChangePose{{-1.3443, p.boom_joint, p.arm_joint, p.bucket_joint}});
  ASSERT_FALSE(w.events().empty());
  const Event& e = w.events().front();
  EXPECT_EQ(e.kind, "collision");
  EXPECT_EQ(e.part_a.substr(0, 11), "dump_truck/");
  EXPECT_EQ(e.part_b.substr(0, 10), "excavator/");
  EXPECT_GT(e.time, 0.0);
}

TEST(World, BulletRaysSeeTheGroundAsDugNotAsItWas) {
  TwinRun run;
  World& w = run.world();
  // Straight down onto the mound's crest, where the drag cuts.
  const Vec3 from{7.6, 0, 10}, to{7.6, 0, -5};
  const std::optional<double> before = w.ray_test(from, to);
  ASSERT_TRUE(before);
  EXPECT_NEAR(10 - *before, w.ground().height_at(7.6, 0), 0.1);
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("zx200", run.excavate("target_excavate_pose")));
  run.expect_ok(run.run("zx200", run.pose("hold_soil_while_turning_pose")));
  const std::optional<double> after = w.ray_test(from, to);
  ASSERT_TRUE(after);
  EXPECT_GT(*after, *before + 0.2) << "the accelerator was rebuilt after the cut";
  EXPECT_NEAR(10 - *after, w.ground().height_at(7.6, 0), 0.1);
}

// A sweep's speed factor: a truck 10% slower takes about 10% longer on the same path
// (acceleration limits are not scaled, so a little less), and a factor for a machine the
// site does not have is refused.
TEST(World, ASpeedFactorScalesHowLongAMachineTakes) {
  const auto duration = [](double factor) {
    TwinOptions options;
    options.speed_scale["dump_truck"] = factor;
    TwinRun run("assets/sites/paper_site.json", options);
    const double start = run.world().time();
    run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "LOAD_PATH")));
    return run.world().time() - start;
  };
  const double nominal = duration(1.0), slow = duration(0.9), fast = duration(1.1);
  EXPECT_GT(slow / nominal, 1.03);
  EXPECT_LT(slow / nominal, 1.12);
  EXPECT_LT(fast / nominal, 0.98);
  EXPECT_GT(fast / nominal, 0.88);
  TwinOptions bad;
  bad.speed_scale["bulldozer"] = 1.0;
  EXPECT_THROW(TwinRun("assets/sites/paper_site.json", bad), std::invalid_argument);
  bad.speed_scale = {{"dump_truck", 5.0}};
  EXPECT_THROW(TwinRun("assets/sites/paper_site.json", bad), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::twin
