#pragma once
// Stage 1 with a language model: the prompt from the site, the model's reply read as
// an Action Sequence (or, with --flags derive, as a task that planner/sync
// coordinates), then checked and verified. What is wrong goes back to the model as
// feedback, with the verifier's counter-examples, for up to `repair_rounds` more
// rounds. Every round is kept, and the plan is returned only when it passes: a reply
// that never does is an error with every round's findings, never a plan.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/llm/chat_client.hpp"
#include "planner/llm/prompt.hpp"
#include "planner/llm/repair_loop.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner::llm {

/// The structured-output schema for the mode: the sequence's, or (kDerive) the task's.
/// A client whose settings carry it gets JSON replies; one without, text.
[[nodiscard]] nlohmann::json schema_for(FlagMode mode);

struct LlmOptions {
  FlagMode flags = FlagMode::kLlm;
  int repair_rounds = 2;
  PromptSet prompts = builtin_prompts();
  /// Human in the loop: shown each round's plan (its text, and in derive mode what was
  /// understood of it) and findings; returns feedback for another round, or empty to
  /// accept. Unset: accept what passes.
  std::function<std::string(const std::string& plan, const std::vector<std::string>& findings)>
      review;
};

/// The conversation's rounds, tokens and time (Rounds), and what came of it.
struct LlmPlan : Rounds {
  std::optional<ActionSequence> sequence;  ///< set when a round's plan passed
  std::string sequence_text;               ///< the text it was read from
  /// What was understood, one line per machine (planner/sync/restate.hpp): set in
  /// derive mode, where the model's task is known; a model's own flags state no task.
  std::vector<std::string> restatement;
  std::string system_prompt;
};

/// Asks for structured output when the client's settings carry a schema (schema_for).
/// Throws TransportError kCancelled when the user cancels a call; every other failure
/// is the plan's error.
[[nodiscard]] LlmPlan plan_with_llm(const std::string& instruction, const site::Site& site,
                                    ChatClient& client, const LlmOptions& options);

/// Why a reply's plan cannot be taken: the reader's, the checker's and the verifier's
/// errors (with counter-examples); empty when it passes. Sets `sequence` and `text`,
/// and in derive mode `restatement` (when given) to what the task states.
[[nodiscard]] std::vector<std::string> judge_reply(const std::string& reply, bool structured,
                                                   FlagMode mode, const site::Site& site,
                                                   std::optional<ActionSequence>& sequence,
                                                   std::string& text,
                                                   std::vector<std::string>* restatement = nullptr);

}  // namespace tandem::planner::llm
