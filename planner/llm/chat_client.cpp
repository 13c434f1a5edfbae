#include "planner/llm/chat_client.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace tandem::planner::llm {

ChatClient::ChatClient(ChatSettings settings, HttpTransport& transport, RetryPolicy policy,
                       Sleep sleep, std::uint64_t seed)
    : settings_(std::move(settings)),
      transport_(transport),
      policy_(policy),
      sleep_(std::move(sleep)),
      random_(seed) {
  if (!sleep_) {
    sleep_ = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  }
}

double ChatClient::backoff(int attempt) {
  const double full = std::min(policy_.max_delay_s, policy_.base_delay_s * std::pow(2.0, attempt));
  std::uniform_real_distribution<double> jitter(0.5, 1.0);
  return full * jitter(random_);
}

ChatCall ChatClient::complete(const std::string& system, const std::vector<ChatMessage>& messages) {
  const HttpRequest request = build_chat_request(settings_, system, messages);
  ChatCall call;
  const auto start = std::chrono::steady_clock::now();
  for (int attempt = 0;; ++attempt) {
    call.attempts = attempt + 1;
    std::string why;
    double wait = 0;
    try {
      const HttpResponse response = transport_.post(request);
      try {
        call.reply = read_chat_reply(settings_.api, response);
        call.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return call;
      } catch (const ChatError& e) {
        if (!e.retryable()) throw;
        why = e.what();
        wait = response.retry_after_s ? *response.retry_after_s : backoff(attempt);
        if (response.retry_after_s && *response.retry_after_s > policy_.max_retry_after_s) {
          throw ChatError(why + " (Retry-After " + std::to_string(*response.retry_after_s) +
                              " s is longer than tandem waits)",
                          false);
        }
      }
    } catch (const TransportError& e) {
      if (e.kind() == TransportError::Kind::kCancelled) throw;
      if (e.kind() == TransportError::Kind::kOther)
        throw ChatError(std::string("request to ") + request.url + " failed: " + e.what(), false);
      why =
          std::string(e.kind() == TransportError::Kind::kTimeout ? "timed out: " : "no answer: ") +
          e.what();
      wait = backoff(attempt);
    }
    if (attempt + 1 >= policy_.max_attempts) {
      throw ChatError(why + " (gave up after " + std::to_string(attempt + 1) + " attempts)", false);
    }
    call.retries.push_back(why);
    sleep_(wait);
  }
}

}  // namespace tandem::planner::llm
