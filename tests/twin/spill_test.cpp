// Soil goes where the bucket takes it: a dig cuts what the bucket carries (not twice
// that, pushed off the flank), and what a bucket opened too early lets fall lands under
// it and is reported once, with how much and why.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "twin/world.hpp"
#include "twin_harness.hpp"

namespace tandem::twin {
namespace {

using harness::TwinRun;

// Soil on the ground outside every place's zone, m³ (the datum's fill, cuts negative).
double outside_places(const World& w, const site::Site& site) {
  double in_places = 0;
  for (const site::Place& p : site.places) in_places += w.ground_soil_in(p.name);
  return w.soil().ground - in_places;
}

TEST(Spill, EachCyclesCutIsWithinTenPercentOfWhatItDelivers) {
  TwinRun run;
  World& w = run.world();
  const double total = w.soil().total();
  const double outside = outside_places(w, run.site());
  // Four cycles: the first digs the crest, the later ones the flank the first left.
  double delivered_in_all = 0;
  for (int cycle = 0; cycle < 4; ++cycle) {
    const double mound = w.ground_soil_in("mound");
    const double dumped = w.ground_soil_in("dumping_site");
    run.full_cycle();
    const double cut = mound - w.ground_soil_in("mound");
    const double delivered = w.ground_soil_in("dumping_site") - dumped;
    EXPECT_GT(delivered, 0.7) << "cycle " << cycle;  // a 0.8 m3 heaped bucket
    EXPECT_NEAR(cut, delivered, 0.1 * delivered) << "cycle " << cycle;
    delivered_in_all += delivered;
  }
  // Nothing is left between the places but the toe of the dumped heap, which spreads
  // past the dumping site's north edge by the fourth load (0.03 m3 of 3.2 here).
  EXPECT_NEAR(outside_places(w, run.site()), outside, 0.02 * delivered_in_all)
      << "soil left between the places";
  EXPECT_NEAR(w.soil().total(), total, 1e-9 * total);
  for (const Event& e : w.events()) ADD_FAILURE() << e.kind << " " << e.part_a << " " << e.detail;
}

// The bucket full and lifted, then opened halfway over the ground before any truck is
// under it: what the opened bucket no longer holds falls under its mouth, one event.
TEST(Spill, ABucketOpenedEarlySpillsUnderItsMouthAsOneEvent) {
  TwinRun run;
  World& w = run.world();
  const double total = w.soil().total();
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("zx200", run.excavate("target_excavate_pose")));
  run.expect_ok(run.run("zx200", run.pose("hold_soil_while_elevating_pose")));
  const double full = w.machine("zx200").state().bucket_soil_m3;
  ASSERT_GT(full, 0.7);
  const double ground = w.soil().ground;
  const double mound = w.ground_soil_in("mound");

  auto opened = std::get<hal::ChangePose>(run.pose("hold_soil_while_elevating_pose"));
  const double release =
      std::get<hal::ReleaseBucket>(run.release()).bucket_angle;  // the joint fully open
  opened.targets.bucket = 0.5 * (opened.targets.bucket + release);
  run.expect_ok(run.run("zx200", opened));
  for (int k = 0; k < 200; ++k) w.step();  // what falls lands and settles

  const double left = w.machine("zx200").state().bucket_soil_m3;
  ASSERT_LT(left, full - 0.05) << "the half-open bucket must lose soil for the test to mean it";
  ASSERT_EQ(w.events().size(), 1u);
  const Event& e = w.events().front();
  EXPECT_EQ(e.kind, "spill");
  EXPECT_EQ(e.part_a, "excavator/bucket");
  EXPECT_NEAR(e.m3, full - left, 1e-9);
  EXPECT_NE(e.detail.find("fell from the bucket onto the ground at"), std::string::npos)
      << e.detail;
  EXPECT_NE(e.detail.find("the bucket opened to"), std::string::npos) << e.detail;
  // The hold pose carries the bucket over the mound it came from: it falls back there.
  EXPECT_NEAR(w.soil().ground - ground, full - left, 1e-9);
  EXPECT_NEAR(w.ground_soil_in("mound") - mound, full - left, 0.02 * (full - left));
  EXPECT_NEAR(w.soil().total(), total, 1e-9 * total);
}

}  // namespace
}  // namespace tandem::twin
