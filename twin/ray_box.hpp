#pragma once
// A ray against an oriented box, shared by the caster and the scene's changes (twin/
// internal): the slab test, and a sphere test before it that turns most rays away.

#include <algorithm>
#include <cmath>
#include <optional>

#include "twin/collision_scene.hpp"

namespace tandem::twin::ray_box {

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// Whether the ray from `o` along `d` within `range` comes near enough to box `b` (its
// circumscribed sphere, grown by far more than the slab test's rounding) to be worth
// the slab test's six divisions: most rays near a machine miss most of its boxes.
inline bool may_hit_box(const OrientedBox& b, const Vec3& o, const Vec3& d, double range) {
  const Vec3 to = sub(b.centre, o);
  const double r2 =
      (b.half[0] * b.half[0] + b.half[1] * b.half[1] + b.half[2] * b.half[2]) * (1 + 1e-9) + 1e-9;
  const double along = dot(to, d);
  if (dot(to, to) - along * along > r2) return false;                 // beside it
  if (along < 0 && along * along > r2) return false;                  // behind
  return !(along > range && (along - range) * (along - range) > r2);  // beyond
}

// Slab test of a ray against a box; the entry distance if it enters within range.
inline std::optional<double> hit_box(const OrientedBox& b, const Vec3& o, const Vec3& d,
                                     double range) {
  const Vec3 rel = sub(o, b.centre);
  double t0 = 0, t1 = range;
  for (int k = 0; k < 3; ++k) {
    const double p = dot(rel, b.axis[k]), v = dot(d, b.axis[k]);
    if (std::abs(v) < 1e-12) {
      if (std::abs(p) > b.half[k]) return std::nullopt;
      continue;
    }
    double a = (-b.half[k] - p) / v, c = (b.half[k] - p) / v;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

}  // namespace tandem::twin::ray_box
