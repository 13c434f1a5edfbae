#pragma once
// Where a truck's bed is, from the points of the truck alone: its walls.

#include "sensing/clusters.hpp"

namespace tandem::sensing {

/// How thick a carrier's bed walls are taken to be (the site states the inside only).
inline constexpr double kBedWallThickness = 0.1;

struct BedPose {
  double x = 0, y = 0;  ///< centre of the bed
  double heading = 0;   ///< along the bed, from the tailgate toward the cab
  /// The walls' tops as seen against their stated height (a truck resting on soil
  /// spilled under its tracks stands higher, and tilts): their plane stands `lift` m
  /// over it at the centre and rises `rise_u` m per metre along the bed, `rise_v` across
  /// (toward +v). All zero for a bed whose tops stand within 3 cm of their height.
  double lift = 0, rise_u = 0, rise_v = 0;
  /// How far the bed's plane stands over its stated one at (u, v) of the bed frame.
  [[nodiscard]] double raised(double u, double v) const { return lift + rise_u * u + rise_v * v; }
};

/// The bed of the carrier whose points are `cluster`: its long axis from the points'
/// spread, the cab end by height; the height its side walls' tops stand at; then the
/// heading and centre that put the most wall tops on the bed's outline, refined on the
/// walls' inner faces where seen; for a raised bed, last the plane of its tops.
[[nodiscard]] BedPose estimate_bed(const Cloud& cloud, const Cluster& cluster,
                                   const site::ContainerGeometry& bed);

}  // namespace tandem::sensing
