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

// Far enough inside or outside a region that a point's rounding to float cannot move
// it across the region's edge: 1 mm, and more far from the site's origin (a float's
// rounding there, sixteen times over).
double sure_of(const ScanRegion& r) {
  return 1e-3 + 1e-6 * std::max({std::abs(r.x0), std::abs(r.x1), std::abs(r.y0), std::abs(r.y1)});
}

// Where the ray from `o` along `d` runs over `regions` (in the ground plane), within
// `range`: how far it runs over any (0 when it crosses none), where it first comes
// within sure_of() of one, and a stretch where it is that far inside one.
struct Extent {
  double far = 0;
  double enters = std::numeric_limits<double>::infinity();
  double inside_from = 1, inside_to = 0;  // empty
};
Extent extent_over(const std::vector<ScanRegion>& regions, const Vec3& o, const Vec3& d,
                   double range) {
  Extent e;
  for (const ScanRegion& r : regions) {
    double t0 = 0, t1 = range;
    if (clip_xy(o, d, r.x0, r.x1, r.y0, r.y1, t0, t1)) e.far = std::max(e.far, t1);
    const double sure = sure_of(r);
    double g0 = 0, g1 = range;
    if (clip_xy(o, d, r.x0 - sure, r.x1 + sure, r.y0 - sure, r.y1 + sure, g0, g1))
      e.enters = std::min(e.enters, g0);
    double s0 = 0, s1 = range;
    if (r.x1 - r.x0 > 2 * sure && r.y1 - r.y0 > 2 * sure &&
        clip_xy(o, d, r.x0 + sure, r.x1 - sure, r.y0 + sure, r.y1 - sure, s0, s1) &&
        s1 - s0 > e.inside_to - e.inside_from) {
      e.inside_from = s0;
      e.inside_to = s1;
    }
  }
  return e;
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
  m.enters.clear();
  m.inside_from.clear();
  m.inside_to.clear();
  if (regions) {
    m.enters.reserve(n);
    m.inside_from.reserve(n);
    m.inside_to.reserve(n);
  }
  m.hits.assign(n, std::numeric_limits<double>::quiet_NaN());
  m.near.assign(n, 0);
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
      if (!regions) {
        m.ranges.push_back(s.range_m);
        continue;
      }
      const Extent over = extent_over(*regions, f.origin, d, s.range_m);
      m.ranges.push_back(over.far);
      m.enters.push_back(over.enters);
      m.inside_from.push_back(over.inside_from);
      m.inside_to.push_back(over.inside_to);
    }
  }
}

// Marks in `mark` (one per ray, all zero) the balls within whose cone from the sensor
// each ray's direction lies (bit k for balls[k], bit 63 for it and every one past it):
// only those changes can it cross. Elevations and azimuths are the ray pattern's own
// (ray_direction), in the sensor's frame; a ray of margin is kept on every side.
void rays_toward(const site::LidarSpec& s, const Frame& f, const std::vector<Sphere>& balls,
                 std::vector<std::uint64_t>& mark) {
  const std::size_t channels = static_cast<std::size_t>(s.channels),
                    columns = static_cast<std::size_t>(s.columns);
  std::uint64_t bit = 0;
  const bool around = s.hfov_deg >= 360;
  const double span = around ? 360.0 : s.hfov_deg;
  const double column_step = around ? span / s.columns : span / std::max(1, s.columns - 1);
  const double channel_step =
      s.channels > 1 ? (s.vfov_max_deg - s.vfov_min_deg) / (s.channels - 1) : 0;
  const long n = static_cast<long>(columns);
  // Marks columns [k0, k1] of channel `ch` (indices may run past either end: around,
  // they wrap; otherwise they are clipped), as at most two contiguous runs.
  const auto mark_run = [&](std::size_t ch, long k0, long k1) {
    std::uint64_t* row = mark.data() + ch * columns;
    const auto set = [&](long from, long to) {  // [from, to)
      for (long k = from; k < to; ++k) row[k] |= bit;
    };
    if (!around) {
      set(std::max(k0, 0L), std::min(k1, n - 1) + 1);
      return;
    }
    if (k1 - k0 + 1 >= n) {
      set(0, n);
      return;
    }
    const long c0 = ((k0 % n) + n) % n, c1 = ((k1 % n) + n) % n;
    if (c0 <= c1) {
      set(c0, c1 + 1);
    } else {
      set(c0, n);
      set(0, c1 + 1);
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
  for (std::size_t k = 0; k < balls.size(); ++k) {
    const Sphere& b = balls[k];
    bit = std::uint64_t{1} << std::min<std::size_t>(k, 63);
    const Vec3 v{b.centre.x - f.origin.x, b.centre.y - f.origin.y, b.centre.z - f.origin.z};
    const double dist = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    const double r = b.radius + 1e-6;
    if (dist <= r) {
      for (std::uint64_t& m : mark) m |= bit;
      continue;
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
  if (changes) rays_toward(s, f, changes->bounds(), m.near);
  // One draw per scan; each ray's numbers come from it and the ray's index alone.
  const std::uint64_t key = rng();
  // No noise reaches past this: a hit nearer than a region's edge by more returns a
  // point outside it whatever its draws, and its draws are not made.
  const double noise_reach = s.noise_m > 0 ? s.noise_m * RayStream::kNormalBound : 0.0;
  // The loop runs over every ray of every scan: the arrays are read through plain
  // pointers (a store through the points' vector would otherwise reload them all), and
  // the points are written to a buffer of one per ray, cut to size at the end.
  const std::size_t n_rays = m.directions.size();
  const Vec3* directions = m.directions.data();
  const double* ranges = m.ranges.data();
  double* hits = m.hits.data();
  std::uint64_t* near_marks = m.near.data();
  const double* enters = regions ? m.enters.data() : nullptr;
  const double* inside_from = regions ? m.inside_from.data() : nullptr;
  const double* inside_to = regions ? m.inside_to.data() : nullptr;
  std::vector<ScanPoint> points(n_rays);
  std::size_t n_points = 0;
  int skipped = 0, reused = 0;
  // In locals too: a double stored through `hits` might otherwise be one of them.
  const double ox = f.origin.x, oy = f.origin.y, oz = f.origin.z;
  const double noise_m = s.noise_m, dropout = s.dropout;
  const SceneChanges* changed = changes ? &*changes : nullptr;
  for (std::size_t r = 0; r < n_rays; ++r) {
    const Vec3& d = directions[r];
    const double range = ranges[r];
    double& hit = hits[r];
    const std::uint64_t near = near_marks[r];
    if (near != 0) near_marks[r] = 0;
    if (range <= 0) {
      ++skipped;
      continue;
    }
    if (changed &&
        (near == 0 || !changed->crosses(f.origin, d, std::isnan(hit) ? range : hit, near))) {
      ++reused;
    } else {
      const std::optional<double> t = caster.cast(f.origin, d, range);
      hit = t ? *t : std::numeric_limits<double>::quiet_NaN();
    }
    if (std::isnan(hit)) continue;
    if (enters && hit + noise_reach < enters[r]) continue;  // short of every region
    RayStream numbers(key, r);
    if (numbers.uniform() < dropout) continue;
    const double n = noise_m > 0 ? noise_m * numbers.normal() : 0.0;
    const double t = hit + n;
    const ScanPoint p{static_cast<float>(ox + d.x * t), static_cast<float>(oy + d.y * t),
                      static_cast<float>(oz + d.z * t)};
    if (regions && !(t >= inside_from[r] && t <= inside_to[r]) &&
        !std::any_of(regions->begin(), regions->end(), [&](const ScanRegion& g) {
          return p.x >= g.x0 && p.x <= g.x1 && p.y >= g.y0 && p.y <= g.y1;
        }))
      continue;  // it hit something before it reached a region
    points[n_points++] = p;
  }
  points.resize(n_points);
  out.points = std::move(points);
  out.rays = static_cast<int>(n_rays);
  out.skipped = skipped;
  out.reused = reused;
  m.scene = caster.mark();
  return out;
}

}  // namespace tandem::twin
