// The client against a real HTTP server on 127.0.0.1: retries with backoff (never
// slept: the wait is injected and recorded), Retry-After honoured, timeouts and a
// refused connection, and what gives up.

#include "planner/llm/chat_client.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mock_llm_server.hpp"

namespace tandem::planner::llm {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

struct Fixture {
  testing::MockLlmServer server;
  CurlTransport transport;
  std::vector<double> waits;
  ChatSettings settings;
  Fixture() {
    settings.base_url = server.base_url();
    settings.model = "mock";
    settings.total_timeout_s = 5;
  }
  ChatClient client(RetryPolicy policy = {}) {
    return ChatClient(
        settings, transport, policy, [this](double s) { waits.push_back(s); }, 7);
  }
};

TEST(ChatClient, RateLimitWaitsForRetryAfterThenSucceeds) {
  Fixture f;
  f.server.push({429, R"({"error":{"message":"slow down"}})", {{"Retry-After", "3"}}});
  f.server.push({200, testing::openai_reply("done"), {}});
  ChatClient c = f.client();
  const ChatCall call = c.complete("sys", {{"user", "hi"}});
  EXPECT_EQ(call.reply.text, "done");
  EXPECT_EQ(call.attempts, 2);
  EXPECT_THAT(f.waits, ElementsAre(3.0));
  EXPECT_THAT(call.retries, ElementsAre(HasSubstr("HTTP 429: slow down")));
  EXPECT_EQ(f.server.received().size(), 2u);
}

TEST(ChatClient, ServerErrorsBackOffExponentiallyWithJitterAndGiveUp) {
  Fixture f;
  for (int i = 0; i < 4; ++i) f.server.push({503, R"({"error":{"message":"busy"}})", {}});
  ChatClient c = f.client();
  try {
    (void)c.complete("sys", {{"user", "hi"}});
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_THAT(e.what(), HasSubstr("HTTP 503: busy (gave up after 4 attempts)"));
  }
  ASSERT_EQ(f.waits.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {  // base 1 s, doubling, jitter in [0.5, 1]
    EXPECT_GE(f.waits[k], 0.5 * (1 << k));
    EXPECT_LE(f.waits[k], 1.0 * (1 << k));
  }
}

TEST(ChatClient, AClientErrorFailsAtOnceWithTheApisMessage) {
  Fixture f;
  f.server.push({400, R"({"error":{"message":"model 'x' not found"}})", {}});
  ChatClient c = f.client();
  EXPECT_THROW(
      {
        try {
          (void)c.complete("sys", {{"user", "hi"}});
        } catch (const ChatError& e) {
          EXPECT_STREQ(e.what(), "HTTP 400: model 'x' not found");
          throw;
        }
      },
      ChatError);
  EXPECT_TRUE(f.waits.empty());
}

TEST(ChatClient, ATimeoutIsRetriedAndTheHeldRequestDoesNotHangTheServer) {
  Fixture f;
  f.settings.total_timeout_s = 1.0;  // the held request times out; the next is quick
  f.server.push({200, testing::openai_reply("late"), {}, true});  // held until released
  f.server.push({200, testing::openai_reply("on time"), {}});
  ChatClient c = f.client();
  const ChatCall call = c.complete("sys", {{"user", "hi"}});
  f.server.release();
  EXPECT_EQ(call.reply.text, "on time");
  EXPECT_THAT(call.retries, ElementsAre(HasSubstr("timed out")));
}

TEST(ChatClient, NoServerListeningIsRetriedThenReported) {
  CurlTransport transport;
  ChatSettings s;
  {
    testing::MockLlmServer gone;  // a port that was just free
    s.base_url = gone.base_url();
  }
  std::vector<double> waits;
  RetryPolicy p;
  p.max_attempts = 2;
  ChatClient c(s, transport, p, [&](double w) { waits.push_back(w); });
  try {
    (void)c.complete("sys", {{"user", "hi"}});
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no answer"));
    EXPECT_THAT(e.what(), HasSubstr("gave up after 2 attempts"));
  }
  EXPECT_EQ(waits.size(), 1u);
}

TEST(ChatClient, CancellingAbortsTheRequest) {
  testing::MockLlmServer server;
  server.push({200, testing::openai_reply("never"), {}, true});
  std::atomic<bool> cancel{true};  // Ctrl-C already pressed
  CurlTransport transport(&cancel);
  ChatSettings s;
  s.base_url = server.base_url();
  ChatClient c(s, transport, {}, [](double) {});
  try {
    (void)c.complete("sys", {{"user", "hi"}});
    FAIL() << "no error";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), TransportError::Kind::kCancelled);
  }
  server.release();
}

TEST(ChatClient, RetryAfterAsAnHttpDateOrTooLong) {
  EXPECT_EQ(parse_retry_after("12", 0), 12.0);
  EXPECT_EQ(parse_retry_after("Thu, 01 Jan 1970 00:01:40 GMT", 40), 60.0);
  EXPECT_EQ(parse_retry_after("soon", 0), std::nullopt);
  Fixture f;
  f.server.push({429, "{}", {{"Retry-After", "3600"}}});
  ChatClient c = f.client();
  EXPECT_THROW((void)c.complete("sys", {{"user", "hi"}}), ChatError);
  EXPECT_TRUE(f.waits.empty());
}

}  // namespace
}  // namespace tandem::planner::llm
