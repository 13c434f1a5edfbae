// The heightfield's edits checked against closed-form answers.

#include "terrain/heightfield.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

namespace tandem::terrain {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Heightfield, DepositAddsExactlyItsVolume) {
  Heightfield field(-5, -5, 100, 100, 0.1, 0.0);
  const double before = field.volume();
  EXPECT_DOUBLE_EQ(field.deposit(0.3, -1.2, 0.5, 0.8), 0.8);
  EXPECT_NEAR(field.volume() - before, 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(field.deposit(50, 50, 0.5, 0.8), 0.0);  // off the grid
  EXPECT_NEAR(field.volume() - before, 0.8, 1e-12);
  // A radius smaller than a cell still lands in the cell under the point.
  EXPECT_DOUBLE_EQ(field.deposit(1.01, 1.01, 0.0, 0.01), 0.01);
  EXPECT_NEAR(field.height_at(1.01, 1.01), 0.01 / 0.01, 1e-12);
}

TEST(Heightfield, CutRemovesTheVolumeSweptUnderTheSurface) {
  Heightfield field(0, 0, 200, 200, 0.05, 1.0);
  const double before = field.volume();
  // A level edge 0.4 m under the surface, 2 m long, 0.5 m either side of its track:
  // the swept region is a stadium of area 2 * 0.5 * 2 + pi * 0.5^2.
  const double removed = field.cut(3, 5, 0.6, 5, 5, 0.6, 0.5);
  const double expected = 0.4 * (2 * 0.5 * 2 + kPi * 0.25);
  EXPECT_NEAR(removed, expected, 0.02 * expected);
  EXPECT_NEAR(before - field.volume(), removed, 1e-9 * before);
  EXPECT_NEAR(field.height_at(4, 5), 0.6, 1e-12);
  EXPECT_NEAR(field.height_at(4, 5.8), 1.0, 1e-12);  // outside the track
  // An edge above the surface cuts nothing.
  EXPECT_DOUBLE_EQ(field.cut(3, 5, 1.2, 5, 5, 1.2, 0.5), 0.0);
}

// A bucket that can take less than the edge sweeps takes the top of it: on a level
// surface the edge rides at the one height that removes exactly what it may.
TEST(Heightfield, ACutCappedAtAVolumeTakesTheTopOfWhatItSweeps) {
  Heightfield field(0, 0, 200, 200, 0.05, 1.0);
  const double uncapped = Heightfield(field).cut(3, 5, 0.6, 5, 5, 0.6, 0.5);
  const double removed = field.cut(3, 5, 0.6, 5, 5, 0.6, 0.5, uncapped / 4);
  EXPECT_NEAR(removed, uncapped / 4, 1e-9 * uncapped);
  // A quarter of the 0.4 m swept depth: the surface stands 0.1 m lower over the track.
  EXPECT_NEAR(field.height_at(4, 5), 0.9, 1e-9);
  EXPECT_NEAR(field.height_at(4, 5.8), 1.0, 1e-12);
  // A cap above what the edge sweeps changes nothing; a cap of nothing cuts nothing.
  Heightfield again(0, 0, 200, 200, 0.05, 1.0);
  EXPECT_DOUBLE_EQ(again.cut(3, 5, 0.6, 5, 5, 0.6, 0.5, 10 * uncapped), uncapped);
  EXPECT_DOUBLE_EQ(again.cut(3, 5, 0.2, 5, 5, 0.2, 0.5, 0), 0.0);
}

// On a sloping surface the capped cut takes the highest soil first: cells whose
// excess over the edge is below the offset are left whole.
TEST(Heightfield, ACappedCutOnASlopeLeavesTheLowCellsWhole) {
  Heightfield field(0, 0, 40, 4, 0.1, 0.0);
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 4; ++j) field.set_height(i, j, 0.02 * i);  // 0 .. 0.78 m
  }
  const double volume = field.volume();
  const double removed = field.cut(0, 0.2, 0, 4, 0.2, 0, 0.5, 0.05);
  EXPECT_NEAR(removed, 0.05, 1e-12);
  EXPECT_NEAR(volume - field.volume(), removed, 1e-12);
  // Every cut cell ends at one height h: the 4 rows of cells above it give
  // sum over cells (0.02 i - h) * 0.01 = 0.05.
  const double top = field.height(39, 0);
  EXPECT_LT(top, 0.78);
  EXPECT_DOUBLE_EQ(field.height(0, 0), 0.0);
  double check = 0;
  for (int i = 0; i < 40; ++i) check += 4 * std::max(0.0, 0.02 * i - top) * 0.01;
  EXPECT_NEAR(check, 0.05, 1e-9);
  for (int i = 0; i < 40; ++i) EXPECT_LE(field.height(i, 1), top + 1e-12);
}

TEST(Heightfield, SlopingEdgeCutsAWedge) {
  Heightfield field(0, 0, 400, 40, 0.025, 1.0);
  // The edge dives from the surface at x = 1 to 0.5 m under it at x = 9.
  const double removed = field.cut(1, 0.5, 1.0, 9, 0.5, 0.5, 0.25);
  // A wedge (half of 8 m x 0.5 m x 0.5 m) plus the half-disc end caps at depth 0 and 0.5.
  const double wedge = 0.5 * 8 * 0.5 * 0.5;
  const double cap = 0.5 * (kPi * 0.25 * 0.25 / 2);
  EXPECT_NEAR(removed, wedge + cap, 0.02 * wedge);
}

// A cone steeper than the angle of repose slumps to that angle, conserving volume.
TEST(Heightfield, SteepConeRelaxesToTheAngleOfRepose) {
  const double cell = 0.1, repose = 30.0 * kPi / 180;
  Heightfield field(-6, -6, 120, 120, cell, 0.0);
  const double steep = std::tan(60.0 * kPi / 180), base = 1.0;
  for (int j = 0; j < field.ny(); ++j) {
    for (int i = 0; i < field.nx(); ++i) {
      const double r = std::hypot(field.cell_x(i), field.cell_y(j));
      field.set_height(i, j, std::max(0.0, (base - r) * steep));
    }
  }
  const double volume = field.volume();
  const int passes = field.relax(repose, 1e-5, 20000);
  EXPECT_LT(passes, 20000);
  EXPECT_NEAR(field.volume(), volume, 1e-9 * volume);
  double max_slope = 0, top = 0;
  for (int j = 0; j + 1 < field.ny(); ++j) {
    for (int i = 0; i + 1 < field.nx(); ++i) {
      top = std::max(top, field.height(i, j));
      max_slope = std::max({max_slope, std::abs(field.height(i + 1, j) - field.height(i, j)) / cell,
                            std::abs(field.height(i, j + 1) - field.height(i, j)) / cell});
    }
  }
  EXPECT_LE(max_slope, std::tan(repose) + 1e-3);
  EXPECT_GE(max_slope, 0.9 * std::tan(repose));  // slumped to the angle, not flattened
  // The closed form for a cone of this volume at the angle of repose.
  const double h = std::cbrt(3 * volume * std::tan(repose) * std::tan(repose) / kPi);
  EXPECT_NEAR(top, h, 0.05 * h);  // measured: 3% under the cone (the grid pile is octagonal)
}

// Relaxation only works where the surface changed: its cost does not grow with the site.
TEST(Heightfield, RelaxationStaysNearTheEdit) {
  Heightfield field(0, 0, 1000, 1000, 0.1, 0.0);  // 100 m x 100 m
  field.deposit(50, 50, 0.2, 1.0);
  const CellWindow touched = field.dirty();
  EXPECT_LE(touched.i1 - touched.i0, 5);
  const double before_far = field.height(10, 10);
  field.relax(35.0 * kPi / 180);
  EXPECT_TRUE(field.dirty().empty());
  EXPECT_EQ(field.height(10, 10), before_far);
  EXPECT_NEAR(field.volume(), 1.0, 1e-12);
  // The pile spread no further than a cone at 35 degrees would, plus a ring of cells.
  const double r = std::cbrt(3 * 1.0 / (kPi * std::tan(35.0 * kPi / 180)));
  EXPECT_EQ(field.height_at(50 + r + 0.5, 50), 0.0);
  EXPECT_GT(field.height_at(50, 50), 0.0);
}

// The journal names what each edit changed: readers that keep what they derived from
// the heights ask for the cells changed since, and learn when they cannot know.
TEST(HeightfieldJournal, NamesTheCellsEditedSinceASerial) {
  Heightfield g(0, 0, 100, 80, 0.1, 0.0);
  const std::uint64_t fresh = g.serial();
  ASSERT_TRUE(g.changed_since(fresh));
  EXPECT_TRUE(g.changed_since(fresh)->empty());
  // A cut that removes nothing is no edit.
  EXPECT_EQ(g.cut(1, 1, 1.0, 2, 1, 1.0, 0.2), 0);
  EXPECT_EQ(g.serial(), fresh);
  (void)g.deposit(2.05, 3.05, 0.1, 0.5);
  const std::uint64_t after_deposit = g.serial();
  EXPECT_NE(after_deposit, fresh);
  const CellWindow d = *g.changed_since(fresh);
  EXPECT_LE(d.i0, 20);
  EXPECT_GE(d.i1, 21);
  EXPECT_LE(d.j0, 30);
  EXPECT_GE(d.j1, 31);
  EXPECT_LE(d.i1 - d.i0, 3) << "only the cells under the deposit";
  (void)g.cut(6.0, 5.0, -0.1, 7.0, 5.0, -0.1, 0.15);
  const CellWindow both = *g.changed_since(fresh), cut_only = *g.changed_since(after_deposit);
  EXPECT_LE(both.i0, d.i0);
  EXPECT_GE(both.i1, 70);
  EXPECT_GE(cut_only.i0, 58) << "the deposit is before this serial";
  // A copy keeps the serial and history; edited apart, each tells its own.
  Heightfield copy = g;
  EXPECT_EQ(copy.serial(), g.serial());
  copy.set_height(50, 40, 1.0);
  EXPECT_NE(copy.serial(), g.serial());
  EXPECT_TRUE(copy.changed_since(g.serial()));
  EXPECT_FALSE(g.changed_since(copy.serial())) << "another heightfield's later serial";
  // Restored over newer edits: the newer serial is no longer in the history.
  const Heightfield snapshot = g;
  const std::uint64_t before_relax = g.serial();
  (void)g.deposit(5.05, 5.05, 0.05, 2.0);
  (void)g.relax(0.6);
  const std::uint64_t newest = g.serial();
  g = snapshot;
  EXPECT_EQ(g.serial(), before_relax);
  EXPECT_FALSE(g.changed_since(newest));
  // More edits than the journal holds: the oldest serial is forgotten.
  for (std::size_t k = 0; k <= Heightfield::kJournal; ++k)
    g.set_height(static_cast<int>(k % 100), 0, static_cast<double>(k + 1));
  EXPECT_FALSE(g.changed_since(before_relax));
}

}  // namespace
}  // namespace tandem::terrain
