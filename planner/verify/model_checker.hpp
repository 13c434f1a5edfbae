#pragma once
// Explores every interleaving of the machines' steps over the abstract site of
// plan_model.hpp (each step starts, has its effect on the site, and ends, after any
// delay) with state hashing, and reports deadlocks, unsafe states, races on gates,
// steps that never run, flags read but never set (or set but never read), and
// redundant flags; and the work the plan does when every tree finishes, which must be
// the same in every interleaving (and the work expected, when that is given). Each
// finding carries the shortest interleaving that reaches it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "planner/verify/plan_model.hpp"
#include "planner/verify/work_summary.hpp"
#include "site/site.hpp"

namespace tandem::planner {

struct Finding {
  enum class Kind {
    kDeadlock,
    kSafety,
    kRace,          ///< a gate its own step falsifies while it runs
    kInterference,  ///< a gate another machine falsifies while the step runs
    kNeverRuns,
    kFlagNeverSet,
    kFlagNeverRead,
    kRedundantFlag,
    kWork,  ///< soil where the site takes none, a place out of reach, work that differs
  };
  Kind kind = Kind::kDeadlock;
  bool error = true;  ///< errors make `tandem verify` fail; the rest are warnings
  std::string message;
  int step = 0;      ///< the step concerned, when one is
  std::string flag;  ///< the flag concerned, when one is
  /// The shortest interleaving that reaches it: "3. dump_truck ends step 2 move(...) | F=true".
  std::vector<std::string> counter_example;
};

[[nodiscard]] std::string_view to_string(Finding::Kind kind);

struct VerifyOptions {
  std::size_t max_states = 2'000'000;  ///< beyond this the search stops and says so
  int max_loads = 24;                  ///< loads counted per truck and place, then capped
  /// A flag is reported redundant only when the model without it verifies too (one
  /// more search per candidate).
  bool confirm_redundant = true;
  /// Any running command may fail: the machine stops where it is and its tree ends.
  /// What follows is checked for safety; that the others then wait is no deadlock.
  bool explore_failures = true;
  /// The work the plan must do (the task's, or the plan's a mutant or an edit came
  /// from): other work is an error.
  std::optional<WorkSummary> expected_work;
};

struct VerifyReport {
  std::vector<Finding> findings;
  std::size_t states = 0;
  std::size_t transitions = 0;
  bool complete = true;  ///< false when max_states cut the search short
  std::vector<std::string> redundant_flags;
  /// Cross-machine orders that hold in every interleaving: (a, b), indices into the
  /// model's steps, when step a has always acted before step b starts.
  std::vector<std::pair<std::size_t, std::size_t>> orders;
  /// The work done once every tree has finished, when some interleaving finishes (the
  /// first one found, when they differ: that is an error).
  std::optional<WorkSummary> work;
  [[nodiscard]] bool ok() const;
};

[[nodiscard]] VerifyReport verify_model(const PlanModel& model, const site::Site& site,
                                        const VerifyOptions& options = {});

}  // namespace tandem::planner
