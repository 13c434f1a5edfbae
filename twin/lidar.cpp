#include "twin/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "twin/ray_noise.hpp"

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
  const double yaw = s.yaw_deg * kDeg, p = s.pitch_deg * kDeg;
  Frame f;
  f.origin = {s.x, s.y, s.z};
  // Yaw about z, then pitch about the sensor's y (positive tilts the x axis up).
  f.axis[0] = {std::cos(yaw) * std::cos(p), std::sin(yaw) * std::cos(p), std::sin(p)};
  f.axis[1] = {-std::sin(yaw), std::cos(yaw), 0};
  f.axis[2] = {-std::cos(yaw) * std::sin(p), -std::sin(yaw) * std::sin(p), std::cos(p)};
  if (s.mount.empty()) return f;
  // On a machine: the pose above is in its base frame, which stands as the base rests on
  // the ground (heading and tilt).
  const Base b = world.machine_base(s.mount);
  Vec3 base[3];
  base_axes(b, base);
  f.origin = base_to_site(b, f.origin);
  for (Vec3& a : f.axis) {
    a = {base[0].x * a.x + base[1].x * a.y + base[2].x * a.z,
         base[0].y * a.x + base[1].y * a.y + base[2].y * a.z,
         base[0].z * a.x + base[1].z * a.y + base[2].z * a.z};
  }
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

namespace {

bool fits(const LidarMemory& m, const Frame& f, const site::LidarSpec& s,
          const std::vector<ScanRegion>* regions) {
  return m.valid && m.frame == f && m.channels == s.channels && m.columns == s.columns &&
         m.vfov_min_deg == s.vfov_min_deg && m.vfov_max_deg == s.vfov_max_deg &&
         m.hfov_deg == s.hfov_deg && m.range_m == s.range_m && m.limited == (regions != nullptr) &&
         (!regions || m.regions == *regions);
}

// Every ray's direction in the site frame and how far it is cast, from per-channel and
// per-column tables; nothing cast yet.
void aim(LidarMemory& m, const Frame& f, const site::LidarSpec& s,
         const std::vector<ScanRegion>* regions) {
  m.valid = true;
  m.frame = f;
  m.channels = s.channels;
  m.columns = s.columns;
  m.vfov_min_deg = s.vfov_min_deg;
  m.vfov_max_deg = s.vfov_max_deg;
  m.hfov_deg = s.hfov_deg;
  m.range_m = s.range_m;
  m.limited = regions != nullptr;
  m.regions = regions ? *regions : std::vector<ScanRegion>{};
  const std::size_t n = static_cast<std::size_t>(std::max(0, s.channels)) *
                        static_cast<std::size_t>(std::max(0, s.columns));
  m.directions.clear();
  m.directions.reserve(n);
  m.ranges.clear();
  m.ranges.reserve(n);
  m.hits.assign(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<Vec3> columns(static_cast<std::size_t>(std::max(0, s.columns)));
  for (int k = 0; k < s.columns; ++k) {
    const Vec3 l = ray_direction(s, 0, k);
    const double c = std::hypot(l.x, l.y);
    columns[static_cast<std::size_t>(k)] = {l.x / c, l.y / c, 0};
  }
  for (int ch = 0; ch < s.channels; ++ch) {
    const Vec3 e = ray_direction(s, ch, 0);
    const double ce = std::hypot(e.x, e.y), se = e.z;
    for (const Vec3& a : columns) {
      const Vec3 l{ce * a.x, ce * a.y, se};
      const Vec3 d{f.axis[0].x * l.x + f.axis[1].x * l.y + f.axis[2].x * l.z,
                   f.axis[0].y * l.x + f.axis[1].y * l.y + f.axis[2].y * l.z,
                   f.axis[0].z * l.x + f.axis[1].z * l.y + f.axis[2].z * l.z};
      m.directions.push_back(d);
      // Past the last region along it, a ray can only return a point outside them all.
      m.ranges.push_back(regions ? extent_over(*regions, f.origin, d, s.range_m) : s.range_m);
    }
  }
}

// Marks the rays whose direction lies within the cone one of `balls` subtends from the
// sensor: only those can cross a change. Elevations and azimuths are the ray pattern's
// own (ray_direction), in the sensor's frame; a ray of margin is kept on every side.
std::vector<std::uint8_t> rays_toward(const site::LidarSpec& s, const Frame& f,
                                      const std::vector<Sphere>& balls) {
  const std::size_t channels = static_cast<std::size_t>(s.channels),
                    columns = static_cast<std::size_t>(s.columns);
  std::vector<std::uint8_t> mark(channels * columns, 0);
  const bool around = s.hfov_deg >= 360;
  const double span = around ? 360.0 : s.hfov_deg;
  const double column_step = around ? span / s.columns : span / std::max(1, s.columns - 1);
  const double channel_step =
      s.channels > 1 ? (s.vfov_max_deg - s.vfov_min_deg) / (s.channels - 1) : 0;
  const long n = static_cast<long>(columns);
  // Marks columns [k0, k1] of channel `ch` (indices may run past either end: around,
  // they wrap; otherwise they are clipped), as at most two contiguous runs.
  const auto mark_run = [&](std::size_t ch, long k0, long k1) {
    std::uint8_t* row = mark.data() + ch * columns;
    if (!around) {
      k0 = std::max(k0, 0L);
      k1 = std::min(k1, n - 1);
      if (k0 <= k1) std::fill(row + k0, row + k1 + 1, std::uint8_t{1});
      return;
    }
    if (k1 - k0 + 1 >= n) {
      std::fill(row, row + n, std::uint8_t{1});
      return;
    }
    const long c0 = ((k0 % n) + n) % n, c1 = ((k1 % n) + n) % n;
    if (c0 <= c1) {
      std::fill(row + c0, row + c1 + 1, std::uint8_t{1});
    } else {
      std::fill(row + c0, row + n, std::uint8_t{1});
      std::fill(row, row + c1 + 1, std::uint8_t{1});
    }
  };
  const auto mark_columns = [&](std::size_t ch, double lo, double hi) {
    // Azimuths in degrees; columns sit at column_step * k (around) or from -span / 2.
    // Around, the columns wrap, so one turn covers what the shifted turns would.
    const double first = around ? 0.0 : -span / 2;
    static constexpr double kShifts[] = {0.0, -360.0, 360.0};
    for (std::size_t k = 0; k < (around ? 1u : 3u); ++k) {
      const double shift = kShifts[k];
      const double a = (lo + shift - first) / column_step, b = (hi + shift - first) / column_step;
      mark_run(ch, static_cast<long>(std::floor(a)) - 1, static_cast<long>(std::ceil(b)) + 1);
    }
  };
  for (const Sphere& b : balls) {
    const Vec3 v{b.centre.x - f.origin.x, b.centre.y - f.origin.y, b.centre.z - f.origin.z};
    const double dist = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    const double r = b.radius + 1e-6;
    if (dist <= r) {
      std::fill(mark.begin(), mark.end(), 1);
      return mark;
    }
    const double lx = (v.x * f.axis[0].x + v.y * f.axis[0].y + v.z * f.axis[0].z) / dist,
                 ly = (v.x * f.axis[1].x + v.y * f.axis[1].y + v.z * f.axis[1].z) / dist,
                 lz = (v.x * f.axis[2].x + v.y * f.axis[2].y + v.z * f.axis[2].z) / dist;
    const double el = std::asin(std::clamp(lz, -1.0, 1.0)), az = std::atan2(ly, lx) / kDeg;
    const double cone = std::asin(std::min(1.0, r / dist)) + 1e-9;
    for (std::size_t ch = 0; ch < channels; ++ch) {
      const double e = (s.vfov_min_deg + channel_step * static_cast<double>(ch)) * kDeg;
      // Directions at elevation e within `cone` of the centre: cos(cone) <= sin e sin el +
      // cos e cos el cos(azimuth offset).
      if (std::abs(e - el) > cone + channel_step * kDeg) continue;
      const double across = std::cos(e) * std::cos(el);
      if (across <= 1e-12) {
        mark_columns(ch, -180, 540);
        continue;
      }
      const double q = (std::cos(cone) - std::sin(e) * std::sin(el)) / across;
      if (q >= 1) {
        // Only a neighbouring channel's rays come that close; keep the nearest column.
        mark_columns(ch, az, az);
        continue;
      }
      const double spread = q <= -1 ? 180.0 : std::acos(q) / kDeg;
      mark_columns(ch, az - spread, az + spread);
    }
  }
  return mark;
}

}  // namespace

Scan scan(const World& world, const RayCaster& caster, const site::LidarSpec& s,
          std::mt19937_64& rng, const std::vector<ScanRegion>* regions, LidarMemory* memory) {
  const Frame f = sensor_frame(world, s);
  Scan out;
  out.time = world.time();
  out.origin = f.origin;
  LidarMemory scratch;
  LidarMemory& m = memory ? *memory : scratch;
  std::optional<SceneChanges> changes;
  if (fits(m, f, s, regions)) changes = caster.changes_since(m.scene);
  if (!changes) aim(m, f, s, regions);
  const std::vector<std::uint8_t> near =
      changes ? rays_toward(s, f, changes->bounds()) : std::vector<std::uint8_t>{};
  out.points.reserve(m.directions.size());
  // One draw per scan; each ray's numbers come from it and the ray's index alone.
  const std::uint64_t key = rng();
  for (std::size_t r = 0; r < m.directions.size(); ++r) {
    ++out.rays;
    const Vec3& d = m.directions[r];
    const double range = m.ranges[r];
    double& hit = m.hits[r];
    if (range <= 0) {
      ++out.skipped;
    } else if (changes &&
               (!near[r] || !changes->crosses(f.origin, d, std::isnan(hit) ? range : hit))) {
      ++out.reused;
    } else {
      const std::optional<double> t = caster.cast(f.origin, d, range);
      hit = t ? *t : std::numeric_limits<double>::quiet_NaN();
    }
    if (range <= 0 || std::isnan(hit)) continue;
    RayStream numbers(key, r);
    if (numbers.uniform() < s.dropout) continue;
    const double n = s.noise_m > 0 ? s.noise_m * numbers.normal() : 0.0;
    const double t = hit + n;
    const ScanPoint p{static_cast<float>(f.origin.x + d.x * t),
                      static_cast<float>(f.origin.y + d.y * t),
                      static_cast<float>(f.origin.z + d.z * t)};
    if (regions && !std::any_of(regions->begin(), regions->end(), [&](const ScanRegion& g) {
          return p.x >= g.x0 && p.x <= g.x1 && p.y >= g.y0 && p.y <= g.y1;
        }))
      continue;  // it hit something before it reached a region
    out.points.push_back(p);
  }
  m.scene = caster.mark();
  return out;
}

}  // namespace tandem::twin
