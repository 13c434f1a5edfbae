#pragma once
// One scenario end to end: plan (offline planner, or the scenario's own Action
// Sequence), check, compile, verify, rehearse on the twin, judge. What `tandem
// scenario` runs and `tandem bench` runs for each file.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rehearsal/scenario.hpp"

namespace tandem::rehearsal {

/// The plan of a scenario and the paper's Table II measures of it.
struct PlanOutcome {
  bool planned = false;             ///< trees were compiled
  std::vector<std::string> errors;  ///< why not, or the verifier's errors
  std::string sequence_text;        ///< the Action Sequence with explicit effects
  std::vector<std::pair<std::string, std::string>> trees;  ///< machine, XML
  int nodes = 0;                                           ///< NN: nodes of every tree
  int redundant_flags = 0;  ///< NRF: flags the verifier proves redundant
  long tokens = 0;          ///< TU: LLM tokens (0 for the offline planner)
  double seconds = 0;       ///< GT: plan, check and compile
  bool verified = false;    ///< the verifier found no error
};

struct ScenarioOutcome {
  std::string id, category, instruction;
  PlanOutcome plan;
  bool rehearsed = false;
  RehearsalResult rehearsal;
  std::vector<CriterionResult> criteria;
  bool success = false;  ///< verified, rehearsed, every criterion passed
  std::string reason;    ///< why not, in one line; empty on success
  /// For a broken scenario: it failed the way its expect_failure says.
  bool failed_as_expected = false;

  [[nodiscard]] nlohmann::json to_json() const;
};

/// Runs the scenario on its site (as load_scenario_file read it). With `out_dir`,
/// writes action_sequence.txt, bt/*.xml, result.json and outcome.json there. Errors of
/// the scenario become the outcome's reason; it throws only when the output cannot be
/// written.
[[nodiscard]] ScenarioOutcome run_scenario(const Scenario& scenario, const site::Site& site,
                                           const std::filesystem::path& out_dir = {});

}  // namespace tandem::rehearsal
