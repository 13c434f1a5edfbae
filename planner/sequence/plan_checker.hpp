#pragma once
// Validates an Action Sequence against the skill table and a site, and makes the
// effects of paper-format sequences explicit (reporting each inferred one).

#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "planner/sequence/effect_inference.hpp"
#include "site/site.hpp"

namespace tandem::planner {

struct PlanCheck {
  std::vector<common::Diagnostic> diagnostics;
  std::vector<InferredEffect> inferred;
  /// The input with every inferred effect written out; what later stages compile.
  ActionSequence explicit_sequence;
};

/// Checks: step numbering; unknown skills, machines and places (with suggestions);
/// skills a machine type lacks; arity and argument kinds; flags read but never
/// written; writes the site does not permit; generated flags without description.
[[nodiscard]] PlanCheck check_plan(const ActionSequence& sequence, const site::Site& site,
                                   const std::string& file = "");

}  // namespace tandem::planner
