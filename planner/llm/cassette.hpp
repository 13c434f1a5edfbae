#pragma once
// Record and replay of LLM calls, so that a benchmark made against a model can be
// rerun offline and compared. A cassette is one JSON file per request, named by a hash
// of the request body (model, messages, settings): the body and the reply, never the
// URL's host, a header or a key. A cassette written by hand says so ("origin": "hand")
// and every table made from it is labelled as such.

#include <filesystem>
#include <set>
#include <string>

#include "planner/llm/http_transport.hpp"

namespace tandem::planner::llm {

/// 16 hex digits (FNV-1a, 64 bit) of the request body: the cassette's file name.
[[nodiscard]] std::string request_hash(const std::string& body);

/// Passes each request to `inner` and writes DIR/<hash>.json with the reply (any
/// status: a 429 replays as a 429). Throws std::runtime_error when DIR cannot be
/// written.
class RecordingTransport final : public HttpTransport {
 public:
  RecordingTransport(HttpTransport& inner, std::filesystem::path dir);
  [[nodiscard]] HttpResponse post(const HttpRequest& request) override;

 private:
  HttpTransport& inner_;
  std::filesystem::path dir_;
};

/// Answers from DIR with no network. A request with no cassette is a TransportError
/// naming the file it looked for; a cassette that does not read is one naming it too.
class ReplayTransport final : public HttpTransport {
 public:
  explicit ReplayTransport(std::filesystem::path dir);
  [[nodiscard]] HttpResponse post(const HttpRequest& request) override;

  /// Whether any cassette replayed so far was written by hand, not recorded.
  [[nodiscard]] bool replayed_hand_written() const { return hand_written_; }
  [[nodiscard]] int replayed() const { return replayed_; }

 private:
  std::filesystem::path dir_;
  bool hand_written_ = false;
  int replayed_ = 0;
};

}  // namespace tandem::planner::llm
