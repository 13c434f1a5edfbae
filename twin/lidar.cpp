#include "twin/lidar.hpp"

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

Scan scan(const World& world, const RayCaster& caster, const site::LidarSpec& s,
          std::mt19937_64& rng) {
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
      const std::optional<double> t = caster.cast(f.origin, d, s.range_m);
      // Draw both numbers for every ray, so a change in one ray's fate does not shift
      // the noise of all the rays after it.
      const double n = s.noise_m > 0 ? noise(rng) : 0.0;
      const double u = uniform(rng);
      if (!t || u < s.dropout) continue;
      const double r = *t + n;
      out.points.push_back({static_cast<float>(f.origin.x + d.x * r),
                            static_cast<float>(f.origin.y + d.y * r),
                            static_cast<float>(f.origin.z + d.z * r)});
    }
  }
  return out;
}

}  // namespace tandem::twin
