#include <algorithm>
#include <cmath>

#include "site/site_sections.hpp"

namespace tandem::site {

using nlohmann::json;

namespace {

std::optional<Pose2> read_pose(common::JsonReader& in, const json& object,
                               const std::string& pointer, const char* key) {
  auto v = in.numbers(object, pointer, key, 3, true);
  if (!v) return std::nullopt;
  return Pose2{(*v)[0], (*v)[1], (*v)[2]};
}

// Visits each element of the array member `key` that is an object.
template <typename Fn>
void for_each_object(common::JsonReader& in, const json& root, const char* key, bool required,
                     Fn fn) {
  const json* items = in.array(root, "", key, required);
  if (items == nullptr) return;
  const std::string base = common::pointer_append("", key);
  for (std::size_t i = 0; i < items->size(); ++i) {
    const std::string here = common::pointer_append(base, i);
    if (in.expect_object((*items)[i], here)) fn((*items)[i], here);
  }
}

std::optional<std::vector<Point2>> read_polygon(common::JsonReader& in, const json& object,
                                                const std::string& pointer, const char* key) {
  const json* v = in.array(object, pointer, key, true);
  if (v == nullptr) return std::nullopt;
  const std::string here = common::pointer_append(pointer, key);
  if (v->size() < 3) {
    in.error(here, "a zone polygon needs at least 3 points, found " + std::to_string(v->size()));
    return std::nullopt;
  }
  std::vector<Point2> out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const json& p = (*v)[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      in.error(common::pointer_append(here, i), "expected 2 numbers [x, y]");
      return std::nullopt;
    }
    out.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return out;
}

std::optional<common::FlagValue> read_flag_value(common::JsonReader& in, const json& value,
                                                 const std::string& pointer) {
  if (value.is_boolean()) return value.get<bool>();
  if (value.is_number_integer()) return common::FlagValue{value.get<std::int64_t>()};
  if (value.is_number_float()) return value.get<double>();
  if (value.is_string()) return value.get<std::string>();
  in.error(pointer, "expected a boolean, number or string, found " + common::json_type_name(value));
  return std::nullopt;
}

// The optional {role: record_name} member "records" of a place or machine.
bool read_role_records(common::JsonReader& in, const json& o, const std::string& here,
                       std::map<std::string, std::string>& out) {
  const json* records = in.member(o, here, "records", false);
  if (records == nullptr) return true;
  const std::string rp = common::pointer_append(here, "records");
  if (!records->is_object()) {
    in.error(rp, "expected an object {role: record_name}");
    return false;
  }
  bool ok = true;
  for (auto it = records->begin(); it != records->end(); ++it) {
    if (!it->is_string() || it->get<std::string>().empty()) {
      in.error(common::pointer_append(rp, it.key()), "expected a record name");
      ok = false;
    } else {
      out[it.key()] = it->get<std::string>();
    }
  }
  return ok;
}

}  // namespace

void parse_places(common::JsonReader& in, const json& root, Site& site, SitePointers& where) {
  for_each_object(in, root, "places", true, [&](const json& o, const std::string& here) {
    in.check_keys(
        o, here,
        {"name", "kind", "pose", "zone", "synonyms", "records", "accepts_soil", "description"});
    Place place;
    auto name = in.string(o, here, "name", true);
    auto kind_text = in.string(o, here, "kind", true);
    auto pose = read_pose(in, o, here, "pose");
    auto zone = read_polygon(in, o, here, "zone");
    auto synonyms = in.strings(o, here, "synonyms", false);
    const auto accepts_soil = in.boolean(o, here, "accepts_soil", false);
    std::optional<PlaceKind> kind;
    if (kind_text) {
      kind = parse_place_kind(*kind_text);
      if (!kind) {
        in.error(common::pointer_append(here, "kind"),
                 "unknown place kind '" + *kind_text +
                     "' (expected mound, loading_site, dumping_site, temporary_site, "
                     "excavation_point, leveling_area or parking)");
      }
    }
    const bool records_ok = read_role_records(in, o, here, place.records);
    if (!name || !kind || !pose || !zone || !records_ok) return;
    place.name = *name;
    place.kind = *kind;
    place.pose = *pose;
    place.zone = std::move(*zone);
    place.accepts_soil = accepts_soil.value_or(accepts_soil_by_default(*kind));
    if (synonyms) place.synonyms = std::move(*synonyms);
    site.places.push_back(std::move(place));
    where.places.push_back(here);
  });
}

void parse_machines(common::JsonReader& in, const json& root, Site& site, SitePointers& where) {
  for_each_object(in, root, "machines", true, [&](const json& o, const std::string& here) {
    in.check_keys(o, here,
                  {"id", "type", "model_name", "urdf", "initial_pose", "initial_place", "records",
                   "reach_m", "bucket_m3", "payload_t", "description"});
    auto id = in.string(o, here, "id", true);
    auto type_text = in.string(o, here, "type", true);
    auto model = in.string(o, here, "model_name", true);
    auto urdf = in.string(o, here, "urdf", true);
    auto pose = read_pose(in, o, here, "initial_pose");
    auto place = in.string(o, here, "initial_place", true);
    const auto reach = in.number(o, here, "reach_m", false);
    const auto bucket = in.number(o, here, "bucket_m3", false);
    const auto payload = in.number(o, here, "payload_t", false);
    std::optional<MachineType> type;
    if (type_text) {
      type = parse_machine_type(*type_text);
      if (!type) {
        in.error(common::pointer_append(here, "type"),
                 "unknown machine type '" + *type_text + "' (expected excavator or dump_truck)");
      }
    }
    bool sizes_ok = true;
    if (reach && type && (*type != MachineType::kExcavator || !(*reach > 0))) {
      in.error(common::pointer_append(here, "reach_m"),
               *type != MachineType::kExcavator
                   ? "reach_m is an excavator's working radius; a dump truck has none"
                   : "reach_m must be a positive number of metres");
      sizes_ok = false;
    }
    if (bucket && type && (*type != MachineType::kExcavator || !(*bucket > 0))) {
      in.error(common::pointer_append(here, "bucket_m3"),
               *type != MachineType::kExcavator
                   ? "bucket_m3 is an excavator's bucket volume; a dump truck has none"
                   : "bucket_m3 must be a positive number of cubic metres");
      sizes_ok = false;
    }
    if (payload && type && (*type != MachineType::kDumpTruck || !(*payload > 0))) {
      in.error(common::pointer_append(here, "payload_t"),
               *type != MachineType::kDumpTruck
                   ? "payload_t is a dump truck's rated payload; an excavator has none"
                   : "payload_t must be a positive number of tonnes");
      sizes_ok = false;
    }
    std::map<std::string, std::string> records;
    const bool records_ok = read_role_records(in, o, here, records);
    if (!id || !type || !model || !urdf || !pose || !place || !records_ok || !sizes_ok) return;
    site.machines.push_back(
        {*id, *type, *model, *urdf, *pose, *place, std::move(records), reach, bucket, payload});
    where.machines.push_back(here);
  });
}

void parse_paths(common::JsonReader& in, const json& root, Site& site, SitePointers& where) {
  for_each_object(in, root, "paths", false, [&](const json& o, const std::string& here) {
    in.check_keys(o, here, {"machine", "from", "to", "record", "swing_record", "description"});
    auto machine = in.string(o, here, "machine", true);
    auto from = in.string(o, here, "from", true);
    auto to = in.string(o, here, "to", true);
    auto record = in.string(o, here, "record", true);
    auto swing = in.string(o, here, "swing_record", false);
    if (!machine || !from || !to || !record) return;
    site.paths.push_back({*machine, *from, *to, *record, swing.value_or("")});
    where.paths.push_back(here);
  });
}

void parse_default_flags(common::JsonReader& in, const json& root, Site& site,
                         SitePointers& where) {
  for_each_object(in, root, "default_flags", false, [&](const json& o, const std::string& here) {
    in.check_keys(o, here, {"name", "initial", "owner", "description", "rule"});
    DefaultFlag flag;
    auto name = in.string(o, here, "name", true);
    std::optional<common::FlagValue> initial;
    if (const json* v = in.member(o, here, "initial", true)) {
      initial = read_flag_value(in, *v, common::pointer_append(here, "initial"));
    }
    flag.owner = in.string(o, here, "owner", false).value_or("sensing");
    flag.description = in.string(o, here, "description", false).value_or("");
    bool rule_ok = true;
    if (const json* r = in.member(o, here, "rule", false)) {
      const std::string rp = common::pointer_append(here, "rule");
      rule_ok = in.expect_object(*r, rp);
      if (rule_ok) {
        in.check_keys(
            *r, rp,
            {"kind", "place", "machine_type", "threshold_m3", "hysteresis_m3", "min_points",
             "min_height_m", "max_height_m", "rate_hz", "latency_s", "latency_bounds_s",
             "stale_after_s", "container", "sensor", "min_seen_share"});
        SensingRule rule;
        auto kind_text = in.string(*r, rp, "kind", true);
        auto place = in.string(*r, rp, "place", true);
        if (kind_text) {
          auto kind = parse_sensing_rule_kind(*kind_text);
          if (!kind) {
            in.error(common::pointer_append(rp, "kind"),
                     "unknown rule kind '" + *kind_text +
                         "' (expected object_in_zone, container_volume or pile_volume)");
            rule_ok = false;
          } else {
            rule.kind = *kind;
          }
        }
        if (auto mt = in.string(*r, rp, "machine_type", false)) {
          rule.machine_type = parse_machine_type(*mt);
          if (!rule.machine_type) {
            in.error(common::pointer_append(rp, "machine_type"),
                     "expected excavator or dump_truck");
            rule_ok = false;
          }
        }
        const bool volume = rule.kind != SensingRuleKind::kObjectInZone;
        rule.threshold_m3 = in.number(*r, rp, "threshold_m3", volume).value_or(0);
        rule.hysteresis_m3 = in.number(*r, rp, "hysteresis_m3", false).value_or(0);
        rule.min_seen_share = in.number(*r, rp, "min_seen_share", false).value_or(0.5);
        if (!(rule.min_seen_share >= 0.5 && rule.min_seen_share <= 1)) {
          in.error(common::pointer_append(rp, "min_seen_share"),
                   "expected 0.5 to 1: the share of the bed or pile a reading must have seen "
                   "(under half seen is hidden whatever the rule says)");
          rule_ok = false;
        }
        const double min_points = in.number(*r, rp, "min_points", !volume).value_or(0);
        if (min_points < 0 || min_points > 1e9 || min_points != std::floor(min_points)) {
          in.error(common::pointer_append(rp, "min_points"),
                   "expected a whole number from 0 to 1e9");
          rule_ok = false;
        } else {
          rule.min_points = static_cast<int>(min_points);
        }
        rule.min_height_m = in.number(*r, rp, "min_height_m", false).value_or(0);
        rule.max_height_m = in.number(*r, rp, "max_height_m", false).value_or(0);
        rule.rate_hz = in.number(*r, rp, "rate_hz", true).value_or(1);
        rule.latency_s = in.number(*r, rp, "latency_s", true).value_or(0);
        if (rule.rate_hz <= 0) {
          in.error(common::pointer_append(rp, "rate_hz"), "must be positive");
          rule_ok = false;
        }
        if (rule.latency_s < 0 || rule.hysteresis_m3 < 0 || rule.threshold_m3 < 0) {
          in.error(rp, "latency_s, threshold_m3 and hysteresis_m3 must not be negative");
          rule_ok = false;
        }
        rule.latency_bounds_s = {rule.latency_s, rule.latency_s};
        if (auto bounds = in.numbers(*r, rp, "latency_bounds_s", 2, false)) {
          if (!((*bounds)[0] >= 0 && (*bounds)[0] <= rule.latency_s &&
                rule.latency_s <= (*bounds)[1])) {
            in.error(common::pointer_append(rp, "latency_bounds_s"),
                     "expected [min, max] with 0 <= min <= latency_s <= max");
            rule_ok = false;
          } else {
            rule.latency_bounds_s = {(*bounds)[0], (*bounds)[1]};
          }
        }
        // Three missed periods (at least a second: transport and a controller's tick
        // come between), after the slowest processing: older than that, a controller
        // reads the flag as unknown (sensing may have died).
        rule.stale_after_s =
            std::max(3 / std::max(rule.rate_hz, 1e-9), 1.0) + rule.latency_bounds_s[1];
        if (auto stale = in.number(*r, rp, "stale_after_s", false)) {
          if (!(*stale > 0)) {
            in.error(common::pointer_append(rp, "stale_after_s"), "must be positive");
            rule_ok = false;
          } else {
            rule.stale_after_s = *stale;
          }
        }
        if (const json* sensor = in.member(*r, rp, "sensor", false)) {
          if (sensor->is_string()) {
            rule.sensors = {sensor->get<std::string>()};
          } else if (auto names = in.strings(*r, rp, "sensor", false)) {
            rule.sensors = std::move(*names);
          }
        }
        if (const json* c = in.member(*r, rp, "container", false)) {
          const std::string cp = common::pointer_append(rp, "container");
          if (in.expect_object(*c, cp)) {
            in.check_keys(*c, cp, {"length_m", "width_m", "floor_m", "wall_m"});
            ContainerGeometry g;
            g.length_m = in.number(*c, cp, "length_m", true).value_or(0);
            g.width_m = in.number(*c, cp, "width_m", true).value_or(0);
            g.floor_m = in.number(*c, cp, "floor_m", true).value_or(0);
            g.wall_m = in.number(*c, cp, "wall_m", true).value_or(0);
            if (!(g.length_m > 0 && g.width_m > 0 && g.wall_m > 0 && g.floor_m >= 0)) {
              in.error(cp, "length_m, width_m and wall_m must be positive, floor_m not negative");
              rule_ok = false;
            }
            rule.container = g;
          } else {
            rule_ok = false;
          }
        } else if (rule.kind == SensingRuleKind::kContainerVolume) {
          in.error(
              rp,
              "a container_volume rule needs \"container\": {length_m, width_m, floor_m, wall_m}");
          rule_ok = false;
        }
        if (!place || !kind_text) rule_ok = false;
        if (place) rule.place = *place;
        flag.rule = rule;
      }
    }
    if (!name || !initial || !rule_ok) return;
    flag.name = *name;
    flag.initial = *initial;
    site.default_flags.push_back(std::move(flag));
    where.default_flags.push_back(here);
  });
}

void parse_write_rules(common::JsonReader& in, const json& root, Site& site, SitePointers& where) {
  if (const auto resets = in.string(root, "", "default_flag_resets", false)) {
    if (*resets == "allow_false") {
      site.machines_reset_default_flags = true;
    } else if (*resets != "refuse") {
      in.error("/default_flag_resets",
               "expected \"refuse\" or \"allow_false\", got '" + *resets + "'");
    }
  }
  for_each_object(in, root, "write_permissions", true, [&](const json& o, const std::string& here) {
    in.check_keys(o, here, {"writer", "flags", "values", "description"});
    auto writer = in.string(o, here, "writer", true);
    auto patterns = in.strings(o, here, "flags", true);
    WriteRule rule;
    bool ok = true;
    if (const json* values = in.array(o, here, "values", false)) {
      rule.values.emplace();
      for (std::size_t i = 0; i < values->size(); ++i) {
        auto v = read_flag_value(in, (*values)[i],
                                 common::pointer_append(common::pointer_append(here, "values"), i));
        if (!v) {
          ok = false;
        } else {
          rule.values->push_back(*v);
        }
      }
    }
    if (patterns && patterns->empty()) {
      in.error(common::pointer_append(here, "flags"), "needs at least one flag name or pattern");
      ok = false;
    }
    if (!writer || !patterns || !ok) return;
    rule.writer = *writer;
    rule.patterns = std::move(*patterns);
    site.write_rules.push_back(std::move(rule));
    where.write_rules.push_back(here);
  });
}

}  // namespace tandem::site
