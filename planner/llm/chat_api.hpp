#pragma once
// The two chat APIs tandem speaks: OpenAI chat completions (and every server that
// copies it: vLLM, Ollama, llama.cpp's server) and Anthropic messages. Builds the
// request, with structured output when a JSON schema is given, and reads the reply:
// its text (or the structured JSON), token usage, and every way it can be unusable
// (an API error with its message, cut off at the length limit, empty, not JSON).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/llm/http_transport.hpp"

namespace tandem::planner::llm {

enum class Api { kOpenAi, kAnthropic };

struct ChatSettings {
  Api api = Api::kOpenAi;
  /// Up to the version: "https://api.openai.com/v1", "http://127.0.0.1:8080/v1",
  /// "https://api.anthropic.com/v1".
  std::string base_url;
  std::string model;
  double temperature = 0;
  int max_tokens = 4096;
  /// From the environment only (OPENAI_API_KEY, ANTHROPIC_API_KEY); empty for a local
  /// server. Sent in the header the API expects, never written anywhere.
  std::string api_key;
  /// Structured output: OpenAI response_format json_schema, Anthropic a forced tool.
  std::optional<nlohmann::json> schema;
  std::string schema_name = "action_sequence";
  double connect_timeout_s = 10;
  double total_timeout_s = 300;
};

struct ChatMessage {
  std::string role;  ///< "user" or "assistant"
  std::string content;
};

/// The default base URL of each API.
[[nodiscard]] std::string default_base_url(Api api);
/// The environment variable that holds the API's key.
[[nodiscard]] const char* key_variable(Api api);

[[nodiscard]] HttpRequest build_chat_request(const ChatSettings& settings,
                                             const std::string& system,
                                             const std::vector<ChatMessage>& messages);

struct ChatReply {
  std::string text;  ///< the reply's text, or the structured output as JSON text
  bool structured = false;
  long prompt_tokens = 0, completion_tokens = 0;
};

/// Why a reply cannot be used. `retryable`: a rate limit or a server error, worth
/// another attempt after a wait.
class ChatError : public std::runtime_error {
 public:
  ChatError(const std::string& message, bool retryable)
      : std::runtime_error(message), retryable_(retryable) {}
  [[nodiscard]] bool retryable() const { return retryable_; }

 private:
  bool retryable_;
};

/// Throws ChatError: HTTP 429 and 5xx (retryable), other statuses with the API's own
/// error message, a reply cut off by max_tokens, an empty reply, malformed JSON.
[[nodiscard]] ChatReply read_chat_reply(Api api, const HttpResponse& response);

}  // namespace tandem::planner::llm
