#include "terrain/containers.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

// Soil heaped against one wall goes over that wall, along the stretch where it stands
// above the rim: each rim cell's share is reported where it left, none elsewhere.
TEST(Bed, AnOverflowSaysWhereAlongTheWallsItWentOver) {
  Bed bed(3.6, 2.1, 0.85);  // the MST-110CR's bed
  double spilled = 0, reported = 0, min_x = 1e9, max_x = -1e9;
  for (int bucket = 0; bucket < 6; ++bucket) {
    std::vector<Bed::Overflow> over;
    spilled += bed.receive(0.2, 0.7, 0.4, 0.8, &over);
    for (std::size_t a = 0; a < over.size(); ++a) {
      const Bed::Overflow& o = over[a];
      reported += o.m3;
      EXPECT_GT(o.m3, 0);
      // On the rim: within a cell of a wall.
      EXPECT_TRUE(std::abs(o.x) > 1.8 - 0.1 || std::abs(o.y) > 1.05 - 0.1) << o.x << " " << o.y;
      if (o.y > 0.9) {
        min_x = std::min(min_x, o.x);
        max_x = std::max(max_x, o.x);
      }
      for (std::size_t b = a + 1; b < over.size(); ++b) {
        EXPECT_FALSE(o.x == over[b].x && o.y == over[b].y) << "one entry per cell and drop";
      }
    }
  }
  ASSERT_GT(spilled, 0.05) << "six buckets against the left wall must overflow it";
  EXPECT_NEAR(bed.volume() + spilled, 4.8, 1e-9);
  EXPECT_NEAR(reported, spilled, 1e-12);
  EXPECT_GT(max_x - min_x, 1.0) << "over the left wall along a stretch, not at one cell";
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
