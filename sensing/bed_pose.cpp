#include "sensing/bed_pose.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::sensing {
namespace {

// A bed's outline as lines: two pairs, `half_u` and `half_v` either side of its centre,
// a return counting for a line within `band` of it; the centre is looked for within
// `reach` of where it was.
struct LineModel {
  double half_u, half_v, band, reach;
};

// A return in a bed's frame: u along it, v across, z over the stated tops.
struct BedPoint {
  double u, v, z;
};

struct Alignment {
  double heading, cu, cv;  ///< centre in the frame at the cluster's centroid
  int score;               ///< returns on the lines
};

std::vector<double> trials(double around, double span, double step) {
  std::vector<double> out;
  for (double d = -span; d <= span + 1e-9; d += step) out.push_back(around + d);
  return out;
}

// The offset within `reach` of `from` that puts the most `values` on two lines
// `half_gap` either side of it (a 1 cm histogram), and how many it puts there.
int best_centre(const std::vector<double>& values, double half_gap, double band, double from,
                double reach, double& centre) {
  constexpr double kBin = 0.01, kSpan = 8.0;
  constexpr int kBins = static_cast<int>(2 * kSpan / kBin);
  std::vector<int> prefix(kBins + 1, 0);
  for (double v : values) {
    const int b = static_cast<int>((v + kSpan) / kBin);
    if (b >= 0 && b < kBins) ++prefix[static_cast<std::size_t>(b) + 1];
  }
  for (int b = 0; b < kBins; ++b)
    prefix[static_cast<std::size_t>(b) + 1] += prefix[static_cast<std::size_t>(b)];
  auto count = [&](double lo, double hi) {
    const int a = std::clamp(static_cast<int>((lo + kSpan) / kBin), 0, kBins);
    const int z = std::clamp(static_cast<int>((hi + kSpan) / kBin), 0, kBins);
    return prefix[static_cast<std::size_t>(z)] - prefix[static_cast<std::size_t>(a)];
  };
  int best = -1;
  for (double cc = from - reach; cc <= from + reach + 1e-9; cc += kBin) {
    const int n = count(cc - half_gap - band, cc - half_gap + band) +
                  count(cc + half_gap - band, cc + half_gap + band);
    if (n > best) {
      best = n;
      centre = cc;
    }
  }
  return best;
}

// Of the `headings` tried, the one (with its centre) whose lines hold the most of
// `points`; `from` where the search starts, and what stands if nothing beats it.
Alignment align(const Cloud& cloud, const std::vector<std::size_t>& points, const Cluster& c,
                const LineModel& model, const std::vector<double>& headings, Alignment from) {
  Alignment best = from;
  best.score = -1;
  std::vector<double> us(points.size()), vs(points.size());
  // The points' offsets from the centroid once; each heading only turns them.
  std::vector<double> dxs(points.size()), dys(points.size());
  for (std::size_t n = 0; n < points.size(); ++n) {
    dxs[n] = cloud.points[points[n]].x - c.cx;
    dys[n] = cloud.points[points[n]].y - c.cy;
  }
  for (const double h : headings) {
    const double ch = std::cos(h), sh = std::sin(h);
    for (std::size_t n = 0; n < points.size(); ++n) {
      us[n] = dxs[n] * ch + dys[n] * sh;
      vs[n] = -dxs[n] * sh + dys[n] * ch;
    }
    // The centre's coordinates in this heading's frame, from the starting pose's.
    const double turn = h - from.heading;
    const double u0 = from.cu * std::cos(turn) + from.cv * std::sin(turn),
                 v0 = -from.cu * std::sin(turn) + from.cv * std::cos(turn);
    double u_c = u0, v_c = v0;
    const int score = best_centre(us, model.half_u, model.band, u0, model.reach, u_c) +
                      best_centre(vs, model.half_v, model.band, v0, model.reach, v_c);
    if (score > best.score) best = {h, u_c, v_c, score};
  }
  return best;
}

// Cramer's rule on a 3 x 3 system a x = g.
void solve3(const double a[3][3], const double g[3], double x[3]) {
  auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  for (int col = 0; col < 3; ++col) {
    double m[3][3];
    for (int row = 0; row < 3; ++row) {
      for (int n = 0; n < 3; ++n) m[row][n] = n == col ? g[row] : a[row][n];
    }
    x[col] = det(m) / d;
  }
}

// How high the walls' tops stand over their stated height `top` (a truck resting on
// soil spilled under its tracks), from each side wall apart: the points at either
// extreme across `heading` of those within 0.5 m of the top (0.15 m in; soil stays
// inside the walls), from 5 cm under the top to 0.5 m over it. On each side its top is
// the highest 1 cm bin with at least 30% of the most points any bin has within 3 cm
// (taken at its peak): the tops are the highest flat face there, and a scan ring across
// a wall's face, as dense, lies under it. Both sides must agree within
// 10 cm (a roll of 2.5 degrees), or something else stands at a side (an arm reaching
// over the bed): then 0, as for tops within kLevelWithin of their height, which leaves
// a level bed's reading as it was. A bed lower than stated is not looked for.
constexpr double kLevelWithin = 0.03;
double tops_lift(const Cloud& cloud, const std::vector<std::size_t>& points, double heading,
                 double top) {
  constexpr double kBin = 0.01, kBelow = 0.05, kAbove = 0.5, kSide = 0.15, kAgree = 0.15;
  constexpr double kTopShare = 0.3;  // of the most: a flat face, not a stray return
  constexpr int kBins = static_cast<int>((kBelow + kAbove) / kBin), kHalf = 3;
  const double c = std::cos(heading), s = std::sin(heading);
  double lo = 1e18, hi = -1e18;
  for (std::size_t k : points) {
    const Point& p = cloud.points[k];
    if (std::abs(p.z - top) > kAbove) continue;
    const double v = -p.x * s + p.y * c;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  std::vector<int> counts[2] = {std::vector<int>(kBins, 0), std::vector<int>(kBins, 0)};
  int sides[2] = {0, 0};
  for (std::size_t k : points) {
    const Point& p = cloud.points[k];
    const double v = -p.x * s + p.y * c;
    if (std::abs(p.z - top) > kAbove || (v > lo + kSide && v < hi - kSide)) continue;
    const int side = v <= lo + kSide ? 0 : 1;
    const int b = static_cast<int>(std::floor((p.z - top + kBelow) / kBin));
    if (b >= 0 && b < kBins) ++counts[side][static_cast<std::size_t>(b)], ++sides[side];
  }
  if (sides[0] < 20 || sides[1] < 20) return 0;
  double lift[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    std::vector<int> within(kBins, 0);
    int best = 0;
    for (int b = kHalf; b < kBins - kHalf; ++b) {
      for (int d = -kHalf; d <= kHalf; ++d)
        within[static_cast<std::size_t>(b)] += counts[side][static_cast<std::size_t>(b + d)];
      best = std::max(best, within[static_cast<std::size_t>(b)]);
    }
    int at = kBins - kHalf - 1;
    while (at > kHalf && within[static_cast<std::size_t>(at)] < kTopShare * best) --at;
    // The peak at or just under that height: the top's own bin.
    while (at > kHalf &&
           within[static_cast<std::size_t>(at - 1)] > within[static_cast<std::size_t>(at)])
      --at;
    lift[side] = (at + 0.5) * kBin - kBelow;
  }
  const double both = 0.5 * (lift[0] + lift[1]);
  return std::abs(lift[0] - lift[1]) > kAgree || both < kLevelWithin ? 0.0 : both;
}

// The plane of a raised bed's tops about their stated height `top`, by least squares
// on the returns on the tops' strips of the bed at `pose`, in a window about the plane
// that shrinks from 15 to 2 cm: returns off the walls' faces just under a top's edge,
// never above it, would otherwise pull the plane down (2 cm here reads a bed's soil
// 0.15 m3 high).
void fit_tops_plane(const Cloud& cloud, const std::vector<std::size_t>& members,
                    const site::ContainerGeometry& bed, double top, BedPose& pose) {
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const double half_l = bed.length_m / 2, half_w = bed.width_m / 2;
  std::vector<BedPoint> on_tops;
  for (std::size_t k : members) {
    const Point& p = cloud.points[k];
    const double dx = p.x - pose.x, dy = p.y - pose.y;
    const double u = dx * c + dy * s, v = -dx * s + dy * c;
    const double au = std::abs(u), av = std::abs(v);
    if (au <= half_l + kBedWallThickness && av <= half_w + kBedWallThickness &&
        (au >= half_l || av >= half_w))
      on_tops.push_back({u, v, p.z - top});
  }
  constexpr double kWindows[] = {0.15, 0.08, 0.05, 0.03, 0.02, 0.02};
  for (const double window : kWindows) {
    double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, g[3] = {0, 0, 0};
    int used = 0;
    for (const BedPoint& q : on_tops) {
      if (std::abs(q.z - pose.raised(q.u, q.v)) > window) continue;
      const double j[3] = {1, q.u, q.v};
      for (int m = 0; m < 3; ++m) {
        g[m] += j[m] * q.z;
        for (int n = 0; n < 3; ++n) a[m][n] += j[m] * j[n];
      }
      ++used;
    }
    if (used < 30) return;
    double x[3];
    solve3(a, g, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) return;
    pose.lift = x[0];
    pose.rise_u = x[1];
    pose.rise_v = x[2];
  }
}

// The wall search leaves the pose within its 0.15-degree step and +-5 cm bands: a few
// centimetres at the bed's corners, more than the margin volumes keep from the walls.
// The walls' inner faces are planes the bed's size apart; where the sensor sees them
// (the far walls, above the soil), their returns lie on them within the range noise.
// A few Gauss-Newton steps move the pose onto them: each return near an inner face
// pulls that face's plane through it, in a window that shrinks from 5 to 3 cm (an
// outer face 10 cm further out never falls in it). What the faces seen do not fix (a
// bed seen along one wall only) stays where the search put it.
BedPose fit_inner_faces(const Cloud& cloud, const std::vector<std::size_t>& members,
                        const site::ContainerGeometry& bed, BedPose pose) {
  const double floor = bed.floor_m + pose.lift, top = floor + bed.wall_m;
  const double half_l = bed.length_m / 2, half_w = bed.width_m / 2;
  constexpr double kWindows[] = {0.05, 0.04, 0.03, 0.03, 0.03, 0.03};
  for (const double window : kWindows) {
    const double c = std::cos(pose.heading), s = std::sin(pose.heading);
    // Normal equations for the step (dx, dy, dheading), kept near zero by a prior as
    // strong as a few returns so that an unseen direction does not move.
    double a[3][3] = {{5, 0, 0}, {0, 5, 0}, {0, 0, 5}}, g[3] = {0, 0, 0};
    int used = 0;
    for (std::size_t k : members) {
      const Point& p = cloud.points[k];
      if (p.z < floor + 0.03 || p.z > top - 0.02) continue;  // the floor, the tops
      const double dx = p.x - pose.x, dy = p.y - pose.y;
      const double u = dx * c + dy * s, v = -dx * s + dy * c;
      // The nearest inner face along whose length the return lies.
      double r = 1e9, j[3] = {0, 0, 0};
      if (std::abs(u) <= half_l) {
        const double side = v < 0 ? -1 : 1, rv = v - side * half_w;
        if (std::abs(rv) < std::abs(r)) r = rv, j[0] = s, j[1] = -c, j[2] = -u;
      }
      if (std::abs(v) <= half_w) {
        const double side = u < 0 ? -1 : 1, ru = u - side * half_l;
        if (std::abs(ru) < std::abs(r)) r = ru, j[0] = -c, j[1] = -s, j[2] = v;
      }
      if (std::abs(r) > window) continue;
      for (int m = 0; m < 3; ++m) {
        g[m] -= j[m] * r;
        for (int n = 0; n < 3; ++n) a[m][n] += j[m] * j[n];
      }
      ++used;
    }
    if (used < 20) break;
    double step[3];
    solve3(a, g, step);
    pose.x += step[0];
    pose.y += step[1];
    pose.heading += step[2];
  }
  return pose;
}

}  // namespace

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
  double rear = 1e18;
  for (std::size_t k : c.members) rear = std::min(rear, along(k, heading));
  // The tops of the walls outline the bed (walls of equal thickness all round, so the
  // outline's middle is the bed's): the points at wall height from the tailgate to
  // just past the bed's length, which leaves the cab out.
  const double stated_top = bed.floor_m + bed.wall_m;
  std::vector<std::size_t> bed_end;
  for (std::size_t k : c.members) {
    if (along(k, heading) <= rear + bed.length_m + 0.3) bed_end.push_back(k);
  }
  const auto rim_at = [&](double wall_top) {
    std::vector<std::size_t> rim;
    for (std::size_t k : bed_end) {
      if (std::abs(cloud.points[k].z - wall_top) <= 0.12) rim.push_back(k);
    }
    return rim;
  };
  // The walls are straight lines a known distance apart: for each heading near the
  // points' axis, the centre that puts the most wall-top points on the four wall lines;
  // the heading and centre that explain the most win. Points of soil heaped to wall
  // height fall between the lines and do not count. Coarse then fine: 2 degree steps
  // over +-17 degrees, then 0.15 degree steps.
  constexpr double kWallHalf = kBedWallThickness / 2;  // the tops' centre lines
  const auto align_tops = [&](const std::vector<std::size_t>& rim) {
    Alignment tops{heading, rear + bed.length_m / 2, 0, -1};
    if (rim.size() >= 20) {
      const LineModel model{bed.length_m / 2 + kWallHalf, bed.width_m / 2 + kWallHalf, 0.05, 2.0};
      tops = align(cloud, rim, c, model, trials(heading, 0.3, 0.03), tops);
      tops = align(cloud, rim, c, model, trials(tops.heading, 0.03, 0.0025), tops);
    }
    return tops;
  };
  Alignment tops = align_tops(rim_at(stated_top));
  // A raised bed: its outline from the tops at their height where they line up better
  // there (a bed raised less than the band is found at the stated height as well).
  const double lift = tops_lift(cloud, bed_end, heading, stated_top);
  if (lift != 0) {
    const Alignment raised = align_tops(rim_at(stated_top + lift));
    if (raised.score > tops.score) tops = raised;
  }
  const double wall_top = stated_top + lift;
  // Then the inner faces, where seen: sharper lines than the tops' 10 cm (their returns
  // scatter by the range noise only), so a narrower band and finer steps near the tops'
  // answer. The band is wider than a face's noise would need so that a pose still a
  // few centimetres off at the ends finds them.
  std::vector<std::size_t> faces;
  for (std::size_t k : c.members) {
    const double z = cloud.points[k].z;
    if (z > bed.floor_m + lift + 0.03 && z < wall_top - 0.02) faces.push_back(k);
  }
  Alignment best = tops;
  if (faces.size() >= 20) {
    const LineModel model{bed.length_m / 2, bed.width_m / 2, 0.03, 0.04};
    Alignment inner = align(cloud, faces, c, model, trials(tops.heading, 0.05, 0.002), tops);
    if (inner.score >= 40) best = inner;
  }
  const double ux = std::cos(best.heading), uy = std::sin(best.heading);
  BedPose pose = fit_inner_faces(
      cloud, c.members, bed,
      {c.cx + best.cu * ux - best.cv * uy, c.cy + best.cu * uy + best.cv * ux, best.heading, lift});
  if (lift != 0) fit_tops_plane(cloud, c.members, bed, stated_top, pose);
  return pose;
}

}  // namespace tandem::sensing
