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

/// Soil in a bed: a 0.1 m height grid over the inside, gaps filled from their
/// neighbours, minus the floor.
[[nodiscard]] Volume bed_volume(const Cloud& cloud, const BedPose& pose,
                                const site::ContainerGeometry& bed);

/// Soil in a pile over the zone: a 0.2 m height grid, gaps filled, minus `reference`
/// (the ground datum, or an empty-site cloud's heights when given).
[[nodiscard]] Volume pile_volume(const Cloud& cloud, const site::Place& zone,
                                 const Cloud* reference = nullptr);

}  // namespace tandem::sensing
