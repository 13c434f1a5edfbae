#pragma once
// A simulated LiDAR (site file `sensors`): channels spread over the vertical field of
// view, columns over the horizontal one, each ray cast into the world as it stands;
// Gaussian range noise and dropout from a seeded generator. Returns points in the site
// frame, as a recorded cloud would be after registration.

#include <cstdint>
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
  int reused = 0;   ///< of them, not cast again: nothing changed along their path
};

/// A box of the ground plane (site frame, any height) whose points a scan must return;
/// see scan().
struct ScanRegion {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] bool operator==(const ScanRegion&) const = default;
};

/// What one LiDAR's last scan met ray by ray, so that its next scan casts again only
/// the rays whose paths cross what changed in the scene since (a machine that moved, a
/// bed whose soil changed, ground that was cut or filled). Kept by the caller, one per
/// sensor; a scan from another position, with other regions or another ray pattern
/// starts afresh.
struct LidarMemory {
  bool valid = false;
  Frame frame;
  int channels = 0, columns = 0;
  double vfov_min_deg = 0, vfov_max_deg = 0, hfov_deg = 0, range_m = 0;
  std::vector<ScanRegion> regions;
  bool limited = false;          ///< whether `regions` limited the scan
  std::vector<Vec3> directions;  ///< per ray, in the site frame
  std::vector<double> ranges;    ///< how far each ray is cast; 0: not at all
  /// With regions, per ray: before `enters` its path is at least 1 mm outside every
  /// region (infinity: it never comes that near), and within [inside_from, inside_to]
  /// at least 1 mm inside one (more, far from the origin, where floats round coarser).
  /// A point is tested against the regions only between.
  std::vector<double> enters, inside_from, inside_to;
  std::vector<double> hits;  ///< distance to what each ray met, or NaN for nothing
  /// Per ray, the changes it comes near (see scan()); all zero between scans, so that
  /// a scan clears only what it marked.
  std::vector<std::uint64_t> near;
  SceneMark scene;  ///< the scene the hits were cast in
};

/// The sensor's position and axes now (a mounted sensor follows its machine).
[[nodiscard]] Frame sensor_frame(const World& world, const site::LidarSpec& spec);

/// One full scan of `spec` in `world` with `caster` built from world.scene_view().
/// With `regions`, only the points inside one of them are returned: a ray is cast only
/// as far as it runs over the regions, and not at all when it crosses none.
/// Every point inside a region is the full scan's, bit for bit, with the same noise:
/// each ray's numbers depend on one draw from `rng` per scan and on the ray alone
/// (twin/ray_noise.hpp).
/// With `memory`, rays whose path crosses nothing that changed since the memory's scan
/// return what they met then (the same distances to the bit) and are not cast again;
/// the memory is then brought up to this scan.
[[nodiscard]] Scan scan(const World& world, const RayCaster& caster, const site::LidarSpec& spec,
                        std::mt19937_64& rng, const std::vector<ScanRegion>* regions = nullptr,
                        LidarMemory* memory = nullptr);

/// The unit direction of ray (channel, column) in the sensor's frame.
[[nodiscard]] Vec3 ray_direction(const site::LidarSpec& spec, int channel, int column);

}  // namespace tandem::twin
