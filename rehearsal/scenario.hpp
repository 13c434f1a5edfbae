#pragma once
// A benchmark scenario (scenarios/*/NN_name.json): an instruction, the site it runs
// on, and success criteria judged on the twin's measured state after the rehearsal,
// never on the plan. Schema in scenarios/README.md.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "rehearsal/rehearsal.hpp"
#include "site/site.hpp"

namespace tandem::rehearsal {

/// Ground soil gained (lost when negative) inside a place's zone, m³.
struct SoilCriterion {
  std::string place;
  std::optional<double> min_m3, max_m3;
};

/// Loads a truck dumped: how many, and the least each must hold.
struct LoadsCriterion {
  std::string truck;
  int count = 0;
  double min_each_m3 = 0;
};

/// Soil left in a truck's bed at the end.
struct BedCriterion {
  std::string truck;
  std::optional<double> min_m3, max_m3;
};

struct Criteria {
  std::vector<SoilCriterion> soil;
  std::vector<LoadsCriterion> loads;
  std::vector<BedCriterion> beds;
  std::map<std::string, std::string> final_places;  ///< machine -> place its base ends in
  bool no_collision = true;
  bool no_sync_violation = true;
  bool no_overload = true;    ///< no truck's bed weighs more than its payload
  bool trees_succeed = true;  ///< every tree ends in SUCCESS
};

/// What a deliberately broken scenario must fail with.
struct ExpectedFailure {
  std::vector<std::string> failed_criteria;  ///< names of criteria that must fail
  std::string reason_contains;               ///< a phrase of the reported reason
};

struct Scenario {
  std::filesystem::path file;
  std::string id, category, instruction, source;
  std::filesystem::path site;       ///< relative to the working directory (repo root)
  std::filesystem::path plan_file;  ///< rehearse this Action Sequence instead of planning
  std::uint64_t seed = 1;
  double time_limit_s = 900;
  std::map<std::string, double> initial_bed_soil_m3;
  Criteria criteria;
  std::optional<ExpectedFailure> expect_failure;
};

struct ScenarioLoadResult {
  std::optional<Scenario> scenario;
  std::optional<site::Site> site;  ///< the scenario's site, loaded to check its names
  std::vector<common::Diagnostic> diagnostics;
};

/// Reads a scenario file; every problem is a diagnostic naming the file and JSON pointer.
[[nodiscard]] ScenarioLoadResult load_scenario_file(const std::filesystem::path& file);

struct CriterionResult {
  std::string name;      ///< "soil dumping_site", "loads dump_truck", "no collision", ...
  std::string expected;  ///< "+0.60..+1.00 m3"
  std::string measured;  ///< "+0.800 m3"
  bool passed = false;
};

/// Each criterion of `scenario` against what the rehearsal measured.
[[nodiscard]] std::vector<CriterionResult> judge(const Scenario& scenario,
                                                 const RehearsalResult& result);

}  // namespace tandem::rehearsal
