#pragma once
// Where a truck's bed is, from the points of the truck alone: its walls.

#include "sensing/clusters.hpp"

namespace tandem::sensing {

/// How thick a carrier's bed walls are taken to be (the site states the inside only).
inline constexpr double kBedWallThickness = 0.1;

struct BedPose {
  double x = 0, y = 0;  ///< centre of the bed
  double heading = 0;   ///< along the bed, from the tailgate toward the cab
};

/// The bed of the carrier whose points are `cluster`: its long axis from the points'
/// spread, the cab end by height; then the heading and centre that put the most wall
/// tops on the bed's outline, refined on the walls' inner faces where seen.
[[nodiscard]] BedPose estimate_bed(const Cloud& cloud, const Cluster& cluster,
                                   const site::ContainerGeometry& bed);

}  // namespace tandem::sensing
