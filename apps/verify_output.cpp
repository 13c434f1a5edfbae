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
  return {{"ok", r.ok()},
          {"states", r.states},
          {"transitions", r.transitions},
          {"complete", r.complete},
          {"redundant_flags", r.redundant_flags},
          {"nrf", r.redundant_flags.size()},
          {"findings", std::move(findings)}};
}

void print_verify(std::ostream& out, const std::string& file, const planner::VerifyReport& r) {
  for (const planner::Finding& f : r.findings) {
    out << file << ": " << (f.error ? "error" : "warning") << ": [" << planner::to_string(f.kind)
        << "] " << f.message << "\n";
    for (const std::string& line : f.counter_example) out << "    " << line << "\n";
  }
  out << file << ": " << r.states << " states, " << r.transitions << " transitions"
      << (r.complete ? "" : " (incomplete)") << "; " << r.redundant_flags.size()
      << " redundant flag" << (r.redundant_flags.size() == 1 ? "" : "s") << "; "
      << (r.ok() ? "verified" : "NOT verified") << "\n";
}

}  // namespace tandem::apps
