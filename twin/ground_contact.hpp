#pragma once
// Crawlers on the ground they drive over: the base rests as a rigid plate on the
// heightfield under its track footprint (height, pitch and roll from it), and a move is
// not taken into ground the tracks cannot climb: a slope past the machine's grade limit
// or a step past its step limit, heaps and cuts alike.

#include <random>
#include <string>

#include "twin/excavator_motion.hpp"
#include "twin/track_drive.hpp"

namespace tandem::twin {

struct BaseRest {
  double z = 0, pitch = 0, roll = 0;
};

/// Where a base of the footprint in `limits` comes to rest at (x, y) heading `yaw`: the
/// least-squares plane through the ground under the footprint, raised until no ground
/// point is above it (the plate lies on the highest points).
[[nodiscard]] BaseRest rest_on_ground(const SoilContext& ground, const TrackLimits& limits,
                                      double x, double y, double yaw);

/// Why tracks at (x, y) heading `yaw`, moving forward (`direction` 1) or back (-1), cannot
/// go on: "blocked by a 0.60 m step at (12.3, -4.1)", "blocked by a 67% slope at (...)
/// (limit 58%)"; empty when the ground ahead of the leading edge can be taken.
[[nodiscard]] std::string obstacle_ahead(const SoilContext& ground, const TrackLimits& limits,
                                         double x, double y, double yaw, int direction);

/// Puts the base at rest on the ground where the tracks stand.
void settle(TrackState& s, const SoilContext& ground, const TrackLimits& limits);

/// brake_tracks on the ground: the base settles where it comes to rest.
bool brake_on_ground(TrackState& s, const TrackLimits& limits, const SoilContext& ground,
                     double dt);

/// step_tracks on the ground: the base settles where it moves to; a move into an
/// obstacle is not taken (the tracks stop) and `blocked` says why.
bool drive_on_ground(TrackState& s, TrackGoal& goal, const TrackLimits& limits,
                     const SoilContext& ground, double dt, double slip, std::mt19937_64& rng,
                     std::string& blocked);

}  // namespace tandem::twin
