// Soil in the mound as sensing measures it, over states no fixture holds: mounds of
// several sizes dug into by random bucket passes, scanned by the site's LiDARs at
// several noise and dropout levels. The twin's ground holds the true volume.

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "noisy_scans.hpp"
#include "site/site_loader.hpp"
#include "twin/world.hpp"

namespace tandem::rehearsal {
namespace {

struct Reading {
  double height = 0, noise = 0, dropout = 0;
  int passes = 0;
  double truth = 0, read = 0;
  [[nodiscard]] double error() const { return read - truth; }
};

// `per_size` states of mounds 0.6-2.0 m high (0.2-19 m3), dug by 0-6 bucket passes, the
// noises and dropouts taken in turn; each scanned by every sensor of the site and read
// by the SENSING_CHECK_MOUND_FLG rule.
std::vector<Reading> read_dug_mounds(const std::vector<double>& noises,
                                     const std::vector<double>& dropouts, int per_size,
                                     std::uint64_t seed) {
  const site::Site base = *site::load_site_file("assets/sites/paper_site.json").site;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const site::Pose2 mound = base.find_place("mound")->pose;
  std::vector<Reading> readings;
  for (const double height : {0.6, 0.9, 1.2, 1.6, 2.0}) {
    site::Site site = base;
    for (site::Pile& p : site.terrain.piles) p.height_m = height, p.radius_m = 1.5 * height;
    twin::World world(site, {});
    const twin::WorldState fresh = world.snapshot();
    for (int k = 0; k < per_size; ++k) {
      Reading r;
      r.height = height;
      const sweep::Condition c = sweep::condition(k, noises, dropouts);
      r.noise = c.noise;
      r.dropout = c.dropout;
      twin::WorldState s = fresh;
      // Bucket passes: a 1.6 m wide edge dragged 1-3 m through the mound from within
      // 1.5 m of its middle, up to 0.6 m below its surface but not below the ground
      // around, toward the excavator (west).
      r.passes = static_cast<int>(rng() % 7);
      for (int n = 0; n < r.passes; ++n) {
        const double x = mound.x - 1.5 + 3.0 * unit(rng), y = mound.y - 1.5 + 3.0 * unit(rng);
        const double z = std::max(0.05, s.ground.height_at(x, y) - 0.6 * unit(rng));
        const double length = 1 + 2 * unit(rng);
        (void)s.ground.cut(x, y, z, x - length, y, z + 0.3, 0.8);
      }
      (void)s.ground.relax(site.terrain.repose_rad);
      world.restore(s);
      r.truth = world.ground_soil_in("mound");
      r.read =
          sweep::read_m3(site, sweep::scan_with(site, world, c, rng), "SENSING_CHECK_MOUND_FLG");
      readings.push_back(r);
    }
  }
  return readings;
}

struct Summary {
  int within = 0, within_loose = 0;
  double rms = 0;  ///< relative, over the piles of 0.5 m3 or more
};

// Prints each reading; counts those within max(`rel` of the truth, `abs_m3`) and within
// max(`loose_rel`, `loose_abs`).
Summary report(const std::vector<Reading>& readings, double rel, double abs_m3, double loose_rel,
               double loose_abs) {
  Summary s;
  double sum2 = 0;
  int piles = 0;
  for (const Reading& r : readings) {
    const double e = std::abs(r.error());
    const bool ok = e <= std::max(rel * r.truth, abs_m3);
    s.within += ok;
    s.within_loose += e <= std::max(loose_rel * r.truth, loose_abs);
    if (r.truth >= 0.5) {
      sum2 += (r.error() / r.truth) * (r.error() / r.truth);
      ++piles;
    }
    std::printf(
        "mound %.1f m, %d passes, noise %.3f m, dropout %.2f: %.3f m3 read, %.3f true "
        "(%+.2f%%)%s\n",
        r.height, r.passes, r.noise, r.dropout, r.read, r.truth, 100 * r.error() / r.truth,
        ok ? "" : "  <-- outside");
  }
  s.rms = piles ? std::sqrt(sum2 / piles) : 0;
  std::printf(
      "%d of %zu within max(%.0f%%, %.2f m3), %d within max(%.0f%%, %.2f m3); rms %.2f%% "
      "over %d piles >= 0.5 m3\n",
      s.within, readings.size(), 100 * rel, abs_m3, s.within_loose, 100 * loose_rel, loose_abs,
      100 * s.rms, piles);
  return s;
}

TEST(PileVolume, WithinTwoPercentOverDugMoundsUpToTwoCentimetresOfNoise) {
  const std::vector<Reading> r = read_dug_mounds({0.005, 0.01, 0.02}, {0.01, 0.2, 0.4}, 12, 2028);
  const Summary s = report(r, 0.02, 0.03, 0.05, 0.05);
  EXPECT_GE(s.within, 55);  // of 60: a mound dug into ridges reads up to 4% low
  EXPECT_EQ(s.within_loose, static_cast<int>(r.size()));
  EXPECT_LT(s.rms, 0.02);
}

// 5 cm of range noise: rms 1.7% (2.1% while a tilt could be fixed by one ring's scatter).
TEST(PileVolume, WithinThreePercentRmsAtFiveCentimetresOfNoise) {
  const std::vector<Reading> r = read_dug_mounds({0.05}, {0.01, 0.2, 0.4}, 4, 2029);
  const Summary s = report(r, 0.02, 0.03, 0.10, 0.10);
  EXPECT_EQ(s.within_loose, static_cast<int>(r.size()));
  EXPECT_LT(s.rms, 0.03);
}

}  // namespace
}  // namespace tandem::rehearsal
