#include "terrain/containers.hpp"

#include <gtest/gtest.h>

namespace tandem::terrain {
namespace {

TEST(Bucket, HoldsUpToItsHeapedCapacity) {
  Bucket bucket(0.8);
  EXPECT_DOUBLE_EQ(bucket.fill(0.5), 0.5);
  EXPECT_DOUBLE_EQ(bucket.fill(0.5), 0.3);  // only what fits
  EXPECT_DOUBLE_EQ(bucket.volume(), 0.8);
  EXPECT_DOUBLE_EQ(bucket.fill(-1), 0.0);
  EXPECT_DOUBLE_EQ(bucket.empty(), 0.8);
  EXPECT_DOUBLE_EQ(bucket.volume(), 0.0);
  EXPECT_THROW(Bucket(0), std::invalid_argument);
}

TEST(Bed, KeepsALoadThatFitsAndSpillsTheRest) {
  Bed bed(4.0, 2.4, 0.6);  // MST110CR-class: about 5.8 m3 to the wall tops
  EXPECT_NEAR(bed.receive(0, 0, 0.5, 0.8), 0.0, 1e-12);
  EXPECT_NEAR(bed.volume(), 0.8, 1e-12);
  // Far more than the bed holds: the rest falls over the walls, none is lost.
  const double spilled = bed.receive(0, 0, 0.5, 20.0);
  EXPECT_GT(spilled, 5.0);
  EXPECT_NEAR(bed.volume() + spilled, 20.8, 1e-9);
  for (int i = 0; i < bed.surface().nx(); ++i) {
    EXPECT_LE(bed.surface().height(i, 0), bed.wall_height() + 1e-12);
  }
}

TEST(Bed, SoilDroppedBesideTheBedFallsBesideIt) {
  Bed bed(4.0, 2.4, 0.6);
  EXPECT_DOUBLE_EQ(bed.receive(3.0, 0, 0.3, 0.8), 0.8);
  EXPECT_DOUBLE_EQ(bed.volume(), 0.0);
}

// Soil moves between the ground, a bucket and a bed, and the total stays the same.
TEST(SoilAccounting, TerrainBucketAndBedConserveTheTotal) {
  Heightfield ground(0, 0, 200, 200, 0.1, 0.0);
  ground.deposit(10, 10, 1.5, 6.0);  // a mound
  ground.relax(0.61);
  Bucket bucket(0.8);
  Bed bed(4.0, 2.4, 0.6);
  const auto total = [&] { return ground.volume() + bucket.volume() + bed.volume(); };
  const double start = total();
  for (int pass = 0; pass < 12; ++pass) {
    // A dig stroke through the mound; what the bucket cannot hold falls back.
    const double cut = ground.cut(8.5, 10.0 + 0.1 * pass, 0.05, 11.5, 10.0 + 0.1 * pass, 0.05, 0.6);
    const double kept = bucket.fill(cut);
    ground.deposit(11.5, 10.0, 0.4, cut - kept);
    ground.relax(0.61);
    // Release over the bed; whatever spills lands on the ground beside it.
    const double spilled = bed.receive(0.0, 0.0, 0.6, bucket.empty());
    ground.deposit(5.0, 2.0, 0.5, spilled);
    ground.relax(0.61);
    EXPECT_NEAR(total(), start, 1e-9 * start) << "pass " << pass;
  }
  EXPECT_GT(bed.volume(), 0.8);
  // Dump the bed behind the truck.
  ground.deposit(3.0, 18.0, 1.0, bed.pour_all());
  ground.relax(0.61);
  EXPECT_DOUBLE_EQ(bed.volume(), 0.0);
  EXPECT_NEAR(total(), start, 1e-9 * start);
}

}  // namespace
}  // namespace tandem::terrain

namespace tandem::terrain {
namespace {

TEST(Bucket, TiltingOpenGivesUpWhatItCanNoLongerHold) {
  Bucket b(0.8);
  b.fill(0.8);
  EXPECT_DOUBLE_EQ(b.take_above(0.5), 0.3);
  EXPECT_DOUBLE_EQ(b.volume(), 0.5);
  EXPECT_DOUBLE_EQ(b.take_above(0.6), 0.0);
}

TEST(Bed, PartialPourLeavesExactlyTheRest) {
  Bed bed(3.6, 2.1, 0.85);
  ASSERT_DOUBLE_EQ(bed.receive(0, 0, 0.4, 2.0), 0.0);
  const double before = bed.volume();
  const double out = bed.pour(0.75);
  EXPECT_NEAR(out, 0.75, 1e-12);
  EXPECT_NEAR(before - bed.volume(), out, 1e-15);
  EXPECT_NEAR(bed.pour(10.0), before - out, 1e-12) << "at most what it holds";
  EXPECT_EQ(bed.volume(), 0.0);
}

}  // namespace
}  // namespace tandem::terrain
