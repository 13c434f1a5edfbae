#include "twin/lidar.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::twin {
namespace {
constexpr double kDeg = M_PI / 180;
}  // namespace

Vec3 ray_direction(const site::LidarSpec& s, int channel, int column) {
  const double el = s.channels == 1 ? s.vfov_min_deg
                                    : s.vfov_min_deg + (s.vfov_max_deg - s.vfov_min_deg) * channel /
                                                           (s.channels - 1);
  const double span = s.hfov_deg >= 360 ? 360.0 : s.hfov_deg;
  const double az = s.hfov_deg >= 360 ? span * column / s.columns
                                      : -span / 2 + span * column / std::max(1, s.columns - 1);
  return {std::cos(el * kDeg) * std::cos(az * kDeg), std::cos(el * kDeg) * std::sin(az * kDeg),
          std::sin(el * kDeg)};
}

Frame sensor_frame(const World& world, const site::LidarSpec& s) {
  double x = s.x, y = s.y, z = s.z, yaw = s.yaw_deg * kDeg;
  if (!s.mount.empty()) {
    const Base b = world.machine_base(s.mount);
    x = b.x + s.x * std::cos(b.yaw) - s.y * std::sin(b.yaw);
    y = b.y + s.x * std::sin(b.yaw) + s.y * std::cos(b.yaw);
    z = b.z + s.z;
    yaw += b.yaw;
  }
  const double p = s.pitch_deg * kDeg;
  Frame f;
  f.origin = {x, y, z};
  // Yaw about z, then pitch about the sensor's y (positive tilts the x axis up).
  f.axis[0] = {std::cos(yaw) * std::cos(p), std::sin(yaw) * std::cos(p), std::sin(p)};
  f.axis[1] = {-std::sin(yaw), std::cos(yaw), 0};
  f.axis[2] = {-std::cos(yaw) * std::sin(p), -std::sin(yaw) * std::sin(p), std::cos(p)};
  return f;
}

namespace {

// How far along `d` from `o` the ray runs over any of `regions` (in the ground plane),
// within `range`; 0 when it crosses none.
double extent_over(const std::vector<ScanRegion>& regions, const Vec3& o, const Vec3& d,
                   double range) {
  double far = 0;
  for (const ScanRegion& r : regions) {
    double t0 = 0, t1 = range;
    if (clip_xy(o, d, r.x0, r.x1, r.y0, r.y1, t0, t1)) far = std::max(far, t1);
  }
  return far;
}

}  // namespace

Scan scan(const World& world, const RayCaster& caster, const site::LidarSpec& s,
          std::mt19937_64& rng, const std::vector<ScanRegion>* regions) {
  const Frame f = sensor_frame(world, s);
  Scan out;
  out.time = world.time();
  out.origin = f.origin;
  out.points.reserve(static_cast<std::size_t>(s.channels) * static_cast<std::size_t>(s.columns));
  std::normal_distribution<double> noise(0.0, s.noise_m);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  // Directions in the site frame, from per-channel and per-column tables.
  std::vector<Vec3> columns(static_cast<std::size_t>(s.columns));
  for (int k = 0; k < s.columns; ++k) {
    const Vec3 l = ray_direction(s, 0, k);
    const double c = std::hypot(l.x, l.y);
    columns[static_cast<std::size_t>(k)] = {l.x / c, l.y / c, 0};
  }
  for (int ch = 0; ch < s.channels; ++ch) {
    const Vec3 e = ray_direction(s, ch, 0);
    const double ce = std::hypot(e.x, e.y), se = e.z;
    for (int k = 0; k < s.columns; ++k) {
      ++out.rays;
      const Vec3& a = columns[static_cast<std::size_t>(k)];
      const Vec3 l{ce * a.x, ce * a.y, se};
      const Vec3 d{f.axis[0].x * l.x + f.axis[1].x * l.y + f.axis[2].x * l.z,
                   f.axis[0].y * l.x + f.axis[1].y * l.y + f.axis[2].y * l.z,
                   f.axis[0].z * l.x + f.axis[1].z * l.y + f.axis[2].z * l.z};
      // Past the last region along it, a ray can only return a point outside them all.
      const double range = regions ? extent_over(*regions, f.origin, d, s.range_m) : s.range_m;
      if (range <= 0) ++out.skipped;
      const std::optional<double> t =
          range > 0 ? caster.cast(f.origin, d, range) : std::optional<double>{};
      // Draw both numbers for every ray, so a change in one ray's fate does not shift
      // the noise of all the rays after it.
      const double n = s.noise_m > 0 ? noise(rng) : 0.0;
      const double u = uniform(rng);
      if (!t || u < s.dropout) continue;
      const double r = *t + n;
      const ScanPoint p{static_cast<float>(f.origin.x + d.x * r),
                        static_cast<float>(f.origin.y + d.y * r),
                        static_cast<float>(f.origin.z + d.z * r)};
      if (regions && !std::any_of(regions->begin(), regions->end(), [&](const ScanRegion& g) {
            return p.x >= g.x0 && p.x <= g.x1 && p.y >= g.y0 && p.y <= g.y1;
          }))
        continue;  // it hit something before it reached a region
      out.points.push_back(p);
    }
  }
  return out;
}

}  // namespace tandem::twin
