#pragma once
// What the offline planner understood of an instruction, as the readings tests compare
// it: the plan's restatement, one line each, or "REFUSED: " and the first diagnostic.

#include <string>

#include "planner/offline/offline_planner.hpp"
#include "tests/planner/site_files.hpp"

namespace tandem::planner::readings {

constexpr const char* kPaper = "assets/sites/paper_site.json";
constexpr const char* kTwo = "assets/sites/two_trucks.json";
constexpr const char* kThree = "assets/sites/three_carriers.json";

inline std::string understood(const char* site, const char* instruction) {
  const OfflinePlan plan = plan_offline(instruction, site_named(site));
  if (!plan.sequence)
    return "REFUSED: " + (plan.diagnostics.empty() ? std::string() : plan.diagnostics[0].message);
  std::string said;
  for (const std::string& line : plan.restatement) said += line + "\n";
  return said;
}

}  // namespace tandem::planner::readings
