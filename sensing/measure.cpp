#include "sensing/measure.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::sensing {
namespace {

constexpr double kGroundClearance = 0.3;  // points lower than this are ground
constexpr double kMinSeen = 0.5;          // below this share of cells seen: occluded

struct Box2 {
  double x0, y0, x1, y1;
};

Box2 bounds(const std::vector<site::Point2>& zone, double margin) {
  Box2 b{1e18, 1e18, -1e18, -1e18};
  for (const site::Point2& p : zone) {
    b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
  }
  return {b.x0 - margin, b.y0 - margin, b.x1 + margin, b.y1 + margin};
}

// A height grid: the median height of the returns in each cell (a few returns off a
// wall's edge or a step's riser do not move it), then gaps filled by repeatedly
// averaging filled neighbours (a membrane over the holes).
class HeightGrid {
 public:
  HeightGrid(int nx, int ny) : nx_(nx), ny_(ny), values_(cells()) {}
  void add(int i, int j, double z) {
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
    values_[index(i, j)].push_back(static_cast<float>(z));
  }
  // Mean heights with gaps filled; `inside` selects the cells that count.
  template <typename Inside>
  std::vector<double> surface(Inside inside) const {
    std::vector<double> h(cells(), 0.0);
    std::vector<char> known(cells(), 0);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        if (!inside(i, j) || values_[index(i, j)].empty()) continue;
        h[index(i, j)] = height(index(i, j));
        known[index(i, j)] = 1;
      }
    }
    for (int pass = 0; pass < 200; ++pass) {
      bool changed = false;
      std::vector<char> next = known;
      for (int j = 0; j < ny_; ++j) {
        for (int i = 0; i < nx_; ++i) {
          if (known[index(i, j)] || !inside(i, j)) continue;
          double s = 0;
          int n = 0;
          for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= nx_ || b >= ny_ || !known[index(a, b)]) continue;
            s += h[index(a, b)];
            ++n;
          }
          if (n == 0) continue;
          h[index(i, j)] = s / n;
          next[index(i, j)] = 1;
          changed = true;
        }
      }
      known.swap(next);
      if (!changed) break;
    }
    return h;
  }
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }
  // Share of blocks of `n` x `n` cells with any return.
  [[nodiscard]] double coarse_seen(int n) const {
    int blocks = 0, seen = 0;
    for (int bj = 0; bj < ny_; bj += n) {
      for (int bi = 0; bi < nx_; bi += n) {
        ++blocks;
        bool any = false;
        for (int j = bj; j < std::min(ny_, bj + n) && !any; ++j) {
          for (int i = bi; i < std::min(nx_, bi + n) && !any; ++i)
            any = !values_[index(i, j)].empty();
        }
        seen += any;
      }
    }
    return blocks ? static_cast<double>(seen) / blocks : 0.0;
  }
  // Drops cells not joined to the ground by steps of at most `step` m (machine parts
  // standing over the soil): they count as unseen.
  template <typename Inside>
  void keep_connected_to_ground(Inside inside, double ground, double step) {
    std::vector<double> mean(cells(), 0.0);
    std::vector<char> reach(cells(), 0);
    std::vector<std::pair<int, int>> stack;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const std::size_t k = index(i, j);
        if (values_[k].empty() || !inside(i, j)) continue;
        mean[k] = height(k);
        if (mean[k] < ground) {
          reach[k] = 1;
          stack.push_back({i, j});
        }
      }
    }
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
          const std::size_t k = index(a, b);
          if (reach[k] || values_[k].empty() || !inside(a, b)) continue;
          if (std::abs(mean[k] - mean[index(i, j)]) > step) continue;
          reach[k] = 1;
          stack.push_back({a, b});
        }
      }
    }
    for (std::size_t k = 0; k < cells(); ++k) {
      if (!reach[k]) {
        values_[k].clear();
      }
    }
  }

 private:
  [[nodiscard]] std::size_t cells() const {
    return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  }
  [[nodiscard]] double height(std::size_t k) const { return median(values_[k]); }
  static double median(std::vector<float> v) {
    const std::size_t m = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
    if (v.size() % 2 == 1) return v[m];
    const float upper = v[m];
    return 0.5 * (double(*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m))) +
                  double(upper));
  }
  int nx_, ny_;
  std::vector<std::vector<float>> values_;
};

}  // namespace

std::vector<Cluster> clusters_near(const Cloud& cloud, const std::vector<site::Point2>& zone,
                                   double min_z, double max_z, double cell) {
  const Box2 b = bounds(zone, 4.0);
  const int nx = static_cast<int>(std::ceil((b.x1 - b.x0) / cell)),
            ny = static_cast<int>(std::ceil((b.y1 - b.y0) / cell));
  const auto at = [nx](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  };
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(nx) *
                                              static_cast<std::size_t>(ny));
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const Point& p = cloud.points[k];
    if (p.z < min_z || p.z > max_z || p.x < b.x0 || p.y < b.y0 || p.x >= b.x1 || p.y >= b.y1)
      continue;
    const int i = std::min(nx - 1, static_cast<int>((p.x - b.x0) / cell));
    const int j = std::min(ny - 1, static_cast<int>((p.y - b.y0) / cell));
    cells[at(i, j)].push_back(k);
  }
  std::vector<char> seen(cells.size(), 0);
  std::vector<Cluster> out;
  for (int sj = 0; sj < ny; ++sj) {
    for (int si = 0; si < nx; ++si) {
      if (seen[at(si, sj)] || cells[at(si, sj)].empty()) continue;
      Cluster c;
      std::vector<std::pair<int, int>> stack{{si, sj}};
      seen[at(si, sj)] = 1;
      while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        const std::vector<std::size_t>& here = cells[at(i, j)];
        c.members.insert(c.members.end(), here.begin(), here.end());
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, bb = j + dj;
            if (a < 0 || bb < 0 || a >= nx || bb >= ny || seen[at(a, bb)] ||
                cells[at(a, bb)].empty())
              continue;
            seen[at(a, bb)] = 1;
            stack.push_back({a, bb});
          }
        }
      }
      c.points = c.members.size();
      double sx = 0, sy = 0;
      c.top = -1e18;
      for (std::size_t k : c.members) {
        const Point& p = cloud.points[k];
        sx += p.x;
        sy += p.y;
        c.top = std::max(c.top, double(p.z));
        c.points_in_zone += site::point_in_polygon(zone, {p.x, p.y});
      }
      c.cx = sx / static_cast<double>(c.points);
      c.cy = sy / static_cast<double>(c.points);
      out.push_back(std::move(c));
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Cluster& l, const Cluster& r) { return l.points > r.points; });
  return out;
}

Presence machine_in_zone(const Cloud& cloud, const site::Place& zone,
                         const site::SensingRule& rule) {
  const double top_max = rule.max_height_m > 0 ? rule.max_height_m : 6.0;
  // Machines are told apart by their bodies near the ground: an arm reaching over a
  // truck would join the two into one cluster higher up.
  constexpr double kBody = 2.2;
  Presence out;
  for (Cluster& c : clusters_near(cloud, zone.zone, kGroundClearance, kBody)) {
    if (c.points_in_zone < static_cast<std::size_t>(std::max(1, rule.min_points)) / 2) continue;
    if (!site::point_in_polygon(zone.zone, {c.cx, c.cy})) continue;
    // Its height: the highest return over its footprint, up to the band's top.
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    for (std::size_t k : c.members) {
      x0 = std::min(x0, double(cloud.points[k].x));
      y0 = std::min(y0, double(cloud.points[k].y));
      x1 = std::max(x1, double(cloud.points[k].x));
      y1 = std::max(y1, double(cloud.points[k].y));
    }
    std::size_t in_zone = 0;
    double top = c.top;
    std::vector<std::size_t> members;  // the body and all above it, up to the band's top
    for (std::size_t k = 0; k < cloud.points.size(); ++k) {
      const Point& p = cloud.points[k];
      if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1 || p.z < kGroundClearance || p.z > top_max)
        continue;
      top = std::max(top, double(p.z));
      in_zone += site::point_in_polygon(zone.zone, {p.x, p.y});
      members.push_back(k);
    }
    if (in_zone < static_cast<std::size_t>(std::max(1, rule.min_points))) continue;
    if (top < rule.min_height_m) continue;
    c.top = top;
    c.members = std::move(members);
    c.points = c.members.size();
    out.present = true;
    out.cluster = std::move(c);
    break;
  }
  return out;
}

BedPose estimate_bed(const Cloud& cloud, const Cluster& c, const site::ContainerGeometry& bed) {
  // Principal axis of the points in the ground plane: along the carrier.
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t k : c.members) {
    const double dx = cloud.points[k].x - c.cx, dy = cloud.points[k].y - c.cy;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  double heading = 0.5 * std::atan2(2 * sxy, sxx - syy);
  auto along = [&](std::size_t k, double h) {
    return (cloud.points[k].x - c.cx) * std::cos(h) + (cloud.points[k].y - c.cy) * std::sin(h);
  };
  double lo = 1e18, hi = -1e18;
  for (std::size_t k : c.members) {
    lo = std::min(lo, along(k, heading));
    hi = std::max(hi, along(k, heading));
  }
  // The cab stands higher than the walls: its end is the front.
  double top_lo = -1e18, top_hi = -1e18;
  for (std::size_t k : c.members) {
    const double u = along(k, heading);
    if (u < lo + 1.2) top_lo = std::max(top_lo, double(cloud.points[k].z));
    if (u > hi - 1.2) top_hi = std::max(top_hi, double(cloud.points[k].z));
  }
  if (top_lo > top_hi) heading += M_PI;
  double ux = std::cos(heading), uy = std::sin(heading);
  double rear = 1e18;
  for (std::size_t k : c.members) rear = std::min(rear, along(k, heading));
  // The tops of the walls outline the bed (walls of equal thickness all round, so the
  // outline's middle is the bed's): the points at wall height from the tailgate to
  // just past the bed's length, which leaves the cab out.
  const double wall_top = bed.floor_m + bed.wall_m;
  std::vector<std::size_t> rim;
  for (std::size_t k : c.members) {
    if (std::abs(cloud.points[k].z - wall_top) <= 0.12 &&
        along(k, heading) <= rear + bed.length_m + 0.3)
      rim.push_back(k);
  }
  // The walls are straight lines a known distance apart: for each heading near the
  // points' axis, the centre that puts the most wall-top points on the four wall lines
  // (a 1 cm histogram per axis); the heading and centre that explain the most win.
  // Points of soil heaped to wall height fall between the lines and do not count.
  constexpr double kBin = 0.01, kHalfBand = 0.05, kSpan = 6.0;
  constexpr double kWallHalf =
      0.05;  // walls 0.1 m thick: their tops' centre lines lie this far outside the inside
  constexpr int kBins = static_cast<int>(2 * kSpan / kBin);
  auto best_centre = [&](const std::vector<double>& values, double half_gap, double& centre) {
    std::vector<int> prefix(kBins + 1, 0);
    for (double v : values) {
      const int b = static_cast<int>((v + kSpan) / kBin);
      if (b >= 0 && b < kBins) ++prefix[static_cast<std::size_t>(b) + 1];
    }
    for (int b = 0; b < kBins; ++b)
      prefix[static_cast<std::size_t>(b) + 1] += prefix[static_cast<std::size_t>(b)];
    auto count = [&](double from, double to) {
      const int a = std::clamp(static_cast<int>((from + kSpan) / kBin), 0, kBins);
      const int z = std::clamp(static_cast<int>((to + kSpan) / kBin), 0, kBins);
      return prefix[static_cast<std::size_t>(z)] - prefix[static_cast<std::size_t>(a)];
    };
    int best = -1;
    // The bed's middle lies within 2 m of the carrier's centroid along either axis.
    for (double cc = -2.0; cc <= 2.0; cc += kBin) {
      const int n = count(cc - half_gap - kHalfBand, cc - half_gap + kHalfBand) +
                    count(cc + half_gap - kHalfBand, cc + half_gap + kHalfBand);
      if (n > best) {
        best = n;
        centre = cc;
      }
    }
    return best;
  };
  double cu = rear + bed.length_m / 2, cv = 0;
  if (rim.size() >= 20) {
    double best_score = -1, best_heading = heading;
    std::vector<double> us(rim.size()), vs(rim.size());
    // Coarse then fine: 2 degree steps over +-17 degrees, then 0.15 degree steps.
    const double coarse_from = heading;
    std::vector<double> trials;
    for (double dh = -0.3; dh <= 0.3 + 1e-9; dh += 0.03) trials.push_back(coarse_from + dh);
    for (std::size_t pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        trials.clear();
        for (double dh = -0.03; dh <= 0.03 + 1e-9; dh += 0.0025)
          trials.push_back(best_heading + dh);
      }
      for (const double h : trials) {
        const double ch = std::cos(h), sh = std::sin(h);
        for (std::size_t n = 0; n < rim.size(); ++n) {
          const double dx = cloud.points[rim[n]].x - c.cx, dy = cloud.points[rim[n]].y - c.cy;
          us[n] = dx * ch + dy * sh;
          vs[n] = -dx * sh + dy * ch;
        }
        double u_c = 0, v_c = 0;
        const double score = best_centre(us, bed.length_m / 2 + kWallHalf, u_c) +
                             best_centre(vs, bed.width_m / 2 + kWallHalf, v_c);
        if (score > best_score) {
          best_score = score;
          best_heading = h;
          cu = u_c;
          cv = v_c;
        }
      }
    }
    heading = best_heading;
  }
  ux = std::cos(heading);
  uy = std::sin(heading);
  return {c.cx + cu * ux - cv * uy, c.cy + cu * uy + cv * ux, heading};
}

Volume bed_volume(const Cloud& cloud, const BedPose& pose, const site::ContainerGeometry& bed) {
  // Returns within kRim of a wall are left out: the far wall's inner face, pushed inward
  // by range noise (2-3 sigma of a noisy 5 cm sensor), would stand along it as soil.
  // Those cells fill from the inside.
  constexpr double kCell = 0.1, kRim = 0.12;
  const int nx = static_cast<int>(std::lround(bed.length_m / kCell)),
            ny = static_cast<int>(std::lround(bed.width_m / kCell));
  HeightGrid grid(nx, ny);
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const double top =
      bed.floor_m + bed.wall_m + 1.2;  // higher than any heap: something above the bed
  for (const Point& p : cloud.points) {
    const double dx = p.x - pose.x, dy = p.y - pose.y;
    const double u = dx * c + dy * s, v = -dx * s + dy * c;
    if (std::abs(u) > bed.length_m / 2 - kRim || std::abs(v) > bed.width_m / 2 - kRim) continue;
    if (p.z < bed.floor_m - 0.3) continue;
    if (p.z > top) continue;  // something over the bed, not soil
    grid.add(static_cast<int>((u + bed.length_m / 2) / kCell),
             static_cast<int>((v + bed.width_m / 2) / kCell), p.z);
  }
  Volume out;
  const std::vector<double> h = grid.surface([](int, int) { return true; });
  for (double z : h) out.m3 += (z - bed.floor_m) * kCell * kCell;
  // Whether the sensor saw the bed is judged on 0.3 m cells: finer than its ring
  // spacing, empty cells would mean resolution, not occlusion.
  out.seen = grid.coarse_seen(3);
  // Something over the bed (a bucket) hides only what is under it; the bed counts as
  // hidden when too little of it is seen.
  out.occluded = out.seen < kMinSeen;
  return out;
}

Volume pile_volume(const Cloud& cloud, const site::Place& zone, const Cloud* reference) {
  // About the ring spacing of a 32-channel LiDAR at a pile 8-12 m away: finer cells are
  // mostly empty, and filling them from their neighbours biases a small pile.
  constexpr double kCell = 0.4;
  const Box2 b = bounds(zone.zone, 0.0);
  const int nx = static_cast<int>(std::ceil((b.x1 - b.x0) / kCell)),
            ny = static_cast<int>(std::ceil((b.y1 - b.y0) / kCell));
  auto inside = [&](int i, int j) {
    return site::point_in_polygon(zone.zone, {b.x0 + (i + 0.5) * kCell, b.y0 + (j + 0.5) * kCell});
  };
  auto fill = [&](const Cloud& from, HeightGrid& grid) {
    for (const Point& p : from.points) {
      if (p.x < b.x0 || p.y < b.y0 || p.x >= b.x1 || p.y >= b.y1 || p.z < -2 || p.z > 6) continue;
      grid.add(static_cast<int>((p.x - b.x0) / kCell), static_cast<int>((p.y - b.y0) / kCell), p.z);
    }
  };
  HeightGrid grid(nx, ny);
  fill(cloud, grid);
  // Soil rises from the ground in slopes no steeper than its angle of repose: a 0.2 m
  // cell more than 0.35 m above its neighbour is a machine, not soil.
  grid.keep_connected_to_ground(inside, 0.15, 0.35);
  Volume out;
  const std::vector<double> h = grid.surface(inside);
  out.seen = grid.coarse_seen(2);
  std::vector<double> ref(h.size(), 0.0);
  if (reference != nullptr) {
    HeightGrid r(nx, ny);
    fill(*reference, r);
    ref = r.surface(inside);
  }
  // Each cell counts with the share of it inside the zone (4 x 4 samples): cells cut by
  // the zone's edge would otherwise add or drop whole cells of ground.
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      int in = 0;
      for (int sj = 0; sj < 4; ++sj) {
        for (int si = 0; si < 4; ++si) {
          in += site::point_in_polygon(zone.zone, {b.x0 + (i + (si + 0.5) / 4) * kCell,
                                                   b.y0 + (j + (sj + 0.5) / 4) * kCell});
        }
      }
      if (in > 0) out.m3 += (h[grid.index(i, j)] - ref[grid.index(i, j)]) * kCell * kCell * in / 16;
    }
  }
  out.occluded = out.seen < kMinSeen;
  return out;
}

}  // namespace tandem::sensing
