// Where a scene differs from a mark (SceneChanges, twin/ray_caster.hpp): whether a ray's
// path crosses a change, and balls around the changes for culling whole sets of rays.

#include <algorithm>
#include <cmath>

#include "twin/ray_box.hpp"
#include "twin/ray_caster.hpp"

namespace tandem::twin {

using namespace ray_box;

bool SceneChanges::crosses(const Vec3& o, const Vec3& d, double length, std::uint64_t which) const {
  const auto meets = [&](const Sphere& s) {
    const Vec3 rel = sub(s.centre, o);
    const double along = dot(rel, d), r = s.radius + kMargin;
    return along >= -r && along - r <= length && dot(rel, rel) - along * along <= r * r;
  };
  // Bit k stands for bounds()[k]; the last bit for it and every one past it.
  std::size_t k = 0;
  const auto wanted = [&] {
    const std::size_t bit = std::min<std::size_t>(k++, 63);
    return ((which >> bit) & 1u) != 0;
  };
  for (const Moved& m : machines) {
    if (which == ~std::uint64_t{0} && !meets(m.before) && !meets(m.after)) {
      k += m.boxes.size();
      continue;
    }
    for (const OrientedBox& b : m.boxes) {
      if (wanted() && hit_box(b, o, d, length + kMargin)) return true;
    }
  }
  for (const Sphere& s : volumes) {
    if (wanted() && meets(s)) return true;
  }
  for (const GroundRect& g : ground) {
    if (!wanted()) continue;
    double t0 = 0, t1 = length + kMargin;
    if (!clip_xy(o, d, g.x0, g.x1, g.y0, g.y1, t0, t1)) continue;
    // Over the rectangle, the ray must come within the heights the ground had there.
    const double za = o.z + d.z * t0, zb = o.z + d.z * t1;
    if (std::min(za, zb) <= g.z1 + kMargin && std::max(za, zb) >= g.z0 - kMargin) return true;
  }
  return false;
}

std::vector<Sphere> SceneChanges::bounds() const {
  std::vector<Sphere> out;
  for (const Moved& m : machines) {
    for (const OrientedBox& b : m.boxes) {
      out.push_back({b.centre, std::sqrt(b.half[0] * b.half[0] + b.half[1] * b.half[1] +
                                         b.half[2] * b.half[2])});
    }
  }
  out.insert(out.end(), volumes.begin(), volumes.end());
  for (const GroundRect& g : ground) {
    const double hx = (g.x1 - g.x0) / 2, hy = (g.y1 - g.y0) / 2, hz = (g.z1 - g.z0) / 2;
    out.push_back({{g.x0 + hx, g.y0 + hy, g.z0 + hz}, std::sqrt(hx * hx + hy * hy + hz * hz)});
  }
  return out;
}

}  // namespace tandem::twin
