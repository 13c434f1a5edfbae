#pragma once
// Crawler tracks following waypoints: turn on the spot when the heading is far off,
// otherwise drive with a proportional heading correction, slowing to stop at the last
// waypoint and turning to its heading. Speed and yaw rate are rate-limited. Track slip
// adds seeded noise to the yaw rate, which the heading correction absorbs.

#include <random>
#include <vector>

#include "hal/machine.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::twin {

struct TrackState {
  double x = 0, y = 0, yaw = 0;
  double speed = 0;     ///< m/s along the heading
  double yaw_rate = 0;  ///< rad/s
  /// The base as it rests on the ground under the tracks (twin/ground_contact.hpp):
  /// height of the track centre, pitch (front up) and roll (left side up), radians.
  double z = 0, pitch = 0, roll = 0;
};

struct TrackGoal {
  std::vector<hal::Pose3> waypoints;
  std::size_t next = 0;     ///< waypoint being driven to
  bool final_turn = false;  ///< at the last waypoint, turning to its heading
};

/// Yaw of a waypoint's quaternion (rotation about z).
[[nodiscard]] double waypoint_yaw(const hal::Pose3& p);

/// Steps the tracks toward the goal; returns true when the last waypoint is reached
/// and its heading taken. `slip` is the standard deviation of the yaw-rate noise as a
/// fraction of the yaw rate plus speed (0 for none).
bool step_tracks(TrackState& s, TrackGoal& goal, const TrackLimits& limits, double dt, double slip,
                 std::mt19937_64& rng);

/// Brakes the tracks toward rest; returns true at rest.
bool brake_tracks(TrackState& s, const TrackLimits& limits, double dt);

}  // namespace tandem::twin
