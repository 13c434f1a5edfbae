#include "rehearsal/scenario.hpp"

#include <nlohmann/json.hpp>

#include "common/file_io.hpp"
#include "common/json_reader.hpp"
#include "site/site_loader.hpp"

namespace tandem::rehearsal {
namespace {

using nlohmann::json;

// Reads an optional [min, max] pair ("min_m3", "max_m3") of an object.
void read_range(common::JsonReader& in, const json& o, const std::string& p,
                std::optional<double>& min, std::optional<double>& max) {
  min = in.number(o, p, "min_m3", false);
  max = in.number(o, p, "max_m3", false);
  if (!min && !max) in.error(p, "give min_m3, max_m3 or both");
  if (min && max && *min > *max) in.error(p, "min_m3 is above max_m3");
}

void read_criteria(common::JsonReader& in, const json& o, const std::string& p, Criteria& c) {
  in.check_keys(o, p,
                {"soil", "loads", "beds", "final_places", "no_collision", "no_sync_violation",
                 "no_overload", "trees_succeed"});
  // Each object of the array `key`, with its pointer.
  const auto each = [&](const char* key, std::initializer_list<const char*> keys, auto read) {
    const json* items = in.array(o, p, key, false);
    for (std::size_t i = 0; items != nullptr && i < items->size(); ++i) {
      const std::string at = common::pointer_append(common::pointer_append(p, key), i);
      if (!in.expect_object((*items)[i], at)) continue;
      in.check_keys((*items)[i], at, keys);
      read((*items)[i], at);
    }
  };
  each("soil", {"place", "min_m3", "max_m3"}, [&](const json& x, const std::string& at) {
    SoilCriterion s;
    s.place = in.string(x, at, "place", true).value_or("");
    read_range(in, x, at, s.min_m3, s.max_m3);
    c.soil.push_back(std::move(s));
  });
  each("loads", {"truck", "count", "min_each_m3"}, [&](const json& x, const std::string& at) {
    LoadsCriterion l;
    l.truck = in.string(x, at, "truck", true).value_or("");
    const auto count = in.number(x, at, "count", true);
    if (count && (*count < 0 || *count != static_cast<int>(*count)))
      in.error(common::pointer_append(at, "count"), "count must be a whole number, 0 or more");
    l.count = static_cast<int>(count.value_or(0));
    l.min_each_m3 = in.number(x, at, "min_each_m3", false).value_or(0);
    c.loads.push_back(std::move(l));
  });
  each("beds", {"truck", "min_m3", "max_m3"}, [&](const json& x, const std::string& at) {
    BedCriterion b;
    b.truck = in.string(x, at, "truck", true).value_or("");
    read_range(in, x, at, b.min_m3, b.max_m3);
    c.beds.push_back(std::move(b));
  });
  if (const json* places = in.member(o, p, "final_places", false)) {
    const std::string at = common::pointer_append(p, "final_places");
    if (in.expect_object(*places, at)) {
      for (const auto& [machine, place] : places->items()) {
        if (!place.is_string()) {
          in.error(common::pointer_append(at, machine), "a place name (string)");
          continue;
        }
        c.final_places[machine] = place.get<std::string>();
      }
    }
  }
  c.no_collision = in.boolean(o, p, "no_collision", false).value_or(true);
  c.no_sync_violation = in.boolean(o, p, "no_sync_violation", false).value_or(true);
  c.no_overload = in.boolean(o, p, "no_overload", false).value_or(true);
  c.trees_succeed = in.boolean(o, p, "trees_succeed", false).value_or(true);
}

// Names in the criteria must be the site's: a typo would make a criterion that
// cannot pass, or one that checks nothing.
void check_names(common::JsonReader& in, const Scenario& s, const site::Site& site) {
  const auto place = [&](const std::string& name, const std::string& at) {
    if (site.find_place(name) == nullptr)
      in.error(at, "'" + name + "' is no place of " + s.site.string());
  };
  const auto truck = [&](const std::string& name, const std::string& at) {
    const site::Machine* m = site.find_machine(name);
    if (m == nullptr || m->type != site::MachineType::kDumpTruck)
      in.error(at, "'" + name + "' is no dump truck of " + s.site.string());
  };
  for (std::size_t i = 0; i < s.criteria.soil.size(); ++i)
    place(s.criteria.soil[i].place, "/criteria/soil/" + std::to_string(i) + "/place");
  for (std::size_t i = 0; i < s.criteria.loads.size(); ++i)
    truck(s.criteria.loads[i].truck, "/criteria/loads/" + std::to_string(i) + "/truck");
  for (std::size_t i = 0; i < s.criteria.beds.size(); ++i)
    truck(s.criteria.beds[i].truck, "/criteria/beds/" + std::to_string(i) + "/truck");
  for (const auto& [machine, at] : s.criteria.final_places) {
    if (site.find_machine(machine) == nullptr)
      in.error("/criteria/final_places/" + machine, "'" + machine + "' is no machine of the site");
    place(at, "/criteria/final_places/" + machine);
  }
  for (const auto& [t, m3] : s.initial_bed_soil_m3) truck(t, "/initial/bed_soil_m3/" + t);
}

}  // namespace

ScenarioLoadResult load_scenario_file(const std::filesystem::path& file) {
  ScenarioLoadResult out;
  common::JsonReader in(file.string(), out.diagnostics);
  const std::optional<std::string> text = common::read_text_file(file);
  if (!text) {
    in.error("", "cannot read the file");
    return out;
  }
  json j;
  try {
    j = json::parse(*text);
  } catch (const json::parse_error& e) {
    in.error("", std::string("not JSON: ") + e.what());
    return out;
  }
  if (!in.expect_object(j, "")) return out;
  in.check_keys(j, "",
                {"id", "category", "instruction", "source", "site", "plan", "seed", "time_limit_s",
                 "initial", "criteria", "expect_failure", "description"});
  Scenario s;
  s.file = file;
  s.id = in.string(j, "", "id", true).value_or("");
  s.category = in.string(j, "", "category", true).value_or("");
  if (!s.category.empty() && s.category != "single" && s.category != "coordinated" &&
      s.category != "broken") {
    in.error("/category", "'" + s.category + "': single, coordinated or broken");
  }
  s.instruction = in.string(j, "", "instruction", true).value_or("");
  s.source = in.string(j, "", "source", false).value_or("");
  s.site = in.string(j, "", "site", true).value_or("");
  if (auto plan = in.string(j, "", "plan", false)) s.plan_file = file.parent_path() / *plan;
  const auto seed = in.number(j, "", "seed", false);
  if (seed && (*seed < 0 || *seed != static_cast<double>(static_cast<std::uint64_t>(*seed))))
    in.error("/seed", "a whole number, 0 or more");
  s.seed = seed ? static_cast<std::uint64_t>(*seed) : 1;
  s.time_limit_s = in.number(j, "", "time_limit_s", false).value_or(900);
  if (!(s.time_limit_s > 0)) in.error("/time_limit_s", "must be above 0");
  if (const json* initial = in.member(j, "", "initial", false);
      initial && in.expect_object(*initial, "/initial")) {
    in.check_keys(*initial, "/initial", {"bed_soil_m3"});
    if (const json* beds = in.member(*initial, "/initial", "bed_soil_m3", false);
        beds && in.expect_object(*beds, "/initial/bed_soil_m3")) {
      for (const auto& [truck, m3] : beds->items()) {
        if (!m3.is_number() || m3.get<double>() < 0) {
          in.error("/initial/bed_soil_m3/" + truck, "m3, a number 0 or more");
          continue;
        }
        s.initial_bed_soil_m3[truck] = m3.get<double>();
      }
    }
  }
  if (const json* c = in.member(j, "", "criteria", true); c && in.expect_object(*c, "/criteria"))
    read_criteria(in, *c, "/criteria", s.criteria);
  if (const json* e = in.member(j, "", "expect_failure", false);
      e && in.expect_object(*e, "/expect_failure")) {
    in.check_keys(*e, "/expect_failure", {"failed_criteria", "reason_contains"});
    ExpectedFailure f;
    f.failed_criteria = in.strings(*e, "/expect_failure", "failed_criteria", false)
                            .value_or(std::vector<std::string>{});
    f.reason_contains = in.string(*e, "/expect_failure", "reason_contains", false).value_or("");
    s.expect_failure = std::move(f);
  }
  if (!s.site.empty()) {
    site::SiteLoadResult loaded = site::load_site_file(s.site);
    if (!loaded.site) {
      in.error("/site", "the site " + s.site.string() + " does not load");
    } else {
      check_names(in, s, *loaded.site);
      out.site = std::move(loaded.site);
    }
  }
  if (!common::has_errors(out.diagnostics)) {
    out.scenario = std::move(s);
  } else {
    out.site.reset();
  }
  return out;
}

}  // namespace tandem::rehearsal
