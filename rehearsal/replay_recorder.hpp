#pragma once
// Samples a running twin into a Replay (replay.hpp): what the rehearsal records for the
// renderer while it runs.

#include <cstdint>
#include <string>
#include <vector>

#include "rehearsal/replay.hpp"
#include "site/site.hpp"
#include "twin/world.hpp"

namespace tandem::rehearsal {

/// Samples a world while it runs: poses every `pose_period_s`, the ground every
/// `terrain_period_s` where it changed (averaged onto cells of about `cell_m`).
class ReplayRecorder {
 public:
  ReplayRecorder(twin::World& world, const site::Site& site, double pose_period_s = 0.2,
                 double terrain_period_s = 1.0, double cell_m = 0.2);
  /// Call after each physics step; samples when a period has passed.
  void sample();
  /// The recording, with a last sample of everything at the world's time.
  [[nodiscard]] Replay finish();

 private:
  void sample_poses();
  void sample_terrain(bool force);
  [[nodiscard]] float coarse_height(int i, int j) const;

  twin::World& world_;
  std::vector<std::string> machines_;
  double pose_period_, terrain_period_;
  int factor_ = 1;  ///< fine cells per coarse cell along each axis
  double next_pose_ = 0, next_terrain_ = 0;
  std::uint64_t serial_ = 0;
  Replay replay_;
};

}  // namespace tandem::rehearsal
