#pragma once
// A simulated LiDAR (site file `sensors`): channels spread over the vertical field of
// view, columns over the horizontal one, each ray cast into the world as it stands;
// Gaussian range noise and dropout from a seeded generator. Returns points in the site
// frame, as a recorded cloud would be after registration.

#include <random>
#include <vector>

#include "site/site.hpp"
#include "twin/ray_caster.hpp"
#include "twin/world.hpp"

namespace tandem::twin {

struct ScanPoint {
  float x = 0, y = 0, z = 0;
};

struct Scan {
  double time = 0;
  Vec3 origin;  ///< sensor position, site frame
  std::vector<ScanPoint> points;
  int rays = 0;     ///< rays of the scan (returns plus misses and dropouts)
  int skipped = 0;  ///< of them, not cast: they cross no region
};

/// A box of the ground plane (site frame, any height) whose points a scan must return;
/// see scan().
struct ScanRegion {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// The sensor's position and axes now (a mounted sensor follows its machine).
[[nodiscard]] Frame sensor_frame(const World& world, const site::LidarSpec& spec);

/// One full scan of `spec` in `world` with `caster` built from world.scene_view().
/// With `regions`, only the points inside one of them are returned: a ray is cast only
/// as far as it runs over the regions, and not at all when it crosses none.
/// Every point inside a region is the full scan's, bit for bit, with the same noise:
/// each ray draws its random numbers whether it is cast or not.
[[nodiscard]] Scan scan(const World& world, const RayCaster& caster, const site::LidarSpec& spec,
                        std::mt19937_64& rng, const std::vector<ScanRegion>* regions = nullptr);

/// The unit direction of ray (channel, column) in the sensor's frame.
[[nodiscard]] Vec3 ray_direction(const site::LidarSpec& spec, int channel, int column);

}  // namespace tandem::twin
