#pragma once
// One HTTP POST, as the LLM clients need it: a JSON body out, a status, the body and
// Retry-After back. An interface so that record/replay (cassette.hpp) and tests can
// stand in for the network; CurlTransport is the real one (libcurl).

#include <atomic>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tandem::planner::llm {

struct HttpRequest {
  std::string url;
  /// Sent as given; never stored (API keys travel here).
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  double connect_timeout_s = 10;
  double total_timeout_s = 300;
};

struct HttpResponse {
  long status = 0;
  std::string body;
  std::optional<double> retry_after_s;  ///< the Retry-After header, in seconds
};

/// The request never got an HTTP answer: no connection, timed out, or cancelled.
class TransportError : public std::runtime_error {
 public:
  enum class Kind { kConnect, kTimeout, kCancelled, kOther };
  TransportError(Kind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  [[nodiscard]] Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

class HttpTransport {
 public:
  virtual ~HttpTransport() = default;
  /// Throws TransportError when there is no HTTP answer; any status is an answer.
  [[nodiscard]] virtual HttpResponse post(const HttpRequest& request) = 0;
};

/// libcurl. `cancel`, when set, is polled while a request runs (Ctrl-C sets it): the
/// request is aborted within a fraction of a second with TransportError kCancelled.
class CurlTransport final : public HttpTransport {
 public:
  explicit CurlTransport(const std::atomic<bool>* cancel = nullptr);
  [[nodiscard]] HttpResponse post(const HttpRequest& request) override;

 private:
  const std::atomic<bool>* cancel_;
};

/// Retry-After as curl hands it over: delta-seconds, or an HTTP date relative to
/// `now_epoch_s`; nullopt when unreadable.
[[nodiscard]] std::optional<double> parse_retry_after(const std::string& value, double now_epoch_s);

}  // namespace tandem::planner::llm
