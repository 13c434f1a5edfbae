#include "sensing/clusters.hpp"

#include <algorithm>
#include <cmath>

#include "site/polygon_cells.hpp"

namespace tandem::sensing {
namespace {

// The cells over a zone whose returns are tested against it cell by cell, not one by
// one (only where an edge crosses a cell): a few hundred over a loading zone.
constexpr double kZoneCell_m = 0.25;

}  // namespace

Box2 zone_bounds(const std::vector<site::Point2>& zone, double margin) {
  const site::PolygonBounds b = site::polygon_bounds(zone);
  return {b.lo.x - margin, b.lo.y - margin, b.hi.x + margin, b.hi.y + margin};
}

std::vector<Cluster> clusters_near(const Cloud& cloud, const std::vector<site::Point2>& zone,
                                   double min_z, double max_z, double cell) {
  const Box2 b = zone_bounds(zone, kClusterMargin_m);
  const int nx = static_cast<int>(std::ceil((b.x1 - b.x0) / cell)),
            ny = static_cast<int>(std::ceil((b.y1 - b.y0) / cell));
  const auto at = [nx](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  };
  // Each cell's points in one array, in cloud order (cell c's from start[c] to
  // start[c + 1]): a counting sort, not a vector per cell.
  const std::size_t n_cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::vector<std::pair<std::size_t, std::size_t>> in_band;  // (cell, point)
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const Point& p = cloud.points[k];
    if (p.z < min_z || p.z > max_z || p.x < b.x0 || p.y < b.y0 || p.x >= b.x1 || p.y >= b.y1)
      continue;
    const int i = std::min(nx - 1, static_cast<int>((p.x - b.x0) / cell));
    const int j = std::min(ny - 1, static_cast<int>((p.y - b.y0) / cell));
    in_band.push_back({at(i, j), k});
  }
  std::vector<std::size_t> start(n_cells + 1, 0);
  for (const auto& [c, k] : in_band) ++start[c + 1];
  for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  std::vector<std::size_t> points(in_band.size());
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (const auto& [c, k] : in_band) points[next[c]++] = k;
  }
  const auto empty = [&](std::size_t c) { return start[c] == start[c + 1]; };
  // Returns are tested against the zone cell-wise.
  const site::PolygonCells in_zone = site::PolygonCells::covering(zone, kZoneCell_m);
  std::vector<char> seen(n_cells, 0);
  std::vector<Cluster> out;
  for (int sj = 0; sj < ny; ++sj) {
    for (int si = 0; si < nx; ++si) {
      if (seen[at(si, sj)] || empty(at(si, sj))) continue;
      Cluster c;
      std::vector<std::pair<int, int>> stack{{si, sj}};
      seen[at(si, sj)] = 1;
      while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        const std::size_t here = at(i, j);
        c.members.insert(c.members.end(), points.begin() + static_cast<std::ptrdiff_t>(start[here]),
                         points.begin() + static_cast<std::ptrdiff_t>(start[here + 1]));
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, bb = j + dj;
            if (a < 0 || bb < 0 || a >= nx || bb >= ny || seen[at(a, bb)] || empty(at(a, bb)))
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
        c.points_in_zone += in_zone.contains({p.x, p.y});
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

namespace {

// The middle of a cluster's footprint: of its extent along and across its long axis.
// The centroid of the returns leans toward the sensors (the near side is sampled
// densest, the far side may be hidden): by up to a metre on a truck.
site::Point2 footprint_middle(const Cloud& cloud, const Cluster& c) {
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t k : c.members) {
    const double dx = cloud.points[k].x - c.cx, dy = cloud.points[k].y - c.cy;
    sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
  }
  const double a = 0.5 * std::atan2(2 * sxy, sxx - syy), ca = std::cos(a), sa = std::sin(a);
  double u0 = 1e18, u1 = -1e18, v0 = 1e18, v1 = -1e18;
  for (std::size_t k : c.members) {
    const double dx = cloud.points[k].x - c.cx, dy = cloud.points[k].y - c.cy;
    const double u = dx * ca + dy * sa, v = -dx * sa + dy * ca;
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  const double um = (u0 + u1) / 2, vm = (v0 + v1) / 2;
  return {c.cx + um * ca - vm * sa, c.cy + um * sa + vm * ca};
}

}  // namespace

Presence machine_in_zone(const Cloud& cloud, const site::Place& zone,
                         const site::SensingRule& rule) {
  const double top_max = rule.max_height_m > 0 ? rule.max_height_m : 6.0;
  // Machines are told apart by their bodies near the ground: an arm reaching over a
  // truck would join the two into one cluster higher up.
  constexpr double kBody = 2.2;
  Presence out;
  const site::PolygonCells cells = site::PolygonCells::covering(zone.zone, kZoneCell_m);
  for (Cluster& c : clusters_near(cloud, zone.zone, kGroundClearance, kBody)) {
    if (c.points_in_zone < static_cast<std::size_t>(std::max(1, rule.min_points)) / 2) continue;
    if (!site::point_in_polygon(zone.zone, footprint_middle(cloud, c))) continue;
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
      in_zone += cells.contains({p.x, p.y});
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

}  // namespace tandem::sensing
