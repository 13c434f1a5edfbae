#include "twin/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "twin/ray_box.hpp"

namespace tandem::twin {

using namespace ray_box;
namespace {

constexpr int kBlock = 16;
constexpr double kInf = std::numeric_limits<double>::infinity();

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
  build_bounds();
  const terrain::Heightfield& g = *scene.ground;
  chunks_x_ = (g.nx() + kBlock - 1) / kBlock;
  chunks_y_ = (g.ny() + kBlock - 1) / kBlock;
  const std::size_t chunks =
      static_cast<std::size_t>(chunks_x_) * static_cast<std::size_t>(chunks_y_);
  chunk_max_.assign(chunks, -kInf);
  chunk_min_.assign(chunks, kInf);
  blocks_x_ = std::max(1, (g.nx() - 1 + kBlock - 1) / kBlock);
  blocks_y_ = std::max(1, (g.ny() - 1 + kBlock - 1) / kBlock);
  const std::size_t blocks =
      static_cast<std::size_t>(blocks_x_) * static_cast<std::size_t>(blocks_y_);
  block_max_.assign(blocks, -kInf);
  block_min_.assign(blocks, kInf);
  build_blocks({0, 0, g.nx(), g.ny()});
  ground_serial_ = g.serial();
}

void RayCaster::update(const SceneView& scene) {
  const terrain::Heightfield& g = *scene.ground;
  const terrain::Heightfield& was = *scene_.ground;
  std::optional<terrain::CellWindow> changed;
  if (&g == &was && g.nx() == was.nx() && g.ny() == was.ny())
    changed = g.changed_since(ground_serial_);
  if (!changed && !(g.nx() == was.nx() && g.ny() == was.ny())) {
    *this = RayCaster(scene);
    return;
  }
  scene_ = scene;
  build_bounds();
  if (!changed) {
    build_blocks({0, 0, g.nx(), g.ny()});
  } else if (!changed->empty()) {
    build_blocks(*changed);
  }
  ground_serial_ = g.serial();
}

void RayCaster::build_bounds() {
  const SceneView& scene = scene_;
  bounds_.clear();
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
}

void RayCaster::build_blocks(const terrain::CellWindow& cells) {
  const terrain::Heightfield& g = *scene_.ground;
  const double* h = g.data();
  // The chunks of kBlock x kBlock cells the window touches.
  const int ci0 = cells.i0 / kBlock, ci1 = (cells.i1 - 1) / kBlock;
  const int cj0 = cells.j0 / kBlock, cj1 = (cells.j1 - 1) / kBlock;
  for (int cj = cj0; cj <= cj1; ++cj) {
    for (int ci = ci0; ci <= ci1; ++ci) {
      double top = -kInf, bottom = kInf;
      for (int j = cj * kBlock; j < std::min(g.ny(), (cj + 1) * kBlock); ++j) {
        const double* row = h + static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx());
        for (int i = ci * kBlock; i < std::min(g.nx(), (ci + 1) * kBlock); ++i) {
          top = std::max(top, row[i]);
          bottom = std::min(bottom, row[i]);
        }
      }
      const std::size_t k = static_cast<std::size_t>(cj) * static_cast<std::size_t>(chunks_x_) +
                            static_cast<std::size_t>(ci);
      chunk_max_[k] = top;
      chunk_min_[k] = bottom;
    }
  }
  // Blocks of kBlock x kBlock squares between cell centres. A block's squares reach
  // the first centres of the next blocks, so its bound is the maximum of the cells of
  // its own chunk and the next ones (safe, if a little loose): chunk c bounds blocks
  // c - 1 and c.
  for (int bj = std::max(0, cj0 - 1); bj <= std::min(blocks_y_ - 1, cj1); ++bj) {
    for (int bi = std::max(0, ci0 - 1); bi <= std::min(blocks_x_ - 1, ci1); ++bi) {
      const std::size_t b = static_cast<std::size_t>(bj) * static_cast<std::size_t>(blocks_x_) +
                            static_cast<std::size_t>(bi);
      block_max_[b] = -kInf;
      block_min_[b] = kInf;
      for (int dj = 0; dj <= 1; ++dj) {
        for (int di = 0; di <= 1; ++di) {
          if (bi + di >= chunks_x_ || bj + dj >= chunks_y_) continue;
          const std::size_t k =
              static_cast<std::size_t>(bj + dj) * static_cast<std::size_t>(chunks_x_) +
              static_cast<std::size_t>(bi + di);
          block_max_[b] = std::max(block_max_[b], chunk_max_[k]);
          block_min_[b] = std::min(block_min_[b], chunk_min_[k]);
        }
      }
    }
  }
  ground_max_ = -kInf;
  ground_min_ = kInf;
  for (double v : block_max_) ground_max_ = std::max(ground_max_, v);
  for (double v : block_min_) ground_min_ = std::min(ground_min_, v);
}

GroundRect RayCaster::blocks_over(const terrain::CellWindow& cells) const {
  const terrain::Heightfield& g = *scene_.ground;
  const double c = g.cell_size(), span = c * kBlock;
  const int bi0 = std::max(0, cells.i0 / kBlock - 1),
            bi1 = std::min(blocks_x_ - 1, (cells.i1 - 1) / kBlock);
  const int bj0 = std::max(0, cells.j0 / kBlock - 1),
            bj1 = std::min(blocks_y_ - 1, (cells.j1 - 1) / kBlock);
  // A cell of margin on every side: the squares of a block run to the next centres.
  return {g.cell_x(0) + bi0 * span - c, g.cell_y(0) + bj0 * span - c,
          g.cell_x(0) + (bi1 + 1) * span + c, g.cell_y(0) + (bj1 + 1) * span + c};
}

SceneMark RayCaster::mark() const {
  SceneMark m;
  m.ground = scene_.ground;
  m.ground_serial = ground_serial_;
  m.ground_min = ground_min_;
  m.ground_max = ground_max_;
  m.boxes = scene_.boxes;
  for (const BedSurface& b : scene_.beds) {
    m.bed_frames.push_back(b.frame);
    m.bed_serials.push_back(b.soil->serial());
  }
  for (const Bound& b : bounds_) m.bounds.push_back({b.centre, b.radius});
  return m;
}

std::optional<SceneChanges> RayCaster::changes_since(const SceneMark& m) const {
  if (m.ground != scene_.ground || m.boxes.size() != scene_.boxes.size() ||
      m.bed_frames.size() != scene_.beds.size() || m.bounds.size() != bounds_.size())
    return std::nullopt;
  const std::optional<terrain::CellWindow> cells = scene_.ground->changed_since(m.ground_serial);
  if (!cells) return std::nullopt;
  SceneChanges out;
  if (!cells->empty()) {
    // Between the lowest and highest ground then or now: above and below the heights
    // the changed cells had, a ray's path over them is decided by nothing they changed.
    GroundRect g = blocks_over(*cells);
    g.z0 = std::min(m.ground_min, ground_min_);
    g.z1 = std::max(m.ground_max, ground_max_);
    out.ground.push_back(g);
  }
  // A ray that meets neither place of a box that moved meets what it met before: a
  // machine's bound only culls boxes the ray misses anyway.
  const std::size_t machines = bounds_.size() - scene_.beds.size();
  std::vector<SceneChanges::Moved> moved(machines);
  for (std::size_t k = 0; k < m.boxes.size(); ++k) {
    if (m.boxes[k].machine != scene_.boxes[k].machine) return std::nullopt;
    if (m.boxes[k] == scene_.boxes[k]) continue;
    std::vector<OrientedBox>& boxes = moved[static_cast<std::size_t>(m.boxes[k].machine)].boxes;
    for (const OrientedBox* b : {&m.boxes[k], &scene_.boxes[k]}) {
      boxes.push_back(*b);
      for (double& h : boxes.back().half) h += SceneChanges::kMargin;
    }
  }
  for (std::size_t k = 0; k < machines; ++k) {
    if (moved[k].boxes.empty()) continue;
    moved[k].before = m.bounds[k];
    moved[k].after = {bounds_[k].centre, bounds_[k].radius};
    out.machines.push_back(std::move(moved[k]));
  }
  for (std::size_t k = 0; k < scene_.beds.size(); ++k) {
    if (m.bed_frames[k] == scene_.beds[k].frame &&
        m.bed_serials[k] == scene_.beds[k].soil->serial())
      continue;
    out.volumes.push_back(m.bounds[machines + k]);
    out.volumes.push_back({bounds_[machines + k].centre, bounds_[machines + k].radius});
  }
  return out;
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
  // Nothing above the highest point. The walk still starts where the ray enters the
  // grid, not where it comes down to that height: the distance found must not depend
  // on the ground elsewhere (an incremental scan reuses it while that changes).
  if (d.z < 0 ? (ground_max_ - o.z) / d.z > t1 : o.z + d.z * t0 > ground_max_) return std::nullopt;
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
      if (!may_hit_box(scene_.boxes[k], o, d, best)) continue;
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
