#include "planner/llm/chat_api.hpp"

#include <cctype>

namespace tandem::planner::llm {
namespace {

using nlohmann::json;

std::string trim_slash(std::string s) {
  while (!s.empty() && s.back() == '/') s.pop_back();
  return s;
}

// The API's own words for an error reply, else the start of the body.
std::string api_message(const std::string& body) {
  const json j = json::parse(body, nullptr, false);
  if (j.is_object() && j.contains("error")) {
    const json& e = j["error"];
    if (e.is_object() && e.contains("message") && e["message"].is_string())
      return e["message"].get<std::string>();
    if (e.is_string()) return e.get<std::string>();
  }
  std::string start = body.substr(0, 200);
  for (char& c : start) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return start.empty() ? "(empty body)" : start;
}

long token_count(const json& usage, const char* name) {
  return usage.is_object() && usage.contains(name) && usage[name].is_number_integer()
             ? usage[name].get<long>()
             : 0;
}

ChatReply read_openai(const json& j) {
  ChatReply out;
  if (!j.contains("choices") || !j["choices"].is_array() || j["choices"].empty())
    throw ChatError("the reply has no choices", false);
  const json& choice = j["choices"][0];
  const json message = choice.value("message", json::object());
  if (message.contains("refusal") && message["refusal"].is_string())
    throw ChatError("the model refused: " + message["refusal"].get<std::string>(), false);
  if (choice.value("finish_reason", json()) == "length")
    throw ChatError("the reply was cut off at the token limit (raise --max-tokens)", false);
  if (message.contains("content") && message["content"].is_string())
    out.text = message["content"].get<std::string>();
  const json usage = j.value("usage", json::object());
  out.prompt_tokens = token_count(usage, "prompt_tokens");
  out.completion_tokens = token_count(usage, "completion_tokens");
  return out;
}

ChatReply read_anthropic(const json& j) {
  ChatReply out;
  if (j.value("stop_reason", json()) == "max_tokens")
    throw ChatError("the reply was cut off at the token limit (raise --max-tokens)", false);
  if (!j.contains("content") || !j["content"].is_array())
    throw ChatError("the reply has no content", false);
  for (const json& block : j["content"]) {
    if (!block.is_object()) continue;
    const std::string type = block.value("type", "");
    if (type == "tool_use" && block.contains("input")) {
      out.text = block["input"].dump();
      out.structured = true;
      break;
    }
    if (type == "text" && block.contains("text") && block["text"].is_string())
      out.text += block["text"].get<std::string>();
  }
  const json usage = j.value("usage", json::object());
  out.prompt_tokens = token_count(usage, "input_tokens");
  out.completion_tokens = token_count(usage, "output_tokens");
  return out;
}

}  // namespace

std::string default_base_url(Api api) {
  return api == Api::kAnthropic ? "https://api.anthropic.com/v1" : "https://api.openai.com/v1";
}

const char* key_variable(Api api) {
  return api == Api::kAnthropic ? "ANTHROPIC_API_KEY" : "OPENAI_API_KEY";
}

HttpRequest build_chat_request(const ChatSettings& s, const std::string& system,
                               const std::vector<ChatMessage>& messages) {
  HttpRequest r;
  r.connect_timeout_s = s.connect_timeout_s;
  r.total_timeout_s = s.total_timeout_s;
  r.headers.emplace_back("Content-Type", "application/json");
  json body = {{"model", s.model}, {"temperature", s.temperature}};
  json list = json::array();
  if (s.api == Api::kOpenAi) {
    r.url = trim_slash(s.base_url) + "/chat/completions";
    if (!s.api_key.empty()) r.headers.emplace_back("Authorization", "Bearer " + s.api_key);
    list.push_back({{"role", "system"}, {"content", system}});
    for (const ChatMessage& m : messages)
      list.push_back({{"role", m.role}, {"content", m.content}});
    body["messages"] = list;
    // OpenAI's own reasoning models take only max_completion_tokens; the servers that
    // copy the API (vLLM, Ollama, llama.cpp) read max_tokens.
    const bool openai = s.base_url.find("api.openai.com") != std::string::npos;
    body[openai ? "max_completion_tokens" : "max_tokens"] = s.max_tokens;
    if (s.schema) {
      body["response_format"] = {
          {"type", "json_schema"},
          {"json_schema", {{"name", s.schema_name}, {"schema", *s.schema}, {"strict", true}}}};
    }
  } else {
    r.url = trim_slash(s.base_url) + "/messages";
    if (!s.api_key.empty()) r.headers.emplace_back("x-api-key", s.api_key);
    r.headers.emplace_back("anthropic-version", "2023-06-01");
    body["system"] = system;
    for (const ChatMessage& m : messages)
      list.push_back({{"role", m.role}, {"content", m.content}});
    body["messages"] = list;
    body["max_tokens"] = s.max_tokens;
    if (s.schema) {
      body["tools"] = json::array({{{"name", s.schema_name},
                                    {"description", "Write the plan in this structure."},
                                    {"input_schema", *s.schema}}});
      body["tool_choice"] = {{"type", "tool"}, {"name", s.schema_name}};
    }
  }
  r.body = body.dump();
  return r;
}

ChatReply read_chat_reply(Api api, const HttpResponse& response) {
  const long st = response.status;
  if (st == 429 || st >= 500) {
    throw ChatError("HTTP " + std::to_string(st) + ": " + api_message(response.body), true);
  }
  if (st < 200 || st >= 300)
    throw ChatError("HTTP " + std::to_string(st) + ": " + api_message(response.body), false);
  const json j = json::parse(response.body, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw ChatError("the reply is not JSON: " + api_message(response.body), false);
  ChatReply out = api == Api::kAnthropic ? read_anthropic(j) : read_openai(j);
  bool blank = true;
  for (char c : out.text) blank = blank && std::isspace(static_cast<unsigned char>(c));
  if (blank) throw ChatError("the reply is empty", false);
  return out;
}

}  // namespace tandem::planner::llm
