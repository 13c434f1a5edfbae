#include "twin/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::twin {
namespace {

constexpr int kBlock = 16;
constexpr double kInf = std::numeric_limits<double>::infinity();

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// Slab test of a ray against a box; the entry distance if it enters within range.
std::optional<double> hit_box(const OrientedBox& b, const Vec3& o, const Vec3& d, double range) {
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

// Clips t to where the ray's (x, y) lies inside [x0, x1) x [y0, y1).
bool clip_xy(const Vec3& o, const Vec3& d, double x0, double x1, double y0, double y1, double& t0,
             double& t1) {
  for (const auto& [p, v, lo, hi] : {std::tuple{o.x, d.x, x0, x1}, std::tuple{o.y, d.y, y0, y1}}) {
    if (std::abs(v) < 1e-12) {
      if (p < lo || p >= hi) return false;
      continue;
    }
    double a = (lo - p) / v, b = (hi - p) / v;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// 2D DDA over cells of size `cell` from t0 to t1; calls visit(i, j, t_enter, t_exit)
// until it returns true (a hit).
template <typename Visit>
bool walk(const Vec3& o, const Vec3& d, double gx, double gy, double cell, int nx, int ny,
          double t0, double t1, Visit visit) {
  const double px = o.x + d.x * t0 - gx, py = o.y + d.y * t0 - gy;
  int i = std::clamp(static_cast<int>(std::floor(px / cell)), 0, nx - 1);
  int j = std::clamp(static_cast<int>(std::floor(py / cell)), 0, ny - 1);
  const int si = d.x > 0 ? 1 : -1, sj = d.y > 0 ? 1 : -1;
  const double dtx = std::abs(d.x) > 1e-12 ? cell / std::abs(d.x) : kInf;
  const double dty = std::abs(d.y) > 1e-12 ? cell / std::abs(d.y) : kInf;
  double tx = std::abs(d.x) > 1e-12
                  ? t0 + ((d.x > 0 ? (i + 1) * cell - px : px - i * cell) / std::abs(d.x))
                  : kInf;
  double ty = std::abs(d.y) > 1e-12
                  ? t0 + ((d.y > 0 ? (j + 1) * cell - py : py - j * cell) / std::abs(d.y))
                  : kInf;
  double t = t0;
  while (t < t1) {
    const double next = std::min({tx, ty, t1});
    if (visit(i, j, t, next)) return true;
    t = next;
    if (tx < ty) {
      i += si;
      tx += dtx;
    } else {
      j += sj;
      ty += dty;
    }
    if (i < 0 || j < 0 || i >= nx || j >= ny) break;
  }
  return false;
}

// Where a ray crossing a column of top `h` over [ta, tb] meets it, if it does.
std::optional<double> hit_column(double oz, double dz, double h, double ta, double tb) {
  const double za = oz + dz * ta;
  if (za <= h) return ta;  // enters through the side (or starts inside)
  const double zb = oz + dz * tb;
  if (zb > h) return std::nullopt;
  return (h - oz) / dz;  // comes down onto the top
}

}  // namespace

RayCaster::RayCaster(const SceneView& scene) : scene_(scene) {
  for (std::size_t k = 0; k < scene.boxes.size(); ++k) {
    const std::size_t m = static_cast<std::size_t>(scene.boxes[k].machine);
    if (bounds_.size() <= m) bounds_.resize(m + 1);
    bounds_[m].boxes.push_back(k);
  }
  for (Bound& b : bounds_) {
    if (b.boxes.empty()) continue;
    Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    for (std::size_t k : b.boxes) {
      const OrientedBox& box = scene.boxes[k];
      const double r = std::sqrt(box.half[0] * box.half[0] + box.half[1] * box.half[1] +
                                 box.half[2] * box.half[2]);
      lo = {std::min(lo.x, box.centre.x - r), std::min(lo.y, box.centre.y - r),
            std::min(lo.z, box.centre.z - r)};
      hi = {std::max(hi.x, box.centre.x + r), std::max(hi.y, box.centre.y + r),
            std::max(hi.z, box.centre.z + r)};
    }
    b.centre = {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
    b.radius = 0.5 * std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                               (hi.z - lo.z) * (hi.z - lo.z));
  }
  // A bed belongs to the machine whose bound contains its centre.
  for (std::size_t k = 0; k < scene.beds.size(); ++k) {
    for (Bound& b : bounds_) {
      const Vec3 d = sub(scene.beds[k].frame.origin, b.centre);
      if (!b.boxes.empty() && dot(d, d) <= b.radius * b.radius) {
        b.beds.push_back(k);
        break;
      }
    }
  }
  const terrain::Heightfield& g = *scene.ground;
  blocks_x_ = (g.nx() + kBlock - 1) / kBlock;
  blocks_y_ = (g.ny() + kBlock - 1) / kBlock;
  block_max_.assign(static_cast<std::size_t>(blocks_x_) * static_cast<std::size_t>(blocks_y_),
                    -kInf);
  const double* h = g.data();
  ground_max_ = -kInf;
  for (int j = 0; j < g.ny(); ++j) {
    double* row =
        &block_max_[static_cast<std::size_t>(j / kBlock) * static_cast<std::size_t>(blocks_x_)];
    const double* cells = h + static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx());
    for (int i = 0; i < g.nx(); ++i) row[i / kBlock] = std::max(row[i / kBlock], cells[i]);
  }
  for (double v : block_max_) ground_max_ = std::max(ground_max_, v);
}

std::optional<double> RayCaster::cast_ground(const Vec3& o, const Vec3& d, double t0,
                                             double t1) const {
  const terrain::Heightfield& g = *scene_.ground;
  const double c = g.cell_size();
  const double gx = g.cell_x(0) - c / 2, gy = g.cell_y(0) - c / 2;
  if (!clip_xy(o, d, gx, gx + g.nx() * c, gy, gy + g.ny() * c, t0, t1)) return std::nullopt;
  // Nothing above the highest column: start where the ray comes down to it.
  if (d.z < 0)
    t0 = std::max(t0, (ground_max_ - o.z) / d.z);
  else if (o.z + d.z * t0 > ground_max_)
    return std::nullopt;
  if (t0 > t1) return std::nullopt;
  std::optional<double> found;
  const double* h = g.data();
  const double bc = c * kBlock;
  walk(o, d, gx, gy, bc, blocks_x_, blocks_y_, t0, t1, [&](int bi, int bj, double ta, double tb) {
    const double top =
        block_max_[static_cast<std::size_t>(bj) * static_cast<std::size_t>(blocks_x_) +
                   static_cast<std::size_t>(bi)];
    if (std::min(o.z + d.z * ta, o.z + d.z * tb) > top) return false;  // passes above the block
    const int i0 = bi * kBlock, j0 = bj * kBlock;
    const int ni = std::min(kBlock, g.nx() - i0), nj = std::min(kBlock, g.ny() - j0);
    return walk(
        o, d, gx + i0 * c, gy + j0 * c, c, ni, nj, ta, tb, [&](int i, int j, double ca, double cb) {
          const double col = h[static_cast<std::size_t>(j0 + j) * static_cast<std::size_t>(g.nx()) +
                               static_cast<std::size_t>(i0 + i)];
          found = hit_column(o.z, d.z, col, ca, cb);
          return found.has_value();
        });
  });
  return found;
}

std::optional<double> RayCaster::cast_bed(const BedSurface& bed, const Vec3& o, const Vec3& d,
                                          double range) const {
  const terrain::Heightfield& s = *bed.soil;
  // The ray in the bed's frame.
  const Vec3 rel = sub(o, bed.frame.origin);
  const Vec3 lo{dot(rel, bed.frame.axis[0]), dot(rel, bed.frame.axis[1]),
                dot(rel, bed.frame.axis[2])};
  const Vec3 ld{dot(d, bed.frame.axis[0]), dot(d, bed.frame.axis[1]), dot(d, bed.frame.axis[2])};
  const double c = s.cell_size();
  const double gx = s.cell_x(0) - c / 2, gy = s.cell_y(0) - c / 2;
  double t0 = 0, t1 = range;
  if (!clip_xy(lo, ld, gx, gx + s.nx() * c, gy, gy + s.ny() * c, t0, t1)) return std::nullopt;
  std::optional<double> found;
  walk(lo, ld, gx, gy, c, s.nx(), s.ny(), t0, t1, [&](int i, int j, double ta, double tb) {
    const double h = s.height(i, j);
    if (h <= 1e-6) return false;  // the floor itself is a box
    found = hit_column(lo.z, ld.z, h, ta, tb);
    return found.has_value();
  });
  return found;
}

std::optional<double> RayCaster::cast(const Vec3& o, const Vec3& d, double range) const {
  double best = range;
  bool any = false;
  for (const Bound& bound : bounds_) {
    // Closest approach of the ray to the sphere's centre.
    const Vec3 rel = sub(bound.centre, o);
    const double along = dot(rel, d);
    if (along < -bound.radius || along - bound.radius > best) continue;
    if (dot(rel, rel) - along * along > bound.radius * bound.radius) continue;
    for (std::size_t k : bound.boxes) {
      if (auto t = hit_box(scene_.boxes[k], o, d, best)) {
        best = *t;
        any = true;
      }
    }
    for (std::size_t k : bound.beds) {
      if (auto t = cast_bed(scene_.beds[k], o, d, best); t && *t < best) {
        best = *t;
        any = true;
      }
    }
  }
  if (auto t = cast_ground(o, d, 0, best); t && *t <= best) return t;
  return any ? std::optional<double>(best) : std::nullopt;
}

}  // namespace tandem::twin
