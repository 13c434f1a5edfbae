// Soil in a truck's bed as sensing measures it, over loads no fixture holds: random
// heaps dropped into the twin's bed, scanned by the site's LiDARs at several noise
// and dropout levels. The twin's bed holds the true volume; sensing sees the cloud only.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "noisy_scans.hpp"
#include "sensing/volume.hpp"
#include "tests/twin/twin_harness.hpp"

namespace tandem::rehearsal {
namespace {

struct Reading {
  int heaps = 0;
  double noise = 0, dropout = 0;
  double truth = 0, read = 0;
  double corner_off = 0;  ///< how far the estimated bed's corners lie from the true ones
  [[nodiscard]] double error() const { return read - truth; }
};

// Where the truck stands: at the end of its LOAD_PATH, or moved from there by up to
// `reach` m each way and turned by up to `turn` rad; raised by `lift_min` to `lift_max`
// m and pitched and rolled by up to `tilt` rad (resting on soil spilled under it).
struct Placement {
  double reach = 0, turn = 0;
  double lift_min = 0, lift_max = 0, tilt = 0;
};

// `scenes` loads of 1-6 heaps (0.1-0.9 m3 each, anywhere in the bed), the noises and
// dropouts taken in turn; each scanned by every sensor of the site and read by the
// SENSING_LOADED_FLG rule.
std::vector<Reading> read_random_loads(const std::vector<double>& noises,
                                       const std::vector<double>& dropouts, int scenes,
                                       std::uint64_t seed, Placement placed = {}) {
  twin::harness::TwinRun twin;
  const site::Site& site = twin.site();
  twin::World& world = twin.world();
  twin.expect_ok(twin.run("zx200", twin.pose("initial_pose")));
  twin.expect_ok(twin.run("mst110cr_2", twin.path("mst110cr_2", "LOAD_PATH")));
  twin.expect_ok(twin.run("mst110cr_2", twin.swing("mst110cr_2", "SWING_ANGLE_LOADING")));
  const twin::WorldState empty = world.snapshot();

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> along(-1.4, 1.4), across(-0.7, 0.7), radius(0.3, 0.7),
      share(0.1, 0.9);
  std::vector<Reading> out;
  for (int k = 0; k < scenes; ++k) {
    Reading r;
    const sweep::Condition c = sweep::condition(k, noises, dropouts);
    r.noise = c.noise;
    r.dropout = c.dropout;
    twin::WorldState s = empty;
    if (placed.reach > 0 || placed.turn > 0) {
      std::uniform_real_distribution<double> shift(-placed.reach, placed.reach),
          turn(-placed.turn, placed.turn);
      twin::TrackState& t = s.carriers.at(0).tracks;
      t.x += shift(rng), t.y += shift(rng), t.yaw += turn(rng);
    }
    if (placed.lift_max > 0) {
      std::uniform_real_distribution<double> lift(placed.lift_min, placed.lift_max),
          tilt(-placed.tilt, placed.tilt);
      twin::TrackState& t = s.carriers.at(0).tracks;
      t.z = lift(rng), t.pitch = tilt(rng), t.roll = tilt(rng);
    }
    r.heaps = 1 + static_cast<int>(rng() % 6);
    for (int h = 0; h < r.heaps; ++h)
      (void)s.carriers.at(0).bed.receive(along(rng), across(rng), radius(rng), share(rng));
    world.restore(s);
    r.truth = world.machine("mst110cr_2").state().bed_soil_m3;
    const sensing::Cloud cloud = sweep::scan_with(site, world, c, rng);
    r.read = sweep::read_m3(site, cloud, "SENSING_LOADED_FLG");
    // The bed's pose as sensing found it, against the twin's.
    const site::SensingRule& rule = *site.find_default_flag("SENSING_LOADED_FLG")->rule;
    const sensing::Presence truck_seen =
        sensing::machine_in_zone(cloud, *site.find_place(rule.place), rule);
    EXPECT_TRUE(truck_seen.cluster) << "scene " << k;
    if (truck_seen.cluster) {
      const sensing::BedPose pose =
          sensing::estimate_bed(cloud, *truck_seen.cluster, *rule.container);
      const twin::Frame f = world.scene_view().beds.at(0).frame;
      const double turn =
          std::remainder(pose.heading - std::atan2(f.axis[0].y, f.axis[0].x), 2 * M_PI);
      const double half_diagonal =
          std::hypot(rule.container->length_m, rule.container->width_m) / 2;
      r.corner_off =
          std::hypot(pose.x - f.origin.x, pose.y - f.origin.y) + std::abs(turn) * half_diagonal;
    }
    out.push_back(r);
  }
  return out;
}

bool within(const Reading& r, double rel, double abs_m3) {
  return std::abs(r.error()) <= std::max(rel * r.truth, abs_m3);
}

// Prints each reading and what they come to: how many lie within max(`rel` of the
// truth, `abs_m3`), the rms relative error of the loads of 0.5 m3 or more (smaller ones
// are judged by `abs_m3`), the farthest a bed's corner was placed.
struct Summary {
  int within = 0;
  double rms = 0, worst_corner = 0;
};
Summary report(const std::vector<Reading>& readings, double rel, double abs_m3) {
  Summary s;
  double sum2 = 0;
  int loads = 0;
  for (std::size_t k = 0; k < readings.size(); ++k) {
    const Reading& r = readings[k];
    const bool ok = within(r, rel, abs_m3);
    s.within += ok;
    if (r.truth >= 0.5) {
      sum2 += (r.error() / r.truth) * (r.error() / r.truth);
      ++loads;
    }
    s.worst_corner = std::max(s.worst_corner, r.corner_off);
    std::printf(
        "scene %2zu: %d heaps, noise %.3f m, dropout %.2f: %.3f m3 read, %.3f true "
        "(%+.2f%%), corners %.3f m off%s\n",
        k, r.heaps, r.noise, r.dropout, r.read, r.truth, 100 * r.error() / r.truth, r.corner_off,
        ok ? "" : "  <-- outside");
  }
  s.rms = loads ? std::sqrt(sum2 / loads) : 0;
  std::printf(
      "%d of %zu within max(%.0f%%, %.2f m3); rms %.2f%% over %d loads >= 0.5 m3; "
      "corners at most %.3f m off\n",
      s.within, readings.size(), 100 * rel, abs_m3, 100 * s.rms, loads, s.worst_corner);
  return s;
}

// Up to 2 cm of range noise (a 32-channel sensor's is 1-3 cm): the 2% holds for
// nearly every load (all of these 60, and of 180 others), none is off by more than 4%.
TEST(BedVolume, WithinTwoPercentOverRandomLoadsUpToTwoCentimetresOfNoise) {
  const std::vector<Reading> r = read_random_loads({0.005, 0.01, 0.02}, {0.01, 0.2, 0.4}, 60, 2026);
  const Summary two = report(r, 0.02, 0.03);
  EXPECT_GE(two.within, 57);  // 95%
  EXPECT_LT(two.rms, 0.015);
  EXPECT_LT(two.worst_corner, 0.03);
  for (const Reading& x : r) EXPECT_TRUE(within(x, 0.04, 0.03)) << x.read << " vs " << x.truth;
}

// The truck anywhere within a metre of where its path ends, turned by up to 0.5 rad:
// the bed's pose comes from the cloud alone. 38 of these 40 read within 2%, rms 1.4%.
// The worst, -7.3%, stands 0.8 m nearer the south pole, whose view then misses the
// bed's near strip (81% of the bed seen): the soil there is filled from what is seen.
TEST(BedVolume, WithinTwoPercentWhereverTheTruckStandsInTheZone) {
  const std::vector<Reading> r =
      read_random_loads({0.01, 0.02}, {0.01, 0.2}, 40, 2031, Placement{1.0, 0.5});
  const Summary s = report(r, 0.02, 0.03);
  EXPECT_GE(s.within, 37);
  EXPECT_LT(s.rms, 0.02);
  EXPECT_LT(s.worst_corner, 0.03);
  for (const Reading& x : r) EXPECT_TRUE(within(x, 0.08, 0.03)) << x.read << " vs " << x.truth;
}

// A truck resting on soil spilled under its tracks stands 0.1-0.3 m higher, tilted up
// to 1.5 degrees each way: the bed's tops are found at their height and their plane
// taken as the bed's. 23 of these 24 read within 2% (-2.1% to +2.8%, the two over 2%
// loads under 0.2 m3). The 24th (scene 21, raised 0.13 m) is seen along one side wall
// only, so its height is not read (an arm over a wall looks the same) and the bed is
// read at its stated height, -50% as before. Read so (before), 17 of the 24 read
// nothing and the rest -61% to +14% (rms 83%).
TEST(BedVolume, WithinTwoPercentOnATruckRaisedAndTiltedBySpill) {
  const std::vector<Reading> r = read_random_loads({0.01, 0.02}, {0.01, 0.2}, 24, 2040,
                                                   Placement{0, 0, 0.1, 0.3, 1.5 * M_PI / 180});
  const Summary s = report(r, 0.02, 0.03);
  EXPECT_GE(s.within, 23);
  EXPECT_LT(s.worst_corner, 0.03);
  const auto near =
      std::count_if(r.begin(), r.end(), [](const Reading& x) { return within(x, 0.04, 0.03); });
  EXPECT_GE(near, 23);
}

// 5 cm of range noise (a poor sensor, or rain): the strips along the walls left out
// to keep the walls' faces out of the soil are wide, and filled from inside. These 24
// read rms 2.0%, -4.7% to +2.3% on the loads over 0.5 m3 (rms 2.2%, -5.2% to +5.0%
// while the noise was read off the walls' tops alone and one ring's scatter could fix
// a tilt). The bed's corners are found within 3 cm but in one of these 24 (scene 17,
// 40% dropout: 0.116 m off, its volume still -2.9%); three other seeds of 24 give at
// most 0.018, 0.017 and 0.027 m.
TEST(BedVolume, WithinThreePercentRmsAtFiveCentimetresOfNoise) {
  const std::vector<Reading> r = read_random_loads({0.05}, {0.01, 0.2, 0.4}, 24, 2027);
  const Summary s = report(r, 0.06, 0.05);
  EXPECT_EQ(s.within, static_cast<int>(r.size()));
  EXPECT_LT(s.rms, 0.03);
  EXPECT_LT(s.worst_corner, 0.15);
  const auto far =
      std::count_if(r.begin(), r.end(), [](const Reading& x) { return x.corner_off > 0.05; });
  EXPECT_LE(far, 1);
}

}  // namespace
}  // namespace tandem::rehearsal
