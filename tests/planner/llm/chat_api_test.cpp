// The two APIs' requests as the servers expect them, and every kind of reply read.

#include "planner/llm/chat_api.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mock_llm_server.hpp"

namespace tandem::planner::llm {
namespace {

using nlohmann::json;
using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::Pair;

ChatSettings settings(Api api) {
  ChatSettings s;
  s.api = api;
  s.base_url = "http://127.0.0.1:1/v1/";
  s.model = "m";
  s.api_key = "sk-secret";
  s.max_tokens = 777;
  return s;
}

TEST(ChatApi, OpenAiRequestCarriesTheKeyAsBearerAndTheSchemaAsResponseFormat) {
  ChatSettings s = settings(Api::kOpenAi);
  s.schema = json{{"type", "object"}};
  const HttpRequest r = build_chat_request(s, "sys", {{"user", "hi"}});
  EXPECT_EQ(r.url, "http://127.0.0.1:1/v1/chat/completions");
  EXPECT_THAT(r.headers, Contains(Pair("Authorization", "Bearer sk-secret")));
  const json body = json::parse(r.body);
  EXPECT_EQ(body["messages"][0], (json{{"role", "system"}, {"content", "sys"}}));
  EXPECT_EQ(body["messages"][1], (json{{"role", "user"}, {"content", "hi"}}));
  EXPECT_EQ(body["max_tokens"], 777);  // not api.openai.com: the servers' field
  EXPECT_EQ(body["response_format"]["type"], "json_schema");
  EXPECT_EQ(body["response_format"]["json_schema"]["schema"], s.schema);
  // The key travels only in the header.
  EXPECT_THAT(r.body, Not(HasSubstr("sk-secret")));
  s.base_url = "https://api.openai.com/v1";
  EXPECT_EQ(json::parse(build_chat_request(s, "", {}).body)["max_completion_tokens"], 777);
}

TEST(ChatApi, AnthropicRequestHasItsHeadersSystemAndAForcedTool) {
  ChatSettings s = settings(Api::kAnthropic);
  s.schema = json{{"type", "object"}};
  const HttpRequest r = build_chat_request(s, "sys", {{"user", "hi"}});
  EXPECT_EQ(r.url, "http://127.0.0.1:1/v1/messages");
  EXPECT_THAT(r.headers, Contains(Pair("x-api-key", "sk-secret")));
  EXPECT_THAT(r.headers, Contains(Pair("anthropic-version", "2023-06-01")));
  const json body = json::parse(r.body);
  EXPECT_EQ(body["system"], "sys");
  EXPECT_EQ(body["messages"].size(), 1u);
  EXPECT_EQ(body["tools"][0]["input_schema"], s.schema);
  EXPECT_EQ(body["tool_choice"]["name"], "action_sequence");
  EXPECT_THAT(r.body, Not(HasSubstr("sk-secret")));
}

TEST(ChatApi, ALocalServerGetsNoKeyHeader) {
  ChatSettings s = settings(Api::kOpenAi);
  s.api_key.clear();
  for (const auto& [name, value] : build_chat_request(s, "", {}).headers)
    EXPECT_NE(name, "Authorization");
}

TEST(ChatApi, ReadsTextStructuredOutputAndUsage) {
  const ChatReply o =
      read_chat_reply(Api::kOpenAi, {200, testing::openai_reply("plan", "stop", 11, 22), {}});
  EXPECT_EQ(o.text, "plan");
  EXPECT_EQ(o.prompt_tokens, 11);
  EXPECT_EQ(o.completion_tokens, 22);
  const ChatReply a = read_chat_reply(
      Api::kAnthropic,
      {200, testing::anthropic_reply("thinking...", json{{"steps", json::array()}}), {}});
  EXPECT_TRUE(a.structured);
  EXPECT_EQ(json::parse(a.text), (json{{"steps", json::array()}}));
  EXPECT_EQ(a.prompt_tokens, 120);
  EXPECT_EQ(a.completion_tokens, 60);
}

TEST(ChatApi, EveryUnusableReplyIsAnErrorThatSaysWhy) {
  const auto why = [](Api api, long status,
                      const std::string& body) -> std::pair<std::string, bool> {
    try {
      (void)read_chat_reply(api, {status, body, {}});
    } catch (const ChatError& e) {
      return {e.what(), e.retryable()};
    }
    return {"no error", false};
  };
  EXPECT_EQ(why(Api::kOpenAi, 429, R"({"error":{"message":"Rate limit reached"}})"),
            std::make_pair(std::string("HTTP 429: Rate limit reached"), true));
  EXPECT_EQ(why(Api::kAnthropic, 529,
                R"({"type":"error","error":{"type":"overloaded_error","message":"Overloaded"}})"),
            std::make_pair(std::string("HTTP 529: Overloaded"), true));
  EXPECT_EQ(why(Api::kOpenAi, 401, R"({"error":{"message":"Incorrect API key provided"}})"),
            std::make_pair(std::string("HTTP 401: Incorrect API key provided"), false));
  EXPECT_THAT(why(Api::kOpenAi, 200, testing::openai_reply("1. move(", "length")).first,
              HasSubstr("cut off at the token limit"));
  EXPECT_THAT(
      why(Api::kAnthropic, 200, testing::anthropic_reply("1. move(", nullptr, "max_tokens")).first,
      HasSubstr("cut off at the token limit"));
  EXPECT_THAT(why(Api::kOpenAi, 200, testing::openai_reply("  \n")).first, HasSubstr("empty"));
  EXPECT_THAT(why(Api::kOpenAi, 200, "{\"choices\": [").first, HasSubstr("not JSON"));
  EXPECT_THAT(why(Api::kOpenAi, 200, "<html>502 Bad Gateway</html>").first,
              HasSubstr("not JSON: <html>502 Bad Gateway</html>"));
  EXPECT_THAT(why(Api::kOpenAi, 200, R"({"choices": []})").first, HasSubstr("no choices"));
}

}  // namespace
}  // namespace tandem::planner::llm
