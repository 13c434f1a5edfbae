#pragma once
// What sensing measures in a cloud: machines standing in a zone (clusters of points
// above the ground), the pose of a truck's bed (from the cluster alone), and soil
// volumes on height grids: in a bed against its floor, in a pile against the ground
// datum. A measurement the sensor could not see well enough says so instead of
// guessing (`seen` false).

#include <optional>
#include <vector>

#include "sensing/cloud.hpp"
#include "site/site.hpp"

namespace tandem::sensing {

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
/// centroid lies inside it and whose top is within [min_height, max_height].
[[nodiscard]] Presence machine_in_zone(const Cloud& cloud, const site::Place& zone,
                                       const site::SensingRule& rule);

struct BedPose {
  double x = 0, y = 0;  ///< centre of the bed
  double heading = 0;   ///< along the bed, from the tailgate toward the cab
};

/// The bed of the carrier whose points are `cluster`: its long axis from the points'
/// spread, the cab end by height, the bed from the other end.
[[nodiscard]] BedPose estimate_bed(const Cloud& cloud, const Cluster& cluster,
                                   const site::ContainerGeometry& bed);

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
