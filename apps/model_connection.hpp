#pragma once
// A connection to the model the command line names, shared by stage 1 and stage 2:
// the settings (API, base URL, model, temperature, limits, the key from the
// environment), the transport (the network, a cassette being recorded, or one
// replayed) and Ctrl-C, which cancels a request instead of killing the program
// mid-write.

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/stage1.hpp"
#include "planner/llm/chat_client.hpp"
#include "planner/llm/repair_loop.hpp"

namespace tandem::planner::llm {
class ReplayTransport;
}

namespace tandem::apps {

class ModelConnection {
 public:
  /// `api` is "openai" or "anthropic"; `schema` the structured output to ask for, and
  /// `schema_name` its name (an Anthropic tool's). Throws std::runtime_error (a usage
  /// error) for a cassette directory it cannot use.
  ModelConnection(const Stage1Options& o, const std::string& api,
                  std::optional<nlohmann::json> schema,
                  const std::string& schema_name = "action_sequence");
  ~ModelConnection();
  ModelConnection(const ModelConnection&) = delete;
  ModelConnection& operator=(const ModelConnection&) = delete;

  [[nodiscard]] planner::llm::ChatClient& client() { return *client_; }
  /// For plan.json: the API, the base URL without user info, the model and its
  /// settings, and the cassette replayed (and whether it was written by hand). No key.
  [[nodiscard]] nlohmann::json describe() const;

 private:
  std::string api_;
  std::string replay_dir_;
  std::unique_ptr<planner::llm::HttpTransport> network_;
  std::unique_ptr<planner::llm::HttpTransport> cassette_;
  planner::llm::ReplayTransport* replay_ = nullptr;
  std::unique_ptr<planner::llm::ChatClient> client_;
};

/// A conversation for plan.json: the connection (describe()), the system prompt, every
/// round (reply, findings, feedback, tokens, time), the totals and the error. No key.
[[nodiscard]] nlohmann::json conversation_json(const ModelConnection& connection,
                                               const planner::llm::Rounds& rounds,
                                               const std::string& system_prompt);

/// Prints one line per round (tokens, time, retried, passed or its findings), then the
/// error if there is one.
void print_rounds(std::ostream& out, const planner::llm::Rounds& rounds);

/// Asks the person at the terminal for feedback on a round: a line typed, or empty
/// (Enter, or the end of input) to accept.
[[nodiscard]] std::string ask_person(std::ostream& out);

/// Runs `ask` with Ctrl-C cancelling the request in flight; false when it was cancelled
/// (the reason printed and put in `error`).
[[nodiscard]] bool ask_cancellably(std::ostream& out, std::string& error,
                                   const std::function<void()>& ask);

}  // namespace tandem::apps
