#pragma once
// Stage 1 without an LLM: a rule-based semantic parser for English earthwork
// instructions that writes an Action Sequence with explicit effects and only the
// synchronization flags the cross-machine order needs (default sensing flags where
// the world state is what matters). Words it cannot place are an error that quotes
// them; it never guesses.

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
