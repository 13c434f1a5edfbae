// Record against a real server, replay with none; keys never reach a cassette.

#include "planner/llm/cassette.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/file_io.hpp"
#include "mock_llm_server.hpp"
#include "planner/llm/chat_client.hpp"

namespace tandem::planner::llm {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tandem_cassette_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(Cassette, RecordedRepliesReplayWithNoServerAndHoldNoKey) {
  const auto dir = fresh_dir("record");
  ChatSettings s;
  s.model = "mock";
  s.api_key = "sk-never-stored";
  std::string first;
  {
    testing::MockLlmServer server;
    server.push({200, testing::openai_reply("the plan"), {}});
    s.base_url = server.base_url();
    CurlTransport curl;
    RecordingTransport recorder(curl, dir);
    ChatClient c(s, recorder, {}, [](double) {});
    first = c.complete("sys", {{"user", "hi"}}).reply.text;
    EXPECT_EQ(server.received().at(0).headers.at("Authorization"), "Bearer sk-never-stored");
  }
  ASSERT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string text = *common::read_text_file(e.path());
    EXPECT_THAT(text, Not(HasSubstr("sk-never-stored")));
    EXPECT_THAT(text, Not(HasSubstr("127.0.0.1")));
    EXPECT_THAT(text, HasSubstr("\"origin\": \"recorded\""));
  }
  ReplayTransport replay(dir);
  ChatClient c(s, replay, {}, [](double) {});
  EXPECT_EQ(c.complete("sys", {{"user", "hi"}}).reply.text, first);
  EXPECT_EQ(replay.replayed(), 1);
  EXPECT_FALSE(replay.replayed_hand_written());
  // Another request has no cassette: the error names the file it looked for.
  try {
    (void)c.complete("sys", {{"user", "something else"}});
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no recorded reply for this request"));
    EXPECT_THAT(e.what(), HasSubstr(dir.string()));
  }
  std::filesystem::remove_all(dir);
}

TEST(Cassette, AHandWrittenCassetteSaysSoAndABrokenOneIsNamed) {
  const auto dir = fresh_dir("hand");
  std::filesystem::create_directories(dir);
  const HttpRequest request{"http://x/v1/chat/completions", {}, R"({"model":"m"})"};
  const auto file = dir / (request_hash(request.body) + ".json");
  ASSERT_TRUE(common::write_file_atomically(
      file, nlohmann::json{{"origin", "hand"}, {"status", 200}, {"body", "{}"}}.dump()));
  ReplayTransport replay(dir);
  EXPECT_EQ(replay.post(request).status, 200);
  EXPECT_TRUE(replay.replayed_hand_written());
  ASSERT_TRUE(common::write_file_atomically(file, "{\"status\": \"ok\"}"));
  try {
    (void)replay.post(request);
    FAIL() << "no error";
  } catch (const TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string() + ": not a cassette"));
  }
  std::filesystem::remove_all(dir);
}

TEST(Cassette, TheHashIsStableAndSeesEveryByte) {
  EXPECT_EQ(request_hash(""), "cbf29ce484222325");  // FNV-1a 64 offset basis
  EXPECT_NE(request_hash("{\"a\":1}"), request_hash("{\"a\":2}"));
  EXPECT_EQ(request_hash("x").size(), 16u);
}

}  // namespace
}  // namespace tandem::planner::llm
