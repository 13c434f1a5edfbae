#pragma once
// Run k of a scenario's sweep, for a plan and many variants of it at once (the mutant
// campaign): each variant shares with the plan's run every step before the first at
// which its trees do otherwise (shared_prefix.hpp). The plan's run is recorded, each
// variant replayed on the record without the twin, and the plan's run repeated; at each
// variant's step the process forks (fork(2): the whole run, copied), and the child goes
// on with the variant's trees to the end, judges its run and reports it. The variant's
// verdict is the one its own run from the start would give: the steps it shared are that
// run's, call for call.

#include <cstddef>
#include <vector>

#include "rehearsal/scenario_run.hpp"

namespace tandem::rehearsal {

struct BranchedRuns {
  JudgedRun plan;
  std::vector<SweepRun> variants;  ///< in the order given
  /// Per variant, its run's steps that ticked trees, and of them those it took from
  /// the plan's run.
  std::vector<std::size_t> steps, shared_steps;
  /// Variants whose child could not report and were rehearsed here from the start.
  int rerun = 0;
};

/// Run `k` of the sweep (rehearse_judged's) of `plan` and of each variant. A variant
/// whose trees fail to load gets the error as its reason, as rehearse_judged's caller
/// would.
[[nodiscard]] BranchedRuns rehearse_branched(const Scenario& scenario, const site::Site& site,
                                             const std::vector<TreeSource>& plan,
                                             const std::vector<std::vector<TreeSource>>& variants,
                                             int k, bool until_unsafe);

}  // namespace tandem::rehearsal
