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
  ASSERT_GT(mound, 8.0);  // the 1.6 m cone of the site file, about 9.65 m3
  EXPECT_NEAR(mound, M_PI * 2.4 * 2.4 * 1.6 / 3, 0.15);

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
  // What the edge cut beyond what the bucket held was pushed off the flank nearby.
  EXPECT_LE(w.ground_soil_in("mound"), mound - in_bucket + 1e-9);
  EXPECT_GT(w.ground_soil_in("mound"), mound - 2 * in_bucket);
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
