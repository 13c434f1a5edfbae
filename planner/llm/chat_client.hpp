#pragma once
// A chat call with the retries a hosted API needs: rate limits (429, honouring
// Retry-After) and server errors (5xx) or a lost connection are tried again after an
// exponential backoff with jitter; anything else fails at once with its reason. The
// wait is injected so that tests run without sleeping, and the jitter is seeded.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "planner/llm/chat_api.hpp"

namespace tandem::planner::llm {

struct RetryPolicy {
  int max_attempts = 4;
  double base_delay_s = 1.0;  ///< the first wait; doubles each time
  double max_delay_s = 30.0;
  double max_retry_after_s = 120.0;  ///< a longer Retry-After fails instead of waiting
};

/// One completed call: the reply, its wall time and how many attempts it took.
struct ChatCall {
  ChatReply reply;
  double seconds = 0;
  int attempts = 0;
  std::vector<std::string> retries;  ///< why each earlier attempt was retried
};

class ChatClient {
 public:
  using Sleep = std::function<void(double seconds)>;

  /// `transport` must outlive the client. `sleep` defaults to sleeping the thread.
  ChatClient(ChatSettings settings, HttpTransport& transport, RetryPolicy policy = {},
             Sleep sleep = {}, std::uint64_t seed = 1);

  /// Throws ChatError (the last attempt's reason when retries ran out) or
  /// TransportError kCancelled.
  [[nodiscard]] ChatCall complete(const std::string& system,
                                  const std::vector<ChatMessage>& messages);

  [[nodiscard]] const ChatSettings& settings() const { return settings_; }

 private:
  double backoff(int attempt);

  ChatSettings settings_;
  HttpTransport& transport_;
  RetryPolicy policy_;
  Sleep sleep_;
  std::mt19937_64 random_;
};

}  // namespace tandem::planner::llm
