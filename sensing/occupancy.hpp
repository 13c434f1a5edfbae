#pragma once
// OctoMap occupancy of a work area from clouds (rays from the sensor mark free space,
// returns occupied), kept as a .bt file that octovis opens, and the workspace-clear
// check: no occupied voxel in a zone between two heights.

#include <filesystem>
#include <memory>
#include <vector>

#include "sensing/cloud.hpp"
#include "site/site.hpp"

namespace tandem::sensing {

class Occupancy {
 public:
  explicit Occupancy(double resolution_m = 0.2);
  ~Occupancy();
  Occupancy(const Occupancy&) = delete;
  Occupancy& operator=(const Occupancy&) = delete;

  /// Inserts a cloud with a known sensor position (SensingError without one);
  /// only rays up to `max_range_m` mark space.
  void insert(const Cloud& cloud, double max_range_m = 40);
  /// Occupied voxels whose centres lie in `zone` between min_z and max_z.
  [[nodiscard]] std::size_t occupied_in(const std::vector<site::Point2>& zone, double min_z,
                                        double max_z) const;
  /// Writes the map (OctoMap binary .bt). Throws SensingError.
  void write(const std::filesystem::path& path) const;
  [[nodiscard]] std::size_t leaves() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tandem::sensing
