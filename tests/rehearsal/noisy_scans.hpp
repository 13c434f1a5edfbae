#pragma once
// What the random sweeps share: the site's sensors at a chosen noise and dropout, the
// conditions taken in turn, and a volume rule read on the cloud they scan.

#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rehearsal/sensing_loop.hpp"
#include "sensing/flag_rules.hpp"

namespace tandem::rehearsal::sweep {

struct Condition {
  double noise = 0, dropout = 0;
};

/// Scene k's condition: the noises in turn, each dropout for a full round of them.
inline Condition condition(int k, const std::vector<double>& noises,
                           const std::vector<double>& dropouts) {
  const std::size_t n = noises.size(), round = static_cast<std::size_t>(k) / n;
  return {noises[static_cast<std::size_t>(k) % n], dropouts[round % dropouts.size()]};
}

/// Every sensor of `site` scanning `world` with `c`'s range noise and dropout, the
/// points not told apart by sensor: the sweeps measure a rule reading every pole's
/// points, the accuracy a site gets by naming every pole in its rules. (Read by their
/// own poles only, as the paper site's rules name them, the mound sweep reads 6.1% rms
/// and the truck's presence 162 of 168 right.)
inline sensing::Cloud scan_with(const site::Site& site, twin::World& world, Condition c,
                                std::mt19937_64& rng) {
  std::vector<site::LidarSpec> lidars = site.sensors;
  for (site::LidarSpec& l : lidars) l.noise_m = c.noise, l.dropout = c.dropout;
  sensing::Cloud cloud = scan_all(world, lidars, rng);
  cloud.point_sensor.clear();
  cloud.sensor_names.clear();
  return cloud;
}

/// The volume `flag`'s rule reads on `cloud` (0, and a failure, when it reads none).
inline double read_m3(const site::Site& site, const sensing::Cloud& cloud, const char* flag) {
  sensing::FlagEvaluator evaluator(site);
  const std::optional<sensing::FlagReading> r = evaluator.evaluate_flag(flag, cloud);
  EXPECT_TRUE(r && r->m3) << flag << " read no volume";
  return r && r->m3 ? *r->m3 : 0;
}

}  // namespace tandem::rehearsal::sweep
