#pragma once
// A real HTTP server on 127.0.0.1 (cpp-httplib) that speaks the OpenAI chat
// completions and Anthropic messages paths with scripted replies, in order, and keeps
// every request it received. A reply can be held back until the test releases it (or
// the server stops), so a client timeout is tested by an event, not a sleep.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace tandem::planner::llm::testing {

struct ScriptedReply {
  int status = 200;
  std::string body;
  std::map<std::string, std::string> headers;
  bool hold = false;  ///< answer only once release() is called (or the server stops)
};

struct ReceivedRequest {
  std::string path;
  std::map<std::string, std::string> headers;
  std::string body;
};

class MockLlmServer {
 public:
  MockLlmServer() {
    const auto handle = [this](const httplib::Request& req, httplib::Response& res) {
      ScriptedReply reply;
      {
        std::unique_lock lock(mutex_);
        ReceivedRequest r{req.path, {}, req.body};
        for (const auto& [k, v] : req.headers) r.headers[k] = v;
        received_.push_back(std::move(r));
        if (script_.empty()) {
          reply = {500, R"({"error":{"message":"the mock has no scripted reply left"}})", {}};
        } else {
          reply = script_.front();
          script_.pop_front();
        }
        if (reply.hold) released_.wait(lock, [this] { return released_flag_ || stopping_; });
      }
      res.status = reply.status;
      for (const auto& [k, v] : reply.headers) res.set_header(k, v);
      res.set_content(reply.body, "application/json");
    };
    server_.Post("/v1/chat/completions", handle);
    server_.Post("/v1/messages", handle);
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    // stop() before the loop runs would be lost (the loop would then serve for ever),
    // so the server counts as started once it is listening.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!server_.is_running() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::yield();
  }
  ~MockLlmServer() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    released_.notify_all();
    server_.stop();
    thread_.join();
  }
  MockLlmServer(const MockLlmServer&) = delete;
  MockLlmServer& operator=(const MockLlmServer&) = delete;

  void push(ScriptedReply reply) {
    std::lock_guard lock(mutex_);
    script_.push_back(std::move(reply));
  }
  void release() {
    {
      std::lock_guard lock(mutex_);
      released_flag_ = true;
    }
    released_.notify_all();
  }
  [[nodiscard]] std::string base_url() const {
    return "http://127.0.0.1:" + std::to_string(port_) + "/v1";
  }
  [[nodiscard]] std::vector<ReceivedRequest> received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable released_;
  bool released_flag_ = false, stopping_ = false;
  std::deque<ScriptedReply> script_;
  std::vector<ReceivedRequest> received_;
};

/// An OpenAI chat completion whose message is `content`.
inline std::string openai_reply(const std::string& content, const std::string& finish = "stop",
                                long prompt_tokens = 100, long completion_tokens = 50) {
  return nlohmann::json{{"id", "chatcmpl-mock"},
                        {"object", "chat.completion"},
                        {"choices",
                         {{{"index", 0},
                           {"message", {{"role", "assistant"}, {"content", content}}},
                           {"finish_reason", finish}}}},
                        {"usage",
                         {{"prompt_tokens", prompt_tokens},
                          {"completion_tokens", completion_tokens},
                          {"total_tokens", prompt_tokens + completion_tokens}}}}
      .dump();
}

/// An Anthropic message: text, or (with `tool_input`) a tool_use block.
inline std::string anthropic_reply(const std::string& text,
                                   const nlohmann::json& tool_input = nullptr,
                                   const std::string& stop = "end_turn") {
  nlohmann::json content = nlohmann::json::array();
  if (!text.empty()) content.push_back({{"type", "text"}, {"text", text}});
  if (!tool_input.is_null())
    content.push_back({{"type", "tool_use"},
                       {"id", "toolu_mock"},
                       {"name", "action_sequence"},
                       {"input", tool_input}});
  return nlohmann::json{
      {"id", "msg_mock"},    {"type", "message"},
      {"role", "assistant"}, {"content", content},
      {"stop_reason", stop}, {"usage", {{"input_tokens", 120}, {"output_tokens", 60}}}}
      .dump();
}

}  // namespace tandem::planner::llm::testing
