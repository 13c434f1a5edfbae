#include "apps/model_connection.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <ostream>
#include <stdexcept>

#include "planner/llm/cassette.hpp"

namespace tandem::apps {
namespace {

namespace llm = planner::llm;

std::atomic<bool> g_cancel{false};
extern "C" void on_interrupt(int) { g_cancel.store(true); }

// "https://user:secret@host/v1" -> "https://host/v1": nothing secret is stored.
std::string without_userinfo(const std::string& url) {
  const std::size_t scheme = url.find("://");
  const std::size_t start = scheme == std::string::npos ? 0 : scheme + 3;
  const std::size_t at = url.find('@', start);
  const std::size_t slash = url.find('/', start);
  if (at == std::string::npos || (slash != std::string::npos && at > slash)) return url;
  return url.substr(0, start) + url.substr(at + 1);
}

// While alive, Ctrl-C cancels the model's request in flight (TransportError
// kCancelled) instead of ending the program.
class InterruptGuard {
 public:
  InterruptGuard() : previous_(std::signal(SIGINT, on_interrupt)) { g_cancel.store(false); }
  ~InterruptGuard() { std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int);
};

}  // namespace

ModelConnection::ModelConnection(const Stage1Options& o, const std::string& api,
                                 std::optional<nlohmann::json> schema,
                                 const std::string& schema_name)
    : api_(api), replay_dir_(o.replay) {
  llm::ChatSettings s;
  s.api = api == "anthropic" ? llm::Api::kAnthropic : llm::Api::kOpenAi;
  s.base_url = o.base_url.empty() ? llm::default_base_url(s.api) : o.base_url;
  s.model = o.model;
  s.temperature = o.temperature;
  s.max_tokens = o.max_tokens;
  s.total_timeout_s = o.timeout_s;
  s.schema = std::move(schema);
  s.schema_name = schema_name;
  if (const char* key = std::getenv(llm::key_variable(s.api))) s.api_key = key;
  network_ = std::make_unique<llm::CurlTransport>(&g_cancel);
  if (!o.replay.empty()) {
    auto r = std::make_unique<llm::ReplayTransport>(o.replay);
    replay_ = r.get();
    cassette_ = std::move(r);
  } else if (!o.record.empty()) {
    cassette_ = std::make_unique<llm::RecordingTransport>(*network_, o.record);
  }
  client_ = std::make_unique<llm::ChatClient>(std::move(s), cassette_ ? *cassette_ : *network_);
}

ModelConnection::~ModelConnection() = default;

nlohmann::json ModelConnection::describe() const {
  const llm::ChatSettings& s = client_->settings();
  nlohmann::json j = {{"api", api_},
                      {"base_url", without_userinfo(s.base_url)},
                      {"model", s.model},
                      {"temperature", s.temperature},
                      {"structured", s.schema.has_value()}};
  if (replay_ != nullptr) {
    j["replayed_from"] = replay_dir_;
    j["replayed_hand_written"] = replay_->replayed_hand_written();
  }
  return j;
}

nlohmann::json conversation_json(const ModelConnection& connection, const llm::Rounds& r,
                                 const std::string& system_prompt) {
  nlohmann::json rounds = nlohmann::json::array();
  for (const llm::LlmRound& round : r.rounds) {
    rounds.push_back({{"reply", round.reply},
                      {"findings", round.findings},
                      {"feedback", round.feedback},
                      {"prompt_tokens", round.prompt_tokens},
                      {"completion_tokens", round.completion_tokens},
                      {"seconds", round.seconds},
                      {"attempts", round.attempts}});
  }
  nlohmann::json j = connection.describe();
  j.update({{"system_prompt", system_prompt},
            {"rounds", rounds},
            {"prompt_tokens", r.prompt_tokens},
            {"completion_tokens", r.completion_tokens},
            {"seconds", r.seconds},
            {"error", r.error}});
  return j;
}

void print_rounds(std::ostream& out, const llm::Rounds& r) {
  for (std::size_t k = 0; k < r.rounds.size(); ++k) {
    const llm::LlmRound& round = r.rounds[k];
    out << "round " << k + 1 << ": " << round.prompt_tokens << " + " << round.completion_tokens
        << " tokens, " << round.seconds << " s" << (round.attempts > 1 ? ", retried" : "")
        << (round.findings.empty() ? ", passed"
                                   : ", " + std::to_string(round.findings.size()) + " findings")
        << "\n";
    for (const std::string& f : round.findings) out << "  " << f << "\n";
  }
  if (!r.error.empty()) out << "error: " << r.error << "\n";
}

std::string ask_person(std::ostream& out) {
  out << "Type feedback for the model, or press Enter to accept: " << std::flush;
  std::string answer;
  if (!std::getline(std::cin, answer)) answer.clear();
  return answer;
}

bool ask_cancellably(std::ostream& out, std::string& error, const std::function<void()>& ask) {
  InterruptGuard guard;
  try {
    ask();
    return true;
  } catch (const llm::TransportError&) {
    error = "cancelled: the request to the model was aborted (Ctrl-C)";
    out << error << "\n";
    return false;
  }
}

}  // namespace tandem::apps
