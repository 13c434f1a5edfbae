// The hand-written ray caster against Bullet's, and the simulated LiDAR against the
// geometry it looks at.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "twin/lidar.hpp"
#include "twin/ray_caster.hpp"
#include "twin_harness.hpp"

namespace tandem::twin {
namespace {

using harness::TwinRun;

TEST(RayCaster, AgreesWithBulletOnTheGroundTheMoundAndTheMachines) {
  TwinRun run;
  World& w = run.world();
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "LOAD_PATH")));
  const RayCaster caster(w.scene_view());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> az(-M_PI, M_PI), el(-1.2, -0.1);
  const Vec3 o{8, -9, 7};
  int both = 0, agree = 0, close = 0;
  for (int k = 0; k < 2000; ++k) {
    const double a = az(rng), e = el(rng);
    const Vec3 d{std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
    const std::optional<double> mine = caster.cast(o, d, 40);
    const std::optional<double> bullet =
        w.ray_test(o, {o.x + d.x * 40, o.y + d.y * 40, o.z + d.z * 40});
    agree += mine.has_value() == bullet.has_value();
    if (mine && bullet) {
      ++both;
      // Both triangulate between cell centres, but a square's diagonal may differ: on
      // the mound's 35 degree flank that moves a hit by up to a cell's rise.
      close += std::abs(*mine - *bullet) < 0.15;
    }
  }
  EXPECT_GE(agree, 1990);
  EXPECT_GT(both, 1500);
  EXPECT_GE(close, both * 98 / 100);
}

TEST(RayCaster, StraightDownReadsTheSurfaceThroughTheCellCentres) {
  TwinRun run;
  const terrain::Heightfield& g = run.world().ground();
  const RayCaster caster(run.world().scene_view());
  // At a cell centre, the cell's height; halfway between two centres on the mound's
  // flank, their mean (the surface is planar between centres, as Bullet's).
  for (const auto& [i, j] : {std::pair{375, 300}, {363, 304}, {100, 500}}) {
    const std::optional<double> t = caster.cast({g.cell_x(i), g.cell_y(j), 10}, {0, 0, -1}, 30);
    ASSERT_TRUE(t);
    EXPECT_NEAR(10 - *t, g.height(i, j), 1e-9);
  }
  const std::optional<double> mid =
      caster.cast({g.cell_x(363) + 0.05, g.cell_y(304), 10}, {0, 0, -1}, 30);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(10 - *mid, 0.5 * (g.height(363, 304) + g.height(364, 304)), 1e-9);
}

TEST(RayCaster, FindsTheSoilInEveryCornerOfABedBesideAnotherMachine) {
  // A small part of another machine next to the bed: its bound holds the bed's centre
  // but not the bed's corners. Rays to any part of the soil must still find it.
  const terrain::Heightfield ground(-10, -10, 200, 200, 0.1, 0.0);
  const terrain::Heightfield soil(-1.8, -1.05, 36, 21, 0.1, 0.8);
  SceneView view;
  view.ground = &ground;
  OrientedBox boom;
  boom.centre = {0.5, 0, 2.0};
  boom.axis[0] = {1, 0, 0}, boom.axis[1] = {0, 1, 0}, boom.axis[2] = {0, 0, 1};
  boom.half[0] = 0.5, boom.half[1] = 0.2, boom.half[2] = 0.2;
  view.boxes.push_back(boom);
  BedSurface bed;
  bed.frame.origin = {0, 0, 1.6};
  bed.frame.axis[0] = {1, 0, 0}, bed.frame.axis[1] = {0, 1, 0}, bed.frame.axis[2] = {0, 0, 1};
  bed.soil = &soil;
  view.beds.push_back(bed);
  const RayCaster caster(view);
  int hits = 0, rays = 0;
  for (double u = -1.7; u <= 1.7; u += 0.2) {
    for (double v = -0.95; v <= 0.95; v += 0.19) {
      if (std::abs(u - 0.5) < 0.6 && std::abs(v) < 0.3) continue;  // under the boom
      // From a pole 5 m away, as the site's sensors look into a bed.
      const Vec3 o{u - 3, v - 4, 9};
      Vec3 d{3, 4, 2.4 - 9};
      const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      d = {d.x / n, d.y / n, d.z / n};
      const std::optional<double> t = caster.cast(o, d, 40);
      ++rays;
      hits += t && std::abs(o.z + d.z * *t - 2.4) < 1e-6;
    }
  }
  EXPECT_EQ(hits, rays);
}

TEST(Lidar, SeesTheSoilInTheBedAndIsSeededAndHonestAboutDropout) {
  TwinRun run;
  World& w = run.world();
  run.full_cycle();  // leaves the bed empty again; load it once more
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "RETURN_PATH")));
  run.expect_ok(run.run("mst110cr_2", run.swing("mst110cr_2", "SWING_ANGLE_LOADING")));
  const site::LidarSpec& spec = run.site().sensors.at(0);
  std::mt19937_64 rng_a(5), rng_b(5);
  const Scan empty = scan(w, RayCaster(w.scene_view()), spec, rng_a);
  EXPECT_EQ(empty.rays, spec.channels * spec.columns);
  site::LidarSpec lossless = spec, lossy = spec;
  lossless.dropout = 0;
  lossy.dropout = 0.2;
  std::mt19937_64 rng_c(5), rng_d(5);
  const double kept =
      static_cast<double>(scan(w, RayCaster(w.scene_view()), lossy, rng_d).points.size()) /
      static_cast<double>(scan(w, RayCaster(w.scene_view()), lossless, rng_c).points.size());
  EXPECT_NEAR(kept, 0.8, 0.02);
  const Scan again = scan(w, RayCaster(w.scene_view()), spec, rng_b);
  ASSERT_EQ(again.points.size(), empty.points.size());
  EXPECT_EQ(again.points[100].x, empty.points[100].x) << "same seed, same scan";
  // Points on the bed floor: 1.6 m up, inside the bed.
  auto in_bed = [](const Scan& s, double zmin) {
    int n = 0;
    for (const ScanPoint& p : s.points) {
      n += p.x > 0.0 && p.x < 3.0 && p.y > -7.4 && p.y < -5.6 && p.z > zmin && p.z < 3.5;
    }
    return n;
  };
  EXPECT_GT(in_bed(empty, 1.5), 200);
  EXPECT_LT(in_bed(empty, 1.75), 20) << "nothing above the floor in an empty bed";
}

// Rays at every angle over the whole site, from a pole and from above the mound.
std::vector<std::optional<double>> cast_many(const RayCaster& caster) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> az(-M_PI, M_PI), el(-1.4, -0.05);
  std::vector<std::optional<double>> out;
  for (const Vec3& o : {Vec3{1.5, -11.5, 9}, Vec3{8.5, 8.5, 9}, Vec3{6, 2, 4}}) {
    for (int k = 0; k < 3000; ++k) {
      const double a = az(rng), e = el(rng);
      out.push_back(
          caster.cast(o, {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)}, 40));
    }
  }
  return out;
}

// A caster brought up to date after digging, loading and driving (its block bounds
// rebuilt only where the ground changed) casts every ray as one built afresh, to the
// bit; so after a snapshot is restored over newer edits.
TEST(RayCaster, UpdatedInPlaceCastsAsOneBuiltAfresh) {
  TwinRun run;
  World& w = run.world();
  RayCaster caster(w.scene_view());
  const WorldState start = w.snapshot();
  run.full_cycle();
  EXPECT_NE(w.ground().serial(), start.ground.serial());
  caster.update(w.scene_view());
  EXPECT_EQ(cast_many(caster), cast_many(RayCaster(w.scene_view())));
  w.restore(start);
  caster.update(w.scene_view());
  EXPECT_EQ(cast_many(caster), cast_many(RayCaster(w.scene_view())));
}

// A LiDAR that remembers its last scan casts again only the rays near what changed,
// and every point is what a full scan with the same generator gives, to the bit:
// after the arm moves, a truck drives in and tips its bed, soil is dug and dumped, and
// a snapshot is restored.
TEST(Lidar, IncrementalScansEqualFullScansToTheBit) {
  TwinRun run;
  World& w = run.world();
  const site::LidarSpec& spec = run.site().sensors.at(0);
  RayCaster caster(w.scene_view());
  LidarMemory memory;
  std::mt19937_64 rng(21);
  const WorldState start = w.snapshot();
  const int rays = spec.channels * spec.columns;
  // Scans after `after`; returns the rays cast again.
  const auto check = [&](const char* after) {
    caster.update(w.scene_view());
    std::mt19937_64 again = rng;
    const Scan a = scan(w, caster, spec, rng, nullptr, &memory);
    const Scan b = scan(w, RayCaster(w.scene_view()), spec, again);
    EXPECT_EQ(a.points.size(), b.points.size()) << after;
    for (std::size_t k = 0; k < std::min(a.points.size(), b.points.size()); ++k) {
      if (a.points[k].x == b.points[k].x && a.points[k].y == b.points[k].y &&
          a.points[k].z == b.points[k].z)
        continue;
      ADD_FAILURE() << after << ": point " << k << " differs";
      break;
    }
    const int cast = a.rays - a.reused - a.skipped;
    std::printf("%s: %d rays cast again, %d reused\n", after, cast, a.reused);
    return cast;
  };
  EXPECT_EQ(check("the first scan"), rays);
  EXPECT_EQ(check("nothing"), 0) << "nothing changed, nothing cast";
  run.expect_ok(run.run("zx200", run.pose("target_release_pose")));
  EXPECT_LT(check("the arm moved"), rays / 10);
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "LOAD_PATH")));
  EXPECT_LT(check("the truck drove in"), rays / 10);
  run.expect_ok(run.run("zx200", run.excavate("target_excavate_pose")));
  EXPECT_LT(check("the mound was dug"), rays / 10);
  run.expect_ok(run.run("zx200", run.pose("target_release_pose")));
  run.expect_ok(run.run("zx200", run.release()));
  EXPECT_LT(check("the bucket emptied into the bed"), rays / 10);
  run.expect_ok(run.run("mst110cr_2", run.vessel("mst110cr_2", "release_angle_1")));
  EXPECT_LT(check("the bed tipped"), rays / 10);
  w.restore(start);
  EXPECT_EQ(check("a snapshot was restored"), rays) << "the ground's history does not reach back";
}

}  // namespace
}  // namespace tandem::twin
