#pragma once
// Stage 1 without an LLM: a rule-based reader of English earthwork instructions. It
// reads the instruction into a task (planner/sync/task.hpp), and the coordination
// protocol turns that into an Action Sequence with explicit effects and only the
// synchronization flags the cross-machine order needs. Words it cannot place, a truck
// it cannot tell apart and a count of zero are errors that say so; it never guesses.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner {

struct OfflinePlan {
  std::optional<ActionSequence> sequence;  ///< set when the instruction was understood
  std::vector<common::Diagnostic> diagnostics;
};

[[nodiscard]] OfflinePlan plan_offline(std::string_view instruction, const site::Site& site);

}  // namespace tandem::planner
