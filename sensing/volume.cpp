#include "sensing/volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sensing/height_grid.hpp"
#include "site/polygon_cells.hpp"

namespace tandem::sensing {
namespace {

constexpr double kMinSeen = 0.5;  // below this share of cells seen: occluded

// The sigma of a normal scatter about zero from the sizes of its deviations on one
// side of it: their median is 0.674 sigma.
double sigma_from_one_side(std::vector<double>& deviations) {
  const auto mid = deviations.begin() + static_cast<std::ptrdiff_t>(deviations.size() / 2);
  std::nth_element(deviations.begin(), mid, deviations.end());
  return *mid / 0.6745;
}

constexpr double kWidestRim = 0.15;     // the most kept off the walls, whatever the noise
constexpr double kUnknownNoise = 0.05;  // the noise in heights assumed when nothing tells
constexpr double kLeastNoise = 0.003;   // no sensor reads heights closer than this

// A return in the bed's frame: u along it, v across, both from its centre.
struct BedReturn {
  double u, v, z;
};

// The returns over the bed (up to the widest rim past its walls, from 0.3 m under its
// floor to 1.2 m over its walls: nothing heaps higher), in its frame, their heights as
// if the bed stood at its stated height (BedPose::raised).
std::vector<BedReturn> over_bed(const Cloud& cloud, const BedPose& pose,
                                const site::ContainerGeometry& bed) {
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const double reach_u = bed.length_m / 2 + kWidestRim, reach_v = bed.width_m / 2 + kWidestRim;
  const double low = bed.floor_m - 0.3, high = bed.floor_m + bed.wall_m + 1.2;
  std::vector<BedReturn> out;
  // The most the bed's plane stands off its stated one over the returns kept.
  const double off =
      std::abs(pose.lift) + std::abs(pose.rise_u) * reach_u + std::abs(pose.rise_v) * reach_v;
  for (const Point& p : cloud.points) {
    if (p.z < low - off || p.z > high + off) continue;
    const double dx = p.x - pose.x, dy = p.y - pose.y;
    const double u = dx * c + dy * s, v = -dx * s + dy * c;
    const double z = p.z - pose.raised(u, v);
    if (z < low || z > high) continue;
    if (std::abs(u) <= reach_u && std::abs(v) <= reach_v) out.push_back({u, v, z});
  }
  return out;
}

// The range noise as it shows in heights: the scatter of the returns off the walls'
// tops about their known height. Only those above it count: a return near a top's
// edge may be off a face below it, never above. -1 when too few tops are seen.
double wall_top_noise(const std::vector<BedReturn>& returns, const site::ContainerGeometry& bed) {
  const double top = bed.floor_m + bed.wall_m;
  const double l = bed.length_m / 2, w = bed.width_m / 2;
  std::vector<double> above;
  for (const BedReturn& r : returns) {
    if (r.z <= top || r.z > top + 0.3) continue;
    const double u = std::abs(r.u), v = std::abs(r.v);
    const bool on_wall =
        (u <= l + kBedWallThickness && v <= w + kBedWallThickness) && (u >= l || v >= w);
    if (on_wall) above.push_back(r.z - top);
  }
  return above.size() < 10 ? -1 : sigma_from_one_side(above);
}

// The noise in heights, read two ways. The walls' tops give few returns, and face
// returns just under a top's edge pushed above it read it low: a third of the loads
// scanned at 5 cm of range noise read 0.019-0.025 m there against 0.035-0.04 m, and
// those loads read 3.5% high on average (margins and thresholds too tight for the
// noise). The scatter of the returns about planes fitted inside the bed, clear of the
// walls, varies a third as much from scan to scan and reads high only where a plane
// misses a curved heap, or where something not soil stands in the bed: with a bucket
// over it and soil still falling, 0.19 m against 0.008 m on the tops. So the planes
// raise the tops' reading, up to twice it; with no tops seen they give it, up to the
// 5 cm assumed when nothing tells.
double height_noise(const std::vector<BedReturn>& returns, const site::ContainerGeometry& bed,
                    double cell) {
  const double inner_l = bed.length_m / 2 - kWidestRim, inner_w = bed.width_m / 2 - kWidestRim;
  const int nx = static_cast<int>(std::ceil(2 * inner_l / cell)),
            ny = static_cast<int>(std::ceil(2 * inner_w / cell));
  const double tops = wall_top_noise(returns, bed);
  if (nx <= 0 || ny <= 0) return tops;
  HeightGrid inside(nx, ny);
  for (const BedReturn& r : returns) {
    if (std::abs(r.u) >= inner_l || std::abs(r.v) >= inner_w) continue;
    const double fx = (r.u + inner_l) / cell, fy = (r.v + inner_w) / cell;
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    inside.add(i, j, fx - i, fy - j, r.z);
  }
  // A plane 0.15 m around misses a heap's curve by about 6 mm, which adds to the noise
  // in quadrature: at 0.5 and 1 cm of range noise the planes read 5.6 and 9.5 mm
  // against 3.8 and 7.5 on the tops.
  constexpr double kPlaneMisfit = 0.006;
  const double raw = inside.scatter_about_planes();
  if (raw < 0) return tops;
  const double planes =
      std::max(kLeastNoise, std::sqrt(std::max(0.0, raw * raw - kPlaneMisfit * kPlaneMisfit)));
  if (tops < 0) return std::min(planes, kUnknownNoise);
  return std::clamp(planes, tops, 2 * tops);
}

}  // namespace

Volume bed_volume(const Cloud& cloud, const BedPose& pose, const site::ContainerGeometry& bed) {
  // Returns within `rim` of a wall are left out: the far wall's inner face, pushed inward
  // by range noise, would stand along it as soil. The margin follows the noise in
  // heights: a sensor looking down at 50-60 degrees moves a return sideways by about
  // 0.7 of its error in height, so 2.5 sigma in height is 3.5 sideways (and 1.5 cm for
  // the bed's pose); 0.12 m when the noise cannot be read. Those cells
  // fill from the inside, but no higher than the lowest return along the wall there:
  // soil at a wall buries its face, so what the sensor sees of the face or the soil
  // beside it is at or above the soil (a heap's edge short of a corner would otherwise
  // be filled to the heap's top).
  constexpr double kCell = 0.1;
  const std::vector<BedReturn> returns = over_bed(cloud, pose, bed);
  const double noise = height_noise(returns, bed, kCell);
  const double rim = noise < 0 ? 0.12 : std::clamp(0.015 + 2.5 * noise, 0.02, kWidestRim);
  const double sigma = noise < 0 ? kUnknownNoise : noise;
  const int nx = static_cast<int>(std::lround(bed.length_m / kCell)),
            ny = static_cast<int>(std::lround(bed.width_m / kCell));
  HeightGrid grid(nx, ny);
  std::vector<double> along_wall(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny),
                                 std::numeric_limits<double>::infinity());
  const double half_l = bed.length_m / 2, half_w = bed.width_m / 2;
  for (const BedReturn& r : returns) {
    if (std::abs(r.u) > half_l + rim || std::abs(r.v) > half_w + rim) continue;  // off the bed
    const int i = std::clamp(static_cast<int>((r.u + half_l) / kCell), 0, nx - 1),
              j = std::clamp(static_cast<int>((r.v + half_w) / kCell), 0, ny - 1);
    if (std::abs(r.u) > half_l - rim || std::abs(r.v) > half_w - rim) {  // along a wall
      double& low = along_wall[grid.index(i, j)];
      low = std::min(low, r.z);
      continue;
    }
    grid.add(i, j, (r.u + half_l) / kCell - i, (r.v + half_w) / kCell - j, r.z);
  }
  Volume out;
  // Soil stands no steeper than 45 degrees: a cell rising faster than that above its
  // neighbours holds returns off something else.
  grid.drop_spikes(kCell, 3 * sigma);
  std::vector<double> h = grid.surface_over_floor(bed.floor_m, sigma, kCell);
  // The lowest of a few returns reads low by about a sigma; the soil half a cell from
  // the wall may stand higher by a 35-degree slope.
  const double slack = 2 * sigma + 0.5 * kCell * 0.7;
  for (std::size_t k = 0; k < h.size(); ++k)
    h[k] = std::min(h[k], std::max(bed.floor_m, along_wall[k] + slack));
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
  // Half the ring spacing of a 32-channel LiDAR 8-12 m off: the planes fitted reach
  // across the gaps (0.4 m cells with medians filled read small or dug mounds 5-40% off).
  constexpr double kCell = 0.2;
  const Box2 b = zone_bounds(zone.zone, 0.0);
  const int nx = static_cast<int>(std::ceil((b.x1 - b.x0) / kCell)),
            ny = static_cast<int>(std::ceil((b.y1 - b.y0) / kCell));
  HeightGrid grid(nx, ny);
  const site::PolygonCells cells(zone.zone, b.x0, b.y0, kCell, nx, ny);
  std::vector<char> inside(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      inside[grid.index(i, j)] =
          cells.contains({b.x0 + (i + 0.5) * kCell, b.y0 + (j + 0.5) * kCell});
    }
  }
  // `below`, when given, collects the depths of the returns under the datum.
  auto fill = [&](const Cloud& from, HeightGrid& into, std::vector<double>* below) {
    for (const Point& p : from.points) {
      if (p.x < b.x0 || p.y < b.y0 || p.x >= b.x1 || p.y >= b.y1 || p.z < -2 || p.z > 6) continue;
      const double fx = (p.x - b.x0) / kCell, fy = (p.y - b.y0) / kCell;
      const int i = static_cast<int>(fx), j = static_cast<int>(fy);
      into.add(i, j, fx - i, fy - j, p.z);
      if (below && p.z < 0 && p.z > -0.3) below->push_back(-p.z);
    }
  };
  std::vector<double> below;
  fill(cloud, grid, &below);
  // Soil rises from the ground in slopes no steeper than its angle of repose: a cell
  // standing more than that (and the noise) above its neighbour is a machine, not soil.
  grid.keep_connected_to_ground(inside, 0.15, 0.7 * kCell + 0.07);
  // The ground's noise, from the returns under the datum; 5 cm when too little ground
  // is seen to tell.
  const double noise =
      below.size() >= 20 ? std::max(kLeastNoise, sigma_from_one_side(below)) : kUnknownNoise;
  Volume out;
  // Over the ground datum, the surface as over a bed's floor; against an empty site's
  // cloud, cell medians filled, one grid minus the other.
  const std::vector<double> h =
      reference ? grid.surface(inside) : grid.surface_over_floor(0.0, noise, kCell);
  // Seen or not is judged on 0.8 m blocks (finer than the ring spacing, an empty block
  // would mean resolution, not occlusion).
  out.seen = grid.coarse_seen(4);
  std::vector<double> ref(h.size(), 0.0);
  if (reference != nullptr) {
    HeightGrid r(nx, ny);
    fill(*reference, r, nullptr);
    ref = r.surface(inside);
  }
  // Each cell counts with the share of it inside the zone (4 x 4 samples): cells cut by
  // the zone's edge would otherwise add or drop whole cells of ground.
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      // A cell no edge of the zone comes near is in or out whole.
      int in = 0;
      if (cells.cover(i, j) != site::PolygonCells::Cover::kCrossed) {
        in = cells.cover(i, j) == site::PolygonCells::Cover::kInside ? 16 : 0;
      } else {
        for (int sj = 0; sj < 4; ++sj) {
          for (int si = 0; si < 4; ++si) {
            in += site::point_in_polygon(zone.zone, {b.x0 + (i + (si + 0.5) / 4) * kCell,
                                                     b.y0 + (j + (sj + 0.5) / 4) * kCell});
          }
        }
      }
      if (in > 0) out.m3 += (h[grid.index(i, j)] - ref[grid.index(i, j)]) * kCell * kCell * in / 16;
    }
  }
  out.occluded = out.seen < kMinSeen;
  return out;
}

}  // namespace tandem::sensing
