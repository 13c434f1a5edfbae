// Cross-reference and geometry checks over a parsed site.

#include <cmath>
#include <set>

#include "site/site_sections.hpp"

namespace tandem::site {
namespace {

constexpr double kPathStartTolerance_m = 3.0;

std::string join_names(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

double polygon_area(const std::vector<Point2>& polygon) {
  double twice = 0;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    twice += polygon[j].x * polygon[i].y - polygon[i].x * polygon[j].y;
  }
  return std::abs(twice) / 2;
}

template <typename T, typename Key>
void check_unique(common::JsonReader& in, const std::vector<T>& items,
                  const std::vector<std::string>& where, Key key, const char* what) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string k = key(items[i]);
    if (!seen.insert(k).second) in.error(where[i], "duplicate " + std::string(what) + " " + k);
  }
}

// A {role: record} map of a place (performed by each excavator) or a machine.
void check_role_records(common::JsonReader& in, const Site& site, const std::string& pointer,
                        const std::map<std::string, std::string>& roles,
                        const std::vector<const Machine*>& performers, MachineType type) {
  for (const auto& [role, record_name] : roles) {
    const std::string here =
        common::pointer_append(common::pointer_append(pointer, "records"), role);
    // "release@excavation_point_2": the record to use when the performer stands there.
    const std::size_t at = role.find('@');
    const std::string base = role.substr(0, at);
    if (at != std::string::npos && site.find_place(role.substr(at + 1)) == nullptr) {
      in.error(here, "unknown place '" + role.substr(at + 1) + "' after '@'");
    }
    const auto schema = role_schema(type, base);
    if (!schema) {
      in.error(here, "unknown role '" + base + "' for a " + std::string(to_string(type)));
      continue;
    }
    for (const Machine* m : performers) {
      const Record* r = site.find_record(m->model_name, record_name);
      if (r == nullptr) {
        in.error(here, "record '" + record_name + "' not found for model_name " + m->model_name);
      } else if (record_schema_name(r->value) != *schema) {
        in.error(here, "record '" + record_name + "' of " + m->model_name + " is a " +
                           std::string(record_schema_name(r->value)) + ", the role needs a " +
                           std::string(*schema));
      }
    }
  }
}

void check_paths(common::JsonReader& in, const Site& site, const SitePointers& where) {
  for (std::size_t i = 0; i < site.paths.size(); ++i) {
    const Path& path = site.paths[i];
    const std::string& here = where.paths[i];
    const Machine* m = site.find_machine(path.machine);
    const Place* from = site.find_place(path.from);
    const Place* to = site.find_place(path.to);
    if (m == nullptr)
      in.error(common::pointer_append(here, "machine"), "unknown machine " + path.machine);
    if (from == nullptr)
      in.error(common::pointer_append(here, "from"), "unknown place " + path.from);
    if (to == nullptr) in.error(common::pointer_append(here, "to"), "unknown place " + path.to);
    if (m == nullptr) continue;
    const Record* r = site.find_record(m->model_name, path.record);
    if (r == nullptr) {
      in.error(common::pointer_append(here, "record"),
               "record '" + path.record + "' not found for model_name " + m->model_name);
      continue;
    }
    const auto* w = std::get_if<Waypoints>(&r->value);
    if (w == nullptr) {
      in.error(common::pointer_append(here, "record"),
               "record '" + path.record + "' is a " + std::string(record_schema_name(r->value)) +
                   ", a path needs waypoints");
      continue;
    }
    if (!path.swing_record.empty()) {
      const Record* s = site.find_record(m->model_name, path.swing_record);
      if (s == nullptr || !std::holds_alternative<TargetAngle>(s->value)) {
        in.error(common::pointer_append(here, "swing_record"),
                 "needs a target_angle record '" + path.swing_record + "' of " + m->model_name);
      }
    }
    if (to != nullptr && !point_in_polygon(to->zone, {w->x.back(), w->y.back()})) {
      in.error(common::pointer_append(here, "record"),
               "path '" + path.record + "' ends outside the zone of " + to->name);
    }
    if (from != nullptr &&
        std::hypot(w->x.front() - from->pose.x, w->y.front() - from->pose.y) >
            kPathStartTolerance_m &&
        !point_in_polygon(from->zone, {w->x.front(), w->y.front()})) {
      in.warning(common::pointer_append(here, "record"),
                 "path '" + path.record + "' starts away from " + from->name);
    }
  }
}

}  // namespace

void check_site(common::JsonReader& in, const Site& site, const SitePointers& where) {
  check_unique(
      in, site.places, where.places, [](const Place& p) { return p.name; }, "place");
  check_unique(
      in, site.machines, where.machines, [](const Machine& m) { return m.id; }, "machine id");
  check_unique(
      in, site.machines, where.machines, [](const Machine& m) { return m.model_name; },
      "model_name");
  check_unique(
      in, site.records, where.records,
      [](const Record& r) { return "(" + r.model_name + ", " + r.record_name + ")"; }, "record");
  check_unique(
      in, site.default_flags, where.default_flags, [](const DefaultFlag& f) { return f.name; },
      "default flag");

  std::set<std::string> models, ids;
  for (const Machine& m : site.machines) {
    models.insert(m.model_name);
    ids.insert(m.id);
  }
  std::set<std::string> place_names;
  for (const Place& p : site.places) place_names.insert(p.name);

  for (std::size_t i = 0; i < site.places.size(); ++i) {
    const Place& p = site.places[i];
    if (polygon_area(p.zone) < 1e-6) {
      in.error(common::pointer_append(where.places[i], "zone"), "zone polygon has no area");
    } else if (!point_in_polygon(p.zone, {p.pose.x, p.pose.y})) {
      in.warning(common::pointer_append(where.places[i], "pose"),
                 "pose lies outside the place's zone");
    }
    check_role_records(in, site, where.places[i], p.records,
                       site.machines_of_type(MachineType::kExcavator), MachineType::kExcavator);
  }
  for (std::size_t i = 0; i < site.machines.size(); ++i) {
    const Machine& m = site.machines[i];
    if (!place_names.count(m.initial_place)) {
      in.error(common::pointer_append(where.machines[i], "initial_place"),
               "unknown place " + m.initial_place + " (places: " + join_names(place_names) + ")");
    }
    check_role_records(in, site, where.machines[i], m.records, {&m}, m.type);
  }
  for (std::size_t i = 0; i < site.records.size(); ++i) {
    if (!models.count(site.records[i].model_name)) {
      in.error(common::pointer_append(where.records[i], "model_name"),
               "record names unknown machine model " + site.records[i].model_name +
                   " (machines' model_names: " + join_names(models) + ")");
    }
  }
  check_paths(in, site, where);
  for (std::size_t i = 0; i < site.default_flags.size(); ++i) {
    const DefaultFlag& f = site.default_flags[i];
    if (!f.rule) continue;
    const std::string rp = common::pointer_append(where.default_flags[i], "rule");
    if (!place_names.count(f.rule->place)) {
      in.error(common::pointer_append(rp, "place"), "unknown place " + f.rule->place);
    }
    if (f.rule->kind != SensingRuleKind::kPileVolume && !f.rule->machine_type) {
      in.error(common::pointer_append(rp, "machine_type"), "this rule kind needs a machine_type");
    }
  }
  for (std::size_t i = 0; i < site.write_rules.size(); ++i) {
    const std::string& w = site.write_rules[i].writer;
    if (w != "sensing" && w != "operator" && !ids.count(w)) {
      in.error(common::pointer_append(where.write_rules[i], "writer"),
               "unknown writer " + w + " (expected sensing, operator or a machine id)");
    }
  }
}

}  // namespace tandem::site
