// judge(): a scenario's criteria against the rehearsal's measurements.

#include <cstdio>

#include "rehearsal/scenario.hpp"

namespace tandem::rehearsal {
namespace {

std::string m3(double v, bool sign = false) {
  char buf[32];
  std::snprintf(buf, sizeof buf, sign ? "%+.3f m3" : "%.3f m3", v);
  return buf;
}

std::string range(const std::optional<double>& min, const std::optional<double>& max, bool sign) {
  if (min && max) return m3(*min, sign) + " .. " + m3(*max, sign);
  if (min) return "at least " + m3(*min, sign);
  return "at most " + m3(*max, sign);
}

bool within(double v, const std::optional<double>& min, const std::optional<double>& max) {
  return (!min || v >= *min) && (!max || v <= *max);
}

}  // namespace

std::vector<CriterionResult> judge(const Scenario& scenario, const RehearsalResult& r) {
  const Criteria& c = scenario.criteria;
  std::vector<CriterionResult> out;
  if (c.trees_succeed) {
    std::string measured;
    bool all = !r.tree_results.empty();
    for (const auto& [machine, status] : r.tree_results) {
      measured += (measured.empty() ? "" : ", ") + machine + " " + status;
      all = all && status == "SUCCESS";
    }
    out.push_back({"trees succeed", "every tree SUCCESS", measured + " (" + r.outcome + ")", all});
  }
  for (const SoilCriterion& s : c.soil) {
    const auto it = r.soil_change_m3.find(s.place);
    const double v = it == r.soil_change_m3.end() ? 0 : it->second;
    out.push_back({"soil at " + s.place, range(s.min_m3, s.max_m3, true), m3(v, true),
                   within(v, s.min_m3, s.max_m3)});
  }
  for (const LoadsCriterion& l : c.loads) {
    const auto it = r.loads_m3.find(l.truck);
    const std::vector<double> loads = it == r.loads_m3.end() ? std::vector<double>{} : it->second;
    std::string measured = std::to_string(loads.size()) + " (";
    bool ok = static_cast<int>(loads.size()) == l.count;
    for (std::size_t i = 0; i < loads.size(); ++i) {
      measured += (i ? ", " : "") + m3(loads[i]);
      ok = ok && loads[i] >= l.min_each_m3;
    }
    out.push_back({"loads dumped by " + l.truck,
                   std::to_string(l.count) + ", each at least " + m3(l.min_each_m3), measured + ")",
                   ok});
  }
  for (const BedCriterion& b : c.beds) {
    const auto it = r.final_machines.find(b.truck);
    const double v = it == r.final_machines.end() ? 0 : it->second.bed_soil_m3;
    out.push_back({"soil in the bed of " + b.truck, range(b.min_m3, b.max_m3, false), m3(v),
                   within(v, b.min_m3, b.max_m3)});
  }
  for (const auto& [machine, place] : c.final_places) {
    const auto it = r.final_machines.find(machine);
    const std::string at = it == r.final_machines.end()
                               ? ""
                               : (it->second.place.empty() ? "(no place)" : it->second.place);
    out.push_back({machine + " ends at", place, at, at == place});
  }
  if (c.no_collision) {
    std::size_t n = 0;
    std::string first;
    for (const twin::Event& e : r.events) {
      if (e.kind != "collision" && e.kind != "self_collision") continue;
      if (n++ == 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f s ", e.time);
        first = buf + e.part_a + " / " + e.part_b;
      }
    }
    out.push_back(
        {"no collision", "0", n == 0 ? "0" : std::to_string(n) + ", first " + first, n == 0});
  }
  // Overloads are the monitor's too, judged apart: a bed over its payload is no flag.
  const auto judge_violations = [&](const char* name, bool overloads) {
    std::size_t n = 0;
    std::string first;
    for (const Violation& v : r.violations) {
      if ((v.kind == "overload") != overloads) continue;
      if (n++ == 0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f s ", v.time);
        first = ", first " + std::string(buf) + v.detail;
      }
    }
    out.push_back({name, "0", std::to_string(n) + first, n == 0});
  };
  if (c.no_sync_violation) judge_violations("no sync violation", false);
  if (c.no_overload) judge_violations("no overload", true);
  return out;
}

}  // namespace tandem::rehearsal
