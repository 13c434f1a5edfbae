#pragma once
// Planes fitted to height samples by weighted least squares: the local surface a
// height grid reads each cell's height from.

#include <optional>
#include <vector>

namespace tandem::sensing {

/// A height sample at (x, y) relative to where the plane is wanted, with its weight.
struct PlaneSample {
  double x, y, z, w;
};

/// z = at + dx x + dy y.
struct Plane {
  double at, dx, dy;
};

/// The weighted least-squares plane through `samples`, or nothing when they lie along
/// a line (one ring's returns: the tilt across it is free) or weigh nothing.
/// `min_spread` is the least spread of their positions across that line that counts
/// as fixing a tilt (one standard deviation, in the samples' units).
[[nodiscard]] std::optional<Plane> fit_plane(const std::vector<PlaneSample>& samples,
                                             double min_spread);

/// `fit_plane`, refitted once without the samples the first plane misses by more
/// than `tolerance` (a stray return would tilt it); those are removed from `samples`.
[[nodiscard]] std::optional<Plane> fit_plane_robustly(std::vector<PlaneSample>& samples,
                                                      double min_spread, double tolerance);

}  // namespace tandem::sensing
