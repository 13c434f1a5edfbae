#include "sensing/flag_rules.hpp"

#include <algorithm>
#include <cmath>

#include <cstdio>

#include "sensing/volume.hpp"

namespace tandem::sensing {
namespace {

bool initial_bool(const common::FlagValue& v) {
  const bool* b = std::get_if<bool>(&v);
  return b != nullptr && *b;
}

// Volume against a threshold with hysteresis: on at the threshold, off only below
// threshold - hysteresis.
bool with_hysteresis(bool last, double m3, const site::SensingRule& r) {
  return last ? m3 >= r.threshold_m3 - r.hysteresis_m3 : m3 >= r.threshold_m3;
}

std::string format(const char* fmt, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// Where the bed was found: "bed at (1.50, -6.50) heading 3.14 rad", and how it stood
// when raised (", raised 0.20 m, tilted 0.6 degrees").
std::string describe(const BedPose& pose) {
  std::string out =
      format("bed at (%.2f, %.2f)", pose.x, pose.y) + format(" heading %.2f rad", pose.heading);
  if (pose.lift != 0 || pose.rise_u != 0 || pose.rise_v != 0) {
    const double tilt = std::atan(std::hypot(pose.rise_u, pose.rise_v)) * 180 / M_PI;
    out += format(", raised %.2f m, tilted %.1f degrees", pose.lift, tilt);
  }
  return out;
}

// What a volume reading saw, and why it may not update its flag ("" when it may): the
// view hidden (`hidden`, a format of the share seen), or less seen than the rule asks.
std::string record_view(FlagReading& r, const Volume& v, const site::SensingRule& rule,
                        const char* what, const char* hidden) {
  r.m3 = v.m3;
  r.seen_share = v.seen;
  r.confidence = std::clamp(v.seen, 0.0, 1.0);
  if (v.occluded) return format(hidden, v.seen * 100);
  if (v.seen < rule.min_seen_share) {
    return std::string("the ") + what +
           format(" is too little seen (%.0f%%, under the rule's %.0f%%): the last value stands",
                  v.seen * 100, rule.min_seen_share * 100);
  }
  return "";
}

}  // namespace

FlagEvaluator::FlagEvaluator(const site::Site& site) : site_(site) {
  for (const site::DefaultFlag& f : site.default_flags) {
    if (f.rule) last_[f.name] = initial_bool(f.initial);
  }
}

bool FlagEvaluator::last(const std::string& flag) const {
  auto it = last_.find(flag);
  return it != last_.end() && it->second;
}

std::vector<FlagReading> FlagEvaluator::evaluate(const Cloud& cloud, const std::string& sensor,
                                                 const Cloud* reference) {
  std::vector<FlagReading> out;
  for (const site::DefaultFlag& f : site_.default_flags) {
    if (!f.rule) continue;
    // A rule naming no sensor reads every sensor's cloud.
    if (!sensor.empty() && !f.rule->reads(sensor)) continue;
    FlagReading r = evaluate_rule(f, cloud, reference);
    if (r.updated) last_[f.name] = r.value;
    r.value = last_[f.name];
    out.push_back(std::move(r));
  }
  return out;
}

std::optional<FlagReading> FlagEvaluator::evaluate_flag(const std::string& flag, const Cloud& cloud,
                                                        const Cloud* reference) {
  const site::DefaultFlag* f = site_.find_default_flag(flag);
  if (f == nullptr || !f->rule) return std::nullopt;
  FlagReading r = evaluate_rule(*f, cloud, reference);
  if (r.updated) last_[f->name] = r.value;
  r.value = last_[f->name];
  return r;
}

Box2 reading_bounds(const site::SensingRule& rule, const site::Place& place) {
  double margin = 0.5;
  if (rule.kind != site::SensingRuleKind::kPileVolume) margin += kClusterMargin_m;
  if (rule.container) margin += std::hypot(rule.container->length_m, rule.container->width_m);
  return zone_bounds(place.zone, margin);
}

std::optional<Cloud> FlagEvaluator::own_points(const site::SensingRule& rule,
                                               const Cloud& cloud) const {
  if (cloud.point_sensor.empty() || rule.sensors.empty()) return std::nullopt;
  const auto name = [&](std::uint8_t k) -> std::string {
    if (!cloud.sensor_names.empty())
      return k < cloud.sensor_names.size() ? cloud.sensor_names[k] : "";
    return k < site_.sensors.size() ? site_.sensors[k].name : "";
  };
  std::vector<bool> reads(256, false);
  for (std::size_t k = 0; k < 256; ++k) reads[k] = rule.reads(name(static_cast<std::uint8_t>(k)));
  Cloud own;
  own.sensor = cloud.sensor;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (reads[cloud.point_sensor[i]]) own.points.push_back(cloud.points[i]);
  }
  return own;
}

FlagReading FlagEvaluator::evaluate_rule(const site::DefaultFlag& flag, const Cloud& all,
                                         const Cloud* reference) {
  // A rule reads its own sensors' points when the cloud says which sensor saw each.
  const std::optional<Cloud> own = own_points(*flag.rule, all);
  const Cloud& cloud = own ? *own : all;
  if (own && own->points.empty()) {
    FlagReading r;
    r.flag = flag.name;
    std::string names;
    for (const std::string& n : flag.rule->sensors) names += (names.empty() ? "" : ", ") + n;
    r.detail = "no points from its sensors (" + names + ") in this cloud";
    return r;
  }
  const site::SensingRule& rule = *flag.rule;
  FlagReading r;
  r.flag = flag.name;
  const site::Place* place = site_.find_place(rule.place);
  if (place == nullptr)
    throw SensingError(flag.name + ": the rule's place '" + rule.place + "' is not on the site");
  const bool last = last_[flag.name];
  switch (rule.kind) {
    case site::SensingRuleKind::kObjectInZone: {
      const Presence p = machine_in_zone(cloud, *place, rule);
      r.updated = true;
      r.value = p.present;
      r.points = p.cluster ? p.cluster->points : 0;
      // A machine seen with many points, or no machine where the zone was seen whole.
      r.confidence =
          p.present
              ? std::min(1.0, static_cast<double>(r.points) / (2.0 * std::max(1, rule.min_points)))
              : 1.0;
      r.detail = p.present ? format("a machine of %.0f points, top at %.2f m", double(r.points),
                                    p.cluster->top)
                           : "no machine in " + rule.place;
      return r;
    }
    case site::SensingRuleKind::kContainerVolume: {
      if (!rule.container)
        throw SensingError(flag.name + ": a container_volume rule needs its container");
      site::SensingRule presence = rule;
      presence.min_points = std::max(rule.min_points, 150);
      presence.min_height_m = rule.container->floor_m;
      presence.max_height_m = rule.container->floor_m + rule.container->wall_m + 2.0;
      const Presence p = machine_in_zone(cloud, *place, presence);
      if (!p.present) {
        r.detail = "no truck in " + rule.place + ": nothing to measure, the last value stands";
        return r;
      }
      const BedPose pose = estimate_bed(cloud, *p.cluster, *rule.container);
      const Volume v = bed_volume(cloud, pose, *rule.container);
      const std::string why = record_view(
          r, v, rule, "bed",
          "the bed is hidden (%.0f%% of it seen, or something over it): the last value stands");
      if (!why.empty()) {
        r.detail = why + " [" + describe(pose) + "]";
        return r;
      }
      r.updated = true;
      r.value = with_hysteresis(last, v.m3, rule);
      r.detail =
          format("%.3f m3 in the bed, %.0f%% seen", v.m3, v.seen * 100) + ", " + describe(pose);
      return r;
    }
    case site::SensingRuleKind::kPileVolume: {
      const Volume v = pile_volume(cloud, *place, reference);
      r.detail = record_view(r, v, rule, "pile",
                             "the pile is hidden (%.0f%% seen): the last value stands");
      if (!r.detail.empty()) return r;
      r.updated = true;
      r.value = with_hysteresis(last, v.m3, rule);
      r.detail = format("%.3f m3 in the pile, %.0f%% seen", v.m3, v.seen * 100);
      return r;
    }
  }
  return r;
}

}  // namespace tandem::sensing
