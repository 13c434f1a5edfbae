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

// Möller-Trumbore: the distance along the ray to triangle (a, b, c), if it hits.
std::optional<double> hit_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b,
                                   const Vec3& c) {
  const Vec3 e1 = sub(b, a), e2 = sub(c, a);
  const Vec3 p{d.y * e2.z - d.z * e2.y, d.z * e2.x - d.x * e2.z, d.x * e2.y - d.y * e2.x};
  const double det = dot(e1, p);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const double inv = 1 / det;
  const Vec3 s = sub(o, a);
  const double u = dot(s, p) * inv;
  if (u < -1e-9 || u > 1 + 1e-9) return std::nullopt;
  const Vec3 q{s.y * e1.z - s.z * e1.y, s.z * e1.x - s.x * e1.z, s.x * e1.y - s.y * e1.x};
  const double v = dot(d, q) * inv;
  if (v < -1e-9 || u + v > 1 + 1e-9) return std::nullopt;
  const double t = dot(e2, q) * inv;
  if (t < 0) return std::nullopt;
  return t;
}

// The surface through the heights at cell centres, two triangles per square of four
// centres (as Bullet's heightfield is): soil has slopes, not steps. `x0, y0` is the
// square's corner centre (i, j); hits are taken within [ta, tb] only.
std::optional<double> hit_square(const Vec3& o, const Vec3& d, double x0, double y0, double c,
                                 double h00, double h10, double h01, double h11, double ta,
                                 double tb) {
  if (h00 == h10 && h00 == h01 && h00 == h11) {  // flat (most of a site): one plane
    if (std::abs(d.z) < 1e-12) return std::nullopt;
    const double t = (h00 - o.z) / d.z;
    if (t >= ta - 1e-9 && t <= tb + 1e-9 && t >= 0) return t;
    return std::nullopt;
  }
  const Vec3 v00{x0, y0, h00}, v10{x0 + c, y0, h10}, v01{x0, y0 + c, h01}, v11{x0 + c, y0 + c, h11};
  std::optional<double> best;
  for (const auto& t : {hit_triangle(o, d, v00, v10, v11), hit_triangle(o, d, v00, v11, v01)}) {
    if (t && *t >= ta - 1e-9 && *t <= tb + 1e-9 && (!best || *t < *best)) best = t;
  }
  return best;
}

}  // namespace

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
  // Each bed is its own bound, around its soil up to the highest heap: a bed lies at
  // the edge of another machine's bound as often as inside it (the excavator's reaches
  // over the truck), and a ray culled by that bound would pass through the soil.
  for (std::size_t k = 0; k < scene.beds.size(); ++k) {
    const BedSurface& bed = scene.beds[k];
    const terrain::Heightfield& soil = *bed.soil;
    double top = 0;
    for (int j = 0; j < soil.ny(); ++j) {
      for (int i = 0; i < soil.nx(); ++i) top = std::max(top, soil.height(i, j));
    }
    const double half_x = soil.nx() * soil.cell_size() / 2 + soil.cell_size(),
                 half_y = soil.ny() * soil.cell_size() / 2 + soil.cell_size();
    const double mid_x = (soil.cell_x(0) + soil.cell_x(soil.nx() - 1)) / 2,
                 mid_y = (soil.cell_y(0) + soil.cell_y(soil.ny() - 1)) / 2;
    const Frame& f = bed.frame;
    Bound b;
    b.centre = {f.origin.x + mid_x * f.axis[0].x + mid_y * f.axis[1].x + top / 2 * f.axis[2].x,
                f.origin.y + mid_x * f.axis[0].y + mid_y * f.axis[1].y + top / 2 * f.axis[2].y,
                f.origin.z + mid_x * f.axis[0].z + mid_y * f.axis[1].z + top / 2 * f.axis[2].z};
    b.radius = std::sqrt(half_x * half_x + half_y * half_y + top * top / 4) + 1e-3;
    b.beds.push_back(k);
    bounds_.push_back(std::move(b));
  }
  const terrain::Heightfield& g = *scene.ground;
  // Blocks of kBlock x kBlock squares between cell centres. A block's squares reach
  // the first centres of the next blocks, so its bound is the maximum of the cells of
  // its own and the next blocks (safe, if a little loose).
  blocks_x_ = std::max(1, (g.nx() - 1 + kBlock - 1) / kBlock);
  blocks_y_ = std::max(1, (g.ny() - 1 + kBlock - 1) / kBlock);
  const int cx = (g.nx() + kBlock - 1) / kBlock, cy = (g.ny() + kBlock - 1) / kBlock;
  const std::size_t chunks = static_cast<std::size_t>(cx) * static_cast<std::size_t>(cy);
  std::vector<double> cells_max(chunks, -kInf), cells_min(chunks, kInf);
  const double* h = g.data();
  for (int j = 0; j < g.ny(); ++j) {
    const std::size_t row = static_cast<std::size_t>(j / kBlock) * static_cast<std::size_t>(cx);
    const double* cells = h + static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx());
    for (int i = 0; i < g.nx(); ++i) {
      const std::size_t k = row + static_cast<std::size_t>(i / kBlock);
      cells_max[k] = std::max(cells_max[k], cells[i]);
      cells_min[k] = std::min(cells_min[k], cells[i]);
    }
  }
  const std::size_t blocks =
      static_cast<std::size_t>(blocks_x_) * static_cast<std::size_t>(blocks_y_);
  block_max_.assign(blocks, -kInf);
  block_min_.assign(blocks, kInf);
  for (int bj = 0; bj < blocks_y_; ++bj) {
    for (int bi = 0; bi < blocks_x_; ++bi) {
      const std::size_t b = static_cast<std::size_t>(bj) * static_cast<std::size_t>(blocks_x_) +
                            static_cast<std::size_t>(bi);
      for (int dj = 0; dj <= 1; ++dj) {
        for (int di = 0; di <= 1; ++di) {
          if (bi + di >= cx || bj + dj >= cy) continue;
          const std::size_t k = static_cast<std::size_t>(bj + dj) * static_cast<std::size_t>(cx) +
                                static_cast<std::size_t>(bi + di);
          block_max_[b] = std::max(block_max_[b], cells_max[k]);
          block_min_[b] = std::min(block_min_[b], cells_min[k]);
        }
      }
    }
  }
  ground_max_ = -kInf;
  for (double v : block_max_) ground_max_ = std::max(ground_max_, v);
}

std::optional<double> RayCaster::cast_ground(const Vec3& o, const Vec3& d, double t0,
                                             double t1) const {
  const terrain::Heightfield& g = *scene_.ground;
  const double c = g.cell_size();
  // The surface spans the cell centres.
  const double gx = g.cell_x(0), gy = g.cell_y(0);
  const int sx = g.nx() - 1, sy = g.ny() - 1;
  if (sx < 1 || sy < 1) return std::nullopt;
  if (!clip_xy(o, d, gx, gx + sx * c, gy, gy + sy * c, t0, t1)) return std::nullopt;
  // Nothing above the highest point: start where the ray comes down to it.
  if (d.z < 0)
    t0 = std::max(t0, (ground_max_ - o.z) / d.z);
  else if (o.z + d.z * t0 > ground_max_)
    return std::nullopt;
  if (t0 > t1) return std::nullopt;
  std::optional<double> found;
  const double* h = g.data();
  const std::size_t stride = static_cast<std::size_t>(g.nx());
  auto at = [&](int i, int j) {
    return h[static_cast<std::size_t>(j) * stride + static_cast<std::size_t>(i)];
  };
  const double bc = c * kBlock;
  walk(o, d, gx, gy, bc, blocks_x_, blocks_y_, t0, t1, [&](int bi, int bj, double ta, double tb) {
    const std::size_t block = static_cast<std::size_t>(bj) * static_cast<std::size_t>(blocks_x_) +
                              static_cast<std::size_t>(bi);
    const double top = block_max_[block];
    if (std::min(o.z + d.z * ta, o.z + d.z * tb) > top) return false;  // passes above the block
    if (block_min_[block] == top) {  // flat (most of a site): the block is one plane
      if (std::abs(d.z) < 1e-12) return false;
      const double t = (top - o.z) / d.z;
      if (t < ta - 1e-9 || t > tb + 1e-9 || t < 0) return false;
      found = t;
      return true;
    }
    const int i0 = bi * kBlock, j0 = bj * kBlock;
    const int ni = std::min(kBlock, sx - i0), nj = std::min(kBlock, sy - j0);
    if (ni <= 0 || nj <= 0) return false;
    return walk(o, d, gx + i0 * c, gy + j0 * c, c, ni, nj, ta, tb,
                [&](int i, int j, double ca, double cb) {
                  const int a = i0 + i, b = j0 + j;
                  const double h00 = at(a, b), h10 = at(a + 1, b), h01 = at(a, b + 1),
                               h11 = at(a + 1, b + 1);
                  if (std::min(o.z + d.z * ca, o.z + d.z * cb) > std::max({h00, h10, h01, h11}))
                    return false;
                  found = hit_square(o, d, gx + a * c, gy + b * c, c, h00, h10, h01, h11, ca, cb);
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
  // Squares between cell centres, one ring beyond them (heights held at the edge) so
  // that the surface reaches the walls; clipped to the inside of the bed.
  const double gx = s.cell_x(0) - c, gy = s.cell_y(0) - c;
  const double x0 = s.cell_x(0) - c / 2, y0 = s.cell_y(0) - c / 2;
  double t0 = 0, t1 = range;
  if (!clip_xy(lo, ld, x0, x0 + s.nx() * c, y0, y0 + s.ny() * c, t0, t1)) return std::nullopt;
  auto at = [&](int i, int j) {
    return s.height(std::clamp(i, 0, s.nx() - 1), std::clamp(j, 0, s.ny() - 1));
  };
  std::optional<double> found;
  walk(lo, ld, gx, gy, c, s.nx() + 1, s.ny() + 1, t0, t1, [&](int i, int j, double ta, double tb) {
    const double h00 = at(i - 1, j - 1), h10 = at(i, j - 1), h01 = at(i - 1, j), h11 = at(i, j);
    if (std::max({h00, h10, h01, h11}) <= 1e-6) return false;  // the floor itself is a box
    if (std::min(lo.z + ld.z * ta, lo.z + ld.z * tb) > std::max({h00, h10, h01, h11})) return false;
    found = hit_square(lo, ld, gx + i * c, gy + j * c, c, h00, h10, h01, h11, ta, tb);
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
