#pragma once
// Stage 2 of the paper as a deterministic compiler: an Action Sequence (effects
// explicit, see plan_checker.hpp) and a site become one behavior tree per machine,
// in the native BehaviorTree.CPP v4 dialect or in the ROS2-TMS v3 dialect, each step
// in the paper's template:
//   ReactiveSequence[ RetryUntilSuccessful(-1)[ Sequence[ readers..., ConditionalExpression ] ],
//                     Sequence[ on_start writes, skill primitives, on_done writes ] ]
// Skills expand to primitives from the site's records; a missing record is an error
// that names it. No tokens, no output limit.

#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner {

enum class TreeDialect { kBtcpp4, kRos2Tms };

struct CompileOptions {
  TreeDialect dialect = TreeDialect::kBtcpp4;
  /// A WaitForClick before every primitive, as the authors' trees have (a person
  /// confirms each motion; rehearsal confirms by itself).
  bool human_gates = false;
  /// Attempts for the "..._plan" reachability checks before a motion (the authors
  /// retry forever, once a second; a plan that can never succeed then hangs).
  int plan_attempts = 5;
};

struct CompiledTree {
  std::string machine;     ///< site id
  std::string model_name;  ///< ROS2-TMS model_name
  std::string tree_id;     ///< BehaviorTree ID and main_tree_to_execute
  std::string xml;
  int node_count = 0;  ///< NN, the paper's metric: nodes of the tree as loaded
};

struct CompileResult {
  std::vector<CompiledTree> trees;  ///< one per machine with steps, in site order
  std::vector<common::Diagnostic> diagnostics;
};

/// `file` names the plan in diagnostics (step locations come from the sequence).
[[nodiscard]] CompileResult compile_trees(const ActionSequence& sequence, const site::Site& site,
                                          const CompileOptions& options = {},
                                          const std::string& file = "");

/// The expression as ROS2-TMS's ConditionalExpression reads it: comparisons joined by
/// `and`/`or` with `not` pushed down to the comparisons (it has no `not`).
[[nodiscard]] std::string conditional_expression_text(const FlagExpr& expr);

}  // namespace tandem::planner
