// Parameter records in the ROS2-TMS schemas, keyed by (model_name, record_name).
// The schema is recognised by its fields, as ROS2-TMS stores no type tag.

#include <cmath>

#include "site/site_sections.hpp"

namespace tandem::site {

using nlohmann::json;

namespace {

constexpr double kQuaternionNormTolerance = 1e-3;

std::optional<RecordValue> read_joint_pose(common::JsonReader& in, const json& o,
                                           const std::string& p) {
  auto swing = in.number(o, p, "swing_joint", true);
  auto boom = in.number(o, p, "boom_joint", true);
  auto arm = in.number(o, p, "arm_joint", true);
  auto bucket = in.number(o, p, "bucket_joint", true);
  auto bucket_end = in.number(o, p, "bucket_end_joint", false);
  if (!swing || !boom || !arm || !bucket) return std::nullopt;
  return JointPose{*swing, *boom, *arm, *bucket, bucket_end};
}

std::optional<RecordValue> read_position_with_angle(common::JsonReader& in, const json& o,
                                                    const std::string& p) {
  auto x = in.number(o, p, "x", true);
  auto y = in.number(o, p, "y", true);
  auto z = in.number(o, p, "z", true);
  auto theta = in.number(o, p, "theta_w", true);
  auto stroke = in.number(o, p, "stroke_m", false);
  auto theta_end = in.number(o, p, "theta_end_w", false);
  auto search = in.number(o, p, "search_m", false);
  if (!x || !y || !z || !theta) return std::nullopt;
  if (stroke && (*stroke <= 0 || *stroke > 10)) {
    in.error(common::pointer_append(p, "stroke_m"), "stroke_m must be in (0, 10] m");
    return std::nullopt;
  }
  if (search && (*search < 0 || *search > 10)) {
    in.error(common::pointer_append(p, "search_m"), "search_m must be in [0, 10] m");
    return std::nullopt;
  }
  return PositionWithAngle{*x, *y, *z, *theta, stroke.value_or(0), theta_end, search.value_or(0)};
}

std::optional<RecordValue> read_waypoints(common::JsonReader& in, const json& o,
                                          const std::string& p) {
  Waypoints w;
  const std::pair<const char*, std::vector<double>*> fields[] = {
      {"x", &w.x},   {"y", &w.y},   {"z", &w.z},  {"qx", &w.qx},
      {"qy", &w.qy}, {"qz", &w.qz}, {"qw", &w.qw}};
  bool ok = true;
  for (const auto& [key, target] : fields) {
    auto v = in.numbers(o, p, key, 0, true);
    if (!v) {
      ok = false;
      continue;
    }
    *target = std::move(*v);
  }
  if (!ok) return std::nullopt;
  if (w.x.empty()) {
    in.error(common::pointer_append(p, "x"), "a waypoint record needs at least one waypoint");
    return std::nullopt;
  }
  for (const auto& [key, target] : fields) {
    if (target->size() != w.x.size()) {
      in.error(common::pointer_append(p, key), "has " + std::to_string(target->size()) +
                                                   " elements but x has " +
                                                   std::to_string(w.x.size()));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double norm =
        std::sqrt(w.qx[i] * w.qx[i] + w.qy[i] * w.qy[i] + w.qz[i] * w.qz[i] + w.qw[i] * w.qw[i]);
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      in.error(common::pointer_append(common::pointer_append(p, "qw"), i),
               "waypoint " + std::to_string(i) + " has a quaternion of norm " +
                   std::to_string(norm) + ", expected 1");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return w;
}

std::optional<RecordValue> read_target_angle(common::JsonReader& in, const json& o,
                                             const std::string& p) {
  auto angle = in.number(o, p, "target_angle", true);
  if (!angle) return std::nullopt;
  return TargetAngle{*angle};
}

std::optional<RecordValue> read_record_value(common::JsonReader& in, const json& o,
                                             const std::string& p) {
  if (o.contains("swing_joint") || o.contains("boom_joint")) {
    in.check_keys(o, p,
                  {"model_name", "record_name", "description", "swing_joint", "boom_joint",
                   "arm_joint", "bucket_joint", "bucket_end_joint"});
    return read_joint_pose(in, o, p);
  }
  if (o.contains("position_with_angle")) {
    in.check_keys(o, p, {"model_name", "record_name", "description", "position_with_angle"});
    const json& nested = o["position_with_angle"];
    const std::string np = common::pointer_append(p, "position_with_angle");
    if (!in.expect_object(nested, np)) return std::nullopt;
    return read_position_with_angle(in, nested, np);
  }
  if (o.contains("theta_w")) {
    in.check_keys(o, p,
                  {"model_name", "record_name", "description", "x", "y", "z", "theta_w", "stroke_m",
                   "theta_end_w", "search_m"});
    return read_position_with_angle(in, o, p);
  }
  if (o.contains("x") || o.contains("qw")) {
    in.check_keys(
        o, p, {"model_name", "record_name", "description", "x", "y", "z", "qx", "qy", "qz", "qw"});
    return read_waypoints(in, o, p);
  }
  if (o.contains("target_angle")) {
    in.check_keys(o, p, {"model_name", "record_name", "description", "target_angle"});
    return read_target_angle(in, o, p);
  }
  in.error(p,
           "record matches no ROS2-TMS schema: expected joint pose fields (swing_joint, "
           "boom_joint, arm_joint, bucket_joint), position_with_angle (x, y, z, theta_w), "
           "waypoint arrays (x[], y[], z[], qx[], qy[], qz[], qw[]) or target_angle");
  return std::nullopt;
}

}  // namespace

void parse_records(common::JsonReader& in, const json& root, Site& site, SitePointers& where) {
  const json* items = in.array(root, "", "records", true);
  if (items == nullptr) return;
  for (std::size_t i = 0; i < items->size(); ++i) {
    const std::string here = common::pointer_append("/records", i);
    const json& o = (*items)[i];
    if (!in.expect_object(o, here)) continue;
    auto model = in.string(o, here, "model_name", true);
    auto name = in.string(o, here, "record_name", true);
    auto value = read_record_value(in, o, here);
    if (!model || !name || !value) continue;
    site.records.push_back({*model, *name, std::move(*value)});
    where.records.push_back(here);
  }
}

}  // namespace tandem::site
