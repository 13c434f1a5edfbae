#pragma once
// One scenario end to end: plan (offline planner, or the scenario's own Action
// Sequence), check, compile, verify, rehearse on the twin, judge. What `tandem
// scenario` runs and `tandem bench` runs for each file.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/sequence/action_sequence.hpp"
#include "planner/verify/model_checker.hpp"
#include "planner/verify/work_summary.hpp"
#include "rehearsal/scenario.hpp"

namespace tandem::rehearsal {

/// What stage 1 made of an instruction: the plan or why not, and its LLM tokens (its
/// time is part of the plan's GT, measured around it).
struct Stage1Plan {
  std::optional<planner::ActionSequence> sequence;
  std::vector<std::string> errors;
  long tokens = 0;
  nlohmann::json details;               ///< the planner's own record (an LLM's rounds), or null
  std::vector<std::string> understood;  ///< the planner's restatement, if it gives one
};
/// Stage 1 for a scenario's instruction; unset: the offline planner.
using Stage1 = std::function<Stage1Plan(const std::string& instruction, const site::Site& site)>;

/// What stage 2 made of a verified plan when it is not the compiler (a model's trees,
/// taken only once they verify and do the plan's work), or why not.
struct Stage2Trees {
  std::vector<std::pair<std::string, std::string>> trees;  ///< machine, XML
  int nodes = 0;
  long tokens = 0;
  std::vector<std::string> errors;
  nlohmann::json details;  ///< the model's rounds
};
/// Stage 2 for a checked plan (effects explicit); unset: the compiler's trees.
using Stage2 =
    std::function<Stage2Trees(const planner::ActionSequence& plan, const site::Site& site)>;

/// The plan of a scenario and the paper's Table II measures of it.
struct PlanOutcome {
  bool planned = false;             ///< trees were compiled
  std::vector<std::string> errors;  ///< why not, or the verifier's errors
  std::string sequence_text;        ///< the Action Sequence with explicit effects
  std::vector<std::pair<std::string, std::string>> trees;  ///< machine, XML
  int nodes = 0;                                           ///< NN: nodes of every tree
  int redundant_flags = 0;                   ///< NRF: flags the verifier proves redundant
  long tokens = 0;                           ///< TU: LLM tokens (0 for the offline planner)
  double seconds = 0;                        ///< GT: plan, check and compile
  bool verified = false;                     ///< the verifier found no error
  std::optional<planner::WorkSummary> work;  ///< the verifier's account of the plan's work
  nlohmann::json stage1;                     ///< Stage1Plan::details
  nlohmann::json stage2;                     ///< Stage2Trees::details (null: the compiler)
  std::vector<std::string> understood;       ///< what stage 1 understood, in plain English
  std::vector<planner::Finding> findings;    ///< the verifier's, with their counter-examples
};

/// One rehearsal of a scenario's sweep, judged.
struct SweepRun {
  std::uint64_t seed = 0;
  bool varied = false;  ///< false for the nominal run (the scenario's own seed)
  bool success = false;
  std::string reason;  ///< the criteria that failed, or the outcome
};

struct ScenarioOutcome {
  std::string id, category, instruction;
  PlanOutcome plan;
  bool rehearsed = false;
  RehearsalResult rehearsal;              ///< the nominal run
  std::vector<CriterionResult> criteria;  ///< of the nominal run
  std::vector<SweepRun> runs;             ///< the nominal run first, then the varied ones
  int runs_asked = 1;                     ///< all of them fail when the plan does not verify
  bool success = false;  ///< verified, rehearsed, every criterion passed in every run
  std::string reason;    ///< why not, in one line; empty on success
  /// For a broken scenario: it failed the way its expect_failure says.
  bool failed_as_expected = false;

  [[nodiscard]] nlohmann::json to_json() const;
};

/// The scenario's plan (stage 1's, or its own Action Sequence), checked, compiled and
/// verified; with `stage2`, its trees in place of the compiler's once the plan verifies.
[[nodiscard]] PlanOutcome plan_scenario(const Scenario& scenario, const site::Site& site,
                                        const Stage1& stage1 = {}, const Stage2& stage2 = {});

/// Run `k` of the scenario's sweep of `trees`, judged by its criteria: k = 0 is the
/// nominal run with the scenario's seed, k > 0 varied as seed + k (rehearsal/sweep.hpp).
/// `until_unsafe`: the run ends at its first collision or broken safety rule when the
/// scenario's criteria forbid them (the verdict is then "failed", whatever follows).
/// Throws what rehearse() throws.
struct JudgedRun {
  SweepRun run;
  RehearsalOptions options;
  RehearsalResult result;
  std::vector<CriterionResult> criteria;
};
[[nodiscard]] JudgedRun rehearse_judged(const Scenario& scenario, const site::Site& site,
                                        const std::vector<TreeSource>& trees, int k,
                                        bool until_unsafe = false);
/// The options of run `k` of the scenario's sweep (rehearse_judged's).
[[nodiscard]] RehearsalOptions sweep_run_options(const Scenario& scenario, const site::Site& site,
                                                 int k, bool until_unsafe);
/// Run `k` of the sweep, rehearsed with `options` (sweep_run_options), judged.
[[nodiscard]] JudgedRun judge_run(const Scenario& scenario, int k, const RehearsalOptions& options,
                                  RehearsalResult result);

/// Runs the scenario on its site (as load_scenario_file read it): its plan once, then
/// `runs` rehearsals, the first with the scenario's seed and nominal timing, each
/// further one varied as run seed+k of a sweep (rehearsal/sweep.hpp). With `out_dir`,
/// writes action_sequence.txt, bt/*.xml, result.json (the nominal run),
/// runs/seed_K.json for every varied run that failed, and outcome.json there. Errors of
/// the scenario become the outcome's reason; it throws only when the output cannot be
/// written.
[[nodiscard]] ScenarioOutcome run_scenario(const Scenario& scenario, const site::Site& site,
                                           const std::filesystem::path& out_dir = {}, int runs = 1,
                                           const Stage1& stage1 = {}, const Stage2& stage2 = {});

}  // namespace tandem::rehearsal
