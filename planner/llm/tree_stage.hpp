#pragma once
// Stage 2 with a language model (--bt-stage llm), as in the paper: the model writes
// one behavior tree per machine for a checked Action Sequence. Its trees are taken
// only when the executor loads each one (every node and port in its catalog), the
// verifier lifts them and proves them safe in every interleaving, and they do the
// plan's work; what is wrong goes back to the model as in stage 1. The deterministic
// compiler stays the default; this stage is for comparison.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/llm/chat_client.hpp"
#include "planner/llm/prompt.hpp"
#include "planner/llm/repair_loop.hpp"
#include "planner/llm/structured_plan.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "planner/verify/model_checker.hpp"
#include "site/site.hpp"

namespace tandem::planner::llm {

struct TreeStageOptions {
  int repair_rounds = 2;
  PromptSet prompts = builtin_prompts();
  TreePromptInputs inputs;  ///< the dialect, the node catalog and the worked example
  /// Human in the loop: shown each round's reply (the trees as the model wrote them)
  /// and findings; returns feedback for another round, or empty to accept. Unset:
  /// accept what passes.
  std::function<std::string(const std::string& reply, const std::vector<std::string>& findings)>
      review;
};

/// The conversation's rounds, tokens and time (Rounds), and what came of it.
struct LlmTrees : Rounds {
  std::vector<WrittenTree> trees;        ///< one per machine, named; set when a round passed
  std::optional<VerifyReport> verified;  ///< the verifier's report on those trees
  std::string system_prompt;
};

/// `plan` is the checked plan with its effects explicit (PlanCheck::explicit_sequence).
/// Throws TransportError kCancelled when the user cancels a call.
[[nodiscard]] LlmTrees trees_with_llm(const ActionSequence& plan, const site::Site& site,
                                      ChatClient& client, const TreeStageOptions& options);

/// The work `plan` does as the verifier counts it, in trees of `dialect`; nullopt when
/// no interleaving finishes.
[[nodiscard]] std::optional<WorkSummary> plan_work(const ActionSequence& plan,
                                                   const site::Site& site,
                                                   const std::string& dialect);

/// Why a reply's trees cannot be taken (the loader's and lifter's errors, a machine
/// with no tree or two, the wrong dialect, the verifier's errors with counter-examples,
/// work other than `expected`); empty when they pass. Sets `trees` (each named by the
/// machine it drives) and `report`.
[[nodiscard]] std::vector<std::string> judge_trees(
    const std::string& reply, bool structured, const ActionSequence& plan, const site::Site& site,
    const std::string& dialect, const std::optional<WorkSummary>& expected,
    std::vector<WrittenTree>& trees, std::optional<VerifyReport>& report);

/// The verifier's errors, each with its counter-example's events, as findings for a model.
[[nodiscard]] std::vector<std::string> verifier_findings(const VerifyReport& report);

}  // namespace tandem::planner::llm
