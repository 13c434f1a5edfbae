#pragma once
// The differential test of the verifier against the twin: each mutant of a scenario's
// plan (planner/verify/mutants.hpp) is verified and rehearsed over a sweep, and lands
// in one of four cells. "Verified but unsafe on the twin" must stay empty: it is a
// wrong verdict in the unsafe direction. "Refused but fine" is what conservatism costs.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rehearsal/scenario_run.hpp"

namespace tandem::rehearsal {

struct MutantOutcome {
  std::string scenario, description;
  /// "plan" (the scenario's plan as written), "normalized" (it with every flag the
  /// verifier proves redundant dropped) or "mutant".
  std::string role = "mutant";
  bool compiled = false;  ///< the pipeline compiled trees for it
  bool verified = false;  ///< the verifier found no error
  std::string refusal;    ///< the first error the checker, compiler or verifier found
  std::vector<std::string> counter_example;  ///< the verifier's, for that error
  int runs = 0, run_successes = 0;           ///< runs stop at the first that fails
  bool fine = false;                         ///< every run met every criterion of the scenario
  std::string unsafe;                        ///< the first failing run's reason
  std::uint64_t failing_seed = 0;
  bool failing_varied = false;
  /// The earlier plan of this scenario whose trees are these, byte for byte: its runs
  /// are this one's (a rehearsal is a function of trees, site and seed), not repeated.
  std::string same_trees_as;
  /// Its runs' steps that ticked trees, and of them those taken from the plan's run of
  /// the same sweep index instead of run again (branched_runs.hpp).
  std::size_t steps = 0, steps_from_plan = 0;

  [[nodiscard]] nlohmann::json to_json() const;
};

/// Which of a scenario's mutants to run: `count` of them from the `first` (count 0: to
/// the last), so that a campaign can share one scenario's mutants among processes.
struct MutantSlice {
  int first = 0;
  int count = 0;
};

/// How many mutants the scenario's plan has; 0 when it does not plan.
[[nodiscard]] int count_mutants(const Scenario& scenario, const site::Site& site);

/// The scenario's plan, its normalized form (when normalize drops a flag) and the
/// mutants of the plan in `slice`, each verified and rehearsed `runs` times (the nominal
/// run, then varied ones) until one fails; a run ends at its first collision or broken
/// safety rule. The plan and its normalized form are rehearsed in the slice that starts
/// at the first mutant only (every slice verifies the plan: its work is what a mutant
/// must do). Plans whose trees equal an earlier one's share its runs.
[[nodiscard]] std::vector<MutantOutcome> run_mutants(const Scenario& scenario,
                                                     const site::Site& site, int runs,
                                                     MutantSlice slice = {});

/// The four cells over every outcome, and every verified-but-unsafe case.
struct CampaignTable {
  int verified_fine = 0, verified_unsafe = 0, refused_unsafe = 0, refused_fine = 0;
  int not_compiled = 0;  ///< refused before any tree existed: nothing to rehearse
  int rehearsals = 0;
  int shared = 0;  ///< plans whose trees equal an earlier plan's, which shared its runs
  std::size_t steps = 0, steps_from_plan = 0;  ///< over every run
  std::vector<MutantOutcome> verified_but_unsafe, refused_but_fine;
  /// Scenarios whose normalized plan was rehearsed beside the plan, and those where it
  /// met the criteria in fewer runs ("normalize must never make a plan worse").
  int normalize_compared = 0;
  std::vector<std::string> normalize_worse;

  [[nodiscard]] std::string to_markdown() const;
  [[nodiscard]] nlohmann::json to_json() const;
};

[[nodiscard]] CampaignTable tabulate(const std::vector<MutantOutcome>& outcomes);
[[nodiscard]] MutantOutcome mutant_from_json(const nlohmann::json& j);

}  // namespace tandem::rehearsal
