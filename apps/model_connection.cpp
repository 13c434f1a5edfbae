#include "apps/model_connection.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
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

}  // namespace

InterruptGuard::InterruptGuard() {
  g_cancel.store(false);
  previous_ = std::signal(SIGINT, on_interrupt);
}

InterruptGuard::~InterruptGuard() { std::signal(SIGINT, previous_ ? previous_ : SIG_DFL); }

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

nlohmann::json rounds_json(const std::vector<llm::LlmRound>& rounds) {
  nlohmann::json out = nlohmann::json::array();
  for (const llm::LlmRound& r : rounds) {
    out.push_back({{"reply", r.reply},
                   {"findings", r.findings},
                   {"feedback", r.feedback},
                   {"prompt_tokens", r.prompt_tokens},
                   {"completion_tokens", r.completion_tokens},
                   {"seconds", r.seconds},
                   {"attempts", r.attempts}});
  }
  return out;
}

void print_rounds(std::ostream& out, const std::vector<llm::LlmRound>& rounds) {
  for (std::size_t k = 0; k < rounds.size(); ++k) {
    const llm::LlmRound& r = rounds[k];
    out << "round " << k + 1 << ": " << r.prompt_tokens << " + " << r.completion_tokens
        << " tokens, " << r.seconds << " s" << (r.attempts > 1 ? ", retried" : "")
        << (r.findings.empty() ? ", passed"
                               : ", " + std::to_string(r.findings.size()) + " findings")
        << "\n";
    for (const std::string& f : r.findings) out << "  " << f << "\n";
  }
}

}  // namespace tandem::apps
