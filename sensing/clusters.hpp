#pragma once
// Machines standing in a zone, found as clusters of points above the ground.

#include <vector>

#include "sensing/cloud.hpp"
#include "site/site.hpp"

namespace tandem::sensing {

/// Points lower than this above the ground datum are ground.
inline constexpr double kGroundClearance = 0.3;

/// An axis-aligned box in the ground plane.
struct Box2 {
  double x0, y0, x1, y1;
};

/// How far beyond a zone's bounds clusters_near() gathers points: a machine standing
/// half in the zone is seen whole.
inline constexpr double kClusterMargin_m = 4.0;

/// The bounds of `zone`, grown by `margin` on every side.
[[nodiscard]] Box2 zone_bounds(const std::vector<site::Point2>& zone, double margin);

struct Cluster {
  std::size_t points = 0;
  std::size_t points_in_zone = 0;
  double cx = 0, cy = 0;             ///< centroid
  double top = 0;                    ///< highest point
  std::vector<std::size_t> members;  ///< indices into the cloud
};

/// Clusters of points between `min_z` and `max_z` near `zone` (8-connected cells of
/// `cell` m), largest first.
[[nodiscard]] std::vector<Cluster> clusters_near(const Cloud& cloud,
                                                 const std::vector<site::Point2>& zone,
                                                 double min_z, double max_z, double cell = 0.25);

struct Presence {
  bool present = false;
  std::optional<Cluster> cluster;  ///< the machine found, if any
};

/// A machine in the zone: a cluster of at least `min_points` points inside it whose
/// footprint's middle (of its extent along and across its long axis) lies inside it
/// and whose top is within [min_height, max_height].
[[nodiscard]] Presence machine_in_zone(const Cloud& cloud, const site::Place& zone,
                                       const site::SensingRule& rule);

}  // namespace tandem::sensing
