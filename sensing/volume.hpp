#pragma once
// Soil volumes on height grids: in a truck's bed against its floor, in a pile against
// the ground datum. A measurement the sensor could not see well enough says so
// instead of guessing (`occluded`).

#include "sensing/bed_pose.hpp"

namespace tandem::sensing {

struct Volume {
  double m3 = 0;
  double seen = 0;        ///< share of the grid's cells with returns
  bool occluded = false;  ///< too little seen, or something hangs over it
};

/// Soil in a bed at `pose`: a 0.1 m grid over its inside (less a strip along the walls
/// as wide as the noise seen on their tops), each cell's height from the returns around
/// it over the floor (`HeightGrid::surface_over_floor`), capped along each wall by the
/// lowest return seen against it; minus the floor.
[[nodiscard]] Volume bed_volume(const Cloud& cloud, const BedPose& pose,
                                const site::ContainerGeometry& bed);

/// Soil in a pile over the zone: a 0.2 m grid, each cell's height from the returns
/// around it over the ground datum (`HeightGrid::surface_over_floor`), cells cut by the
/// zone's edge counting with their share inside; or, given an empty-site cloud as
/// `reference`, cell medians filled, minus the reference's.
[[nodiscard]] Volume pile_volume(const Cloud& cloud, const site::Place& zone,
                                 const Cloud* reference = nullptr);

}  // namespace tandem::sensing
