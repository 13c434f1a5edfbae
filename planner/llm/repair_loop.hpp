#pragma once
// The rounds of a conversation with a model that both stages share: ask, judge the
// reply, let a person review it, and send what was wrong back for another round, up to
// a bound. Every round is kept with its tokens and wall time.

#include <functional>
#include <string>
#include <vector>

#include "planner/llm/chat_client.hpp"

namespace tandem::planner::llm {

struct LlmRound {
  std::string reply;
  std::vector<std::string> findings;  ///< why the round's answer was not taken
  std::string feedback;               ///< a person's words sent after it, if any
  long prompt_tokens = 0, completion_tokens = 0;
  double seconds = 0;
  int attempts = 0;
};

struct RoundHooks {
  /// Why a reply cannot be taken; empty when it passes. `structured`: the reply is
  /// JSON in the client's schema.
  std::function<std::vector<std::string>(const std::string& reply, bool structured)> judge;
  /// A person's feedback on the round just judged (its reply and findings), or empty to
  /// accept; unset: accept what passes.
  std::function<std::string(const std::string& reply, const std::vector<std::string>& findings)>
      review;
  /// The message that sends `why` back to the model.
  std::function<std::string(const std::string& why)> repair;
};

struct Rounds {
  std::vector<LlmRound> rounds;
  bool passed = false;  ///< the last round passed and was accepted
  std::string error;    ///< why none did
  long prompt_tokens = 0, completion_tokens = 0;
  double seconds = 0;
};

/// Up to 1 + `repair_rounds` calls. Throws TransportError kCancelled when the user
/// cancels; an API error ends the rounds with its message. `what` names the answer in
/// the error ("plan", "trees").
[[nodiscard]] Rounds run_rounds(ChatClient& client, const std::string& system,
                                const std::string& user, int repair_rounds, const RoundHooks& hooks,
                                const std::string& what);

}  // namespace tandem::planner::llm
