#include "rehearsal/sensing_loop.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "twin/lidar.hpp"

namespace tandem::rehearsal {

void add_scan(sensing::Cloud& cloud, const twin::Scan& scan) {
  if (!cloud.sensor) cloud.sensor = sensing::Origin{scan.origin.x, scan.origin.y, scan.origin.z};
  const std::size_t at = cloud.points.size();
  cloud.points.resize(at + scan.points.size());
  sensing::Point* out = cloud.points.data() + at;
  for (const twin::ScanPoint& p : scan.points) *out++ = {p.x, p.y, p.z};
}

sensing::Cloud scan_all(twin::World& world, const std::vector<site::LidarSpec>& lidars,
                        std::mt19937_64& rng) {
  sensing::Cloud cloud;
  const twin::RayCaster caster(world.scene_view());
  for (const site::LidarSpec& l : lidars) {
    add_scan(cloud, twin::scan(world, caster, l, rng));
    // Each point says which sensor saw it, so each rule reads its own sensors' points.
    cloud.point_sensor.resize(cloud.points.size(),
                              static_cast<std::uint8_t>(cloud.sensor_names.size()));
    cloud.sensor_names.push_back(l.name);
  }
  return cloud;
}

SensingLoop::SensingLoop(const site::Site& site, twin::World& world,
                         executor::GlobalBlackboard& flags, std::uint64_t seed,
                         const std::map<std::string, RuleTiming>& timing)
    : site_(site), world_(world), flags_(flags), evaluator_(site), rng_(seed) {
  for (const auto& [flag, t] : timing) {
    const site::DefaultFlag* d = site.find_default_flag(flag);
    if (d == nullptr || !d->rule)
      throw std::invalid_argument("sensing timing for " + flag + ", which has no sensing rule");
    if (!(t.latency_s >= 0) || !(t.phase_s >= 0 && t.phase_s < 1.0 / d->rule->rate_hz))
      throw std::invalid_argument("sensing timing of " + flag +
                                  ": latency must be >= 0 and the phase within one period");
  }
  for (const site::DefaultFlag& f : site.default_flags) {
    if (!f.rule) continue;
    std::vector<const site::LidarSpec*> lidars;
    for (const site::LidarSpec& s : site.sensors) {
      if (f.rule->reads(s.name)) lidars.push_back(&s);
    }
    if (lidars.empty()) {
      throw std::invalid_argument(site.source + ": " + f.name +
                                  " needs a LiDAR, and the site has none (\"sensors\")");
    }
    const site::Place* place = site.find_place(f.rule->place);
    if (place == nullptr)
      throw std::invalid_argument(f.name + ": the rule's place '" + f.rule->place +
                                  "' is not on the site");
    const sensing::Box2 b = sensing::reading_bounds(*f.rule, *place);
    for (const site::LidarSpec* l : lidars) {
      // Rules that read the same ground share its region: each point is tested once.
      std::vector<twin::ScanRegion>& regions = regions_[l];
      const twin::ScanRegion r{b.x0, b.y0, b.x1, b.y1};
      if (std::find(regions.begin(), regions.end(), r) == regions.end()) regions.push_back(r);
    }
    const auto t = timing.find(f.name);
    rules_.push_back({f.name, lidars, 1.0 / f.rule->rate_hz,
                      t == timing.end() ? f.rule->latency_s : t->second.latency_s,
                      t == timing.end() ? 0.0 : t->second.phase_s});
  }
}

twin::Scan SensingLoop::scan(const site::LidarSpec& lidar) {
  const std::vector<twin::ScanRegion>* regions = full_scans_ ? nullptr : &regions_.at(&lidar);
  twin::LidarMemory* memory = mode_ == ScanMode::kEveryRay ? nullptr : &memory_[&lidar];
  std::mt19937_64 again = rng_;
  twin::Scan out = twin::scan(world_, *caster_, lidar, rng_, regions, memory);
  ++scans_;
  rays_aimed_ += static_cast<std::size_t>(out.rays - out.skipped);
  rays_cast_ += static_cast<std::size_t>(out.rays - out.skipped - out.reused);
  if (mode_ != ScanMode::kChecked) return out;
  const twin::Scan full = twin::scan(world_, *caster_, lidar, again, regions);
  const std::size_t n = std::min(out.points.size(), full.points.size());
  std::size_t k = 0;
  while (k < n && out.points[k].x == full.points[k].x && out.points[k].y == full.points[k].y &&
         out.points[k].z == full.points[k].z)
    ++k;
  if (k < n || out.points.size() != full.points.size() || !(again == rng_)) {
    throw std::logic_error("the incremental scan of " + lidar.name + " at " +
                           std::to_string(world_.time()) +
                           " s differs from a full scan: " + std::to_string(out.points.size()) +
                           " points against " + std::to_string(full.points.size()) +
                           ", the first difference at point " + std::to_string(k));
  }
  return out;
}

void SensingLoop::update() {
  const double now = world_.time();
  // Rules due now share one scan per LiDAR, and rules that read the same LiDARs one
  // cloud.
  std::map<const site::LidarSpec*, twin::Scan> scans;
  std::map<std::vector<const site::LidarSpec*>, sensing::Cloud> clouds;
  bool scene_taken = false;
  for (Rule& r : rules_) {
    if (now + 1e-9 < r.next) continue;
    r.next += r.period * std::max(1.0, std::floor((now - r.next) / r.period + 1e-9) + 1);
    const auto [joined, fresh] = clouds.try_emplace(r.lidars);
    sensing::Cloud& cloud = joined->second;
    for (const site::LidarSpec* lidar : r.lidars) {
      if (!fresh) break;
      auto it = scans.find(lidar);
      if (it == scans.end()) {
        if (!caster_) {
          caster_.emplace(world_.scene_view());
        } else if (!scene_taken) {
          caster_->update(world_.scene_view());
        }
        scene_taken = true;
        it = scans.emplace(lidar, scan(*lidar)).first;
      }
      add_scan(cloud, it->second);
    }
    std::optional<sensing::FlagReading> reading = evaluator_.evaluate_flag(r.flag, cloud);
    if (!reading) continue;
    log_.push_back({now, *reading});
    if (!reading->updated && confirming_) {
      // Sensing evaluated the rule and stands by the value it has (it cannot see what
      // the rule reads): alive, so the flag stays fresh at its value.
      const std::optional<executor::FlagRecord> current = flags_.read(r.flag);
      if (const bool* kept = current ? std::get_if<bool>(&current->value) : nullptr)
        confirmed_.push_back({r.flag, *kept, now});
    }
    if (reading->updated) {
      // Kept in order of when each result is due; equal times in the order computed.
      const Pending p{now + r.latency, r.flag, reading->value, now};
      pending_.insert(
          std::upper_bound(pending_.begin(), pending_.end(), p,
                           [](const Pending& a, const Pending& b) { return a.due < b.due; }),
          p);
    }
  }
  std::vector<Pending> unsent;
  while (!pending_.empty() && pending_.front().due <= now + 1e-9) {
    const Pending p = pending_.front();
    pending_.pop_front();
    const std::optional<executor::FlagRecord> current = flags_.read(p.flag);
    const bool* was = current ? std::get_if<bool>(&current->value) : nullptr;
    if (was != nullptr && *was == p.value) {  // unchanged: no write, no version
      if (confirming_) confirmed_.push_back({p.flag, p.value, p.scan_time});
      continue;
    }
    if (auto refused = flags_.write(p.flag, executor::Value{p.value}, "sensing", p.due)) {
      // A store out of reach (a server restarting) takes it at the next update; sensing
      // writing what the site says it may not is a site error.
      if (!executor::is_not_written(*refused))
        throw std::runtime_error("sensing may not write " + p.flag + ": " + *refused);
      unsent.push_back(p);
      unsent.back().due = now;  // written, when it is, as of this attempt at the earliest
      continue;
    }
    if (confirming_) confirmed_.push_back({p.flag, p.value, p.scan_time});
  }
  // Still due: ahead of everything later, in their order.
  pending_.insert(pending_.begin(), unsent.begin(), unsent.end());
}

}  // namespace tandem::rehearsal
