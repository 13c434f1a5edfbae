#pragma once
// Turns the clauses the reader found into a task: who does what, how often, in which
// order. Counts are resolved here (loads, trips, loads per trip, "each"), repetitions
// and references are expanded, negations become constraints the task must keep.
// Internal to the offline planner.

#include <string>
#include <vector>

#include "planner/offline/reading.hpp"
#include "planner/sync/task.hpp"

namespace tandem::planner::offline {

/// What the task must keep that the coordinator cannot see in a step: a machine that
/// must end where the instruction leaves it.
struct StayConstraint {
  std::string machine;
  std::string place;
  std::string words;  ///< the clause that asks for it
};

struct Interpretation {
  Task task;
  std::vector<StayConstraint> stays;
  /// Readings the instruction left to the planner ("3 buckets in 2 trips: 2 + 1"),
  /// said back to the user with the plan.
  std::vector<std::string> notes;
  std::string error;  ///< why there is no task, or empty
};

[[nodiscard]] Interpretation interpret(const Reading& reading, const site::Site& site);

}  // namespace tandem::planner::offline
