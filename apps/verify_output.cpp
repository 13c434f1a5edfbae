#include "apps/verify_output.hpp"

namespace tandem::apps {

nlohmann::json verify_json(const planner::VerifyReport& r) {
  nlohmann::json findings = nlohmann::json::array();
  for (const planner::Finding& f : r.findings) {
    nlohmann::json j = {{"kind", planner::to_string(f.kind)},
                        {"severity", f.error ? "error" : "warning"},
                        {"message", f.message},
                        {"counter_example", f.counter_example}};
    if (f.step != 0) j["step"] = f.step;
    if (!f.flag.empty()) j["flag"] = f.flag;
    findings.push_back(std::move(j));
  }
  nlohmann::json j = {{"ok", r.ok()},
                      {"states", r.states},
                      {"transitions", r.transitions},
                      {"complete", r.complete},
                      {"redundant_flags", r.redundant_flags},
                      {"nrf", r.redundant_flags.size()},
                      {"findings", std::move(findings)}};
  if (r.work) j["work"] = work_json(*r.work);
  return j;
}

nlohmann::json work_json(const planner::WorkSummary& w) {
  return {{"dug_loads", w.dug}, {"soil_loads", w.soil}, {"truck_loads", w.loaded},
          {"dumps", w.dumps},   {"bed_loads", w.beds},  {"final_places", w.places},
          {"text", w.text()}};
}

std::optional<planner::WorkSummary> work_from_json(const nlohmann::json& j, std::string& error) {
  planner::WorkSummary w;
  try {
    for (const char* key : {"soil_loads", "bed_loads", "final_places"}) {
      if (!j.is_object() || !j.contains(key)) {
        error = std::string("work: missing member '") + key + "'";
        return std::nullopt;
      }
    }
    if (j.contains("dug_loads")) w.dug = j.at("dug_loads").get<std::map<std::string, int>>();
    if (j.contains("truck_loads")) w.loaded = j.at("truck_loads").get<std::map<std::string, int>>();
    if (j.contains("dumps")) w.dumps = j.at("dumps").get<std::map<std::string, int>>();
    w.soil = j.at("soil_loads").get<std::map<std::string, int>>();
    w.beds = j.at("bed_loads").get<std::map<std::string, int>>();
    w.places = j.at("final_places").get<std::map<std::string, std::string>>();
  } catch (const nlohmann::json::exception& e) {
    error = std::string("work: ") + e.what();
    return std::nullopt;
  }
  return w;
}

void print_verify(std::ostream& out, const std::string& file, const planner::VerifyReport& r) {
  for (const planner::Finding& f : r.findings) {
    out << file << ": " << (f.error ? "error" : "warning") << ": [" << planner::to_string(f.kind)
        << "] " << f.message << "\n";
    for (const std::string& line : f.counter_example) out << "    " << line << "\n";
  }
  if (r.work) out << file << ": work: " << r.work->text() << "\n";
  out << file << ": " << r.states << " states, " << r.transitions << " transitions"
      << (r.complete ? "" : " (incomplete)") << "; " << r.redundant_flags.size()
      << " redundant flag" << (r.redundant_flags.size() == 1 ? "" : "s") << "; "
      << (r.ok() ? "verified" : "NOT verified") << "\n";
}

}  // namespace tandem::apps
