#include "planner/llm/http_transport.hpp"

#include <curl/curl.h>

#include <cctype>
#include <chrono>
#include <memory>
#include <mutex>

namespace tandem::planner::llm {
namespace {

struct CurlDeleter {
  void operator()(CURL* c) const { curl_easy_cleanup(c); }
};
struct SlistDeleter {
  void operator()(curl_slist* l) const { curl_slist_free_all(l); }
};

struct Received {
  std::string body;
  std::string retry_after;
  const std::atomic<bool>* cancel = nullptr;
};

std::size_t on_body(char* data, std::size_t size, std::size_t n, void* user) {
  static_cast<Received*>(user)->body.append(data, size * n);
  return size * n;
}

std::size_t on_header(char* data, std::size_t size, std::size_t n, void* user) {
  const std::string line(data, size * n);
  const std::string name = "retry-after:";
  if (line.size() > name.size()) {
    bool match = true;
    for (std::size_t i = 0; i < name.size() && match; ++i)
      match = std::tolower(static_cast<unsigned char>(line[i])) == name[i];
    if (match) {
      std::string v = line.substr(name.size());
      const auto first = v.find_first_not_of(" \t");
      const auto last = v.find_last_not_of(" \t\r\n");
      static_cast<Received*>(user)->retry_after =
          first == std::string::npos ? "" : v.substr(first, last - first + 1);
    }
  }
  return size * n;
}

int on_progress(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
  const auto* r = static_cast<Received*>(user);
  return r->cancel != nullptr && r->cancel->load() ? 1 : 0;  // non-zero aborts
}

void global_init() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

}  // namespace

std::optional<double> parse_retry_after(const std::string& value, double now_epoch_s) {
  if (value.empty()) return std::nullopt;
  if (std::isdigit(static_cast<unsigned char>(value[0]))) {
    std::size_t used = 0;
    try {
      const double s = std::stod(value, &used);
      if (used == value.size() && s >= 0) return s;
    } catch (const std::exception&) {
    }
    return std::nullopt;
  }
  const time_t at = curl_getdate(value.c_str(), nullptr);
  if (at < 0) return std::nullopt;
  const double wait = static_cast<double>(at) - now_epoch_s;
  return wait > 0 ? wait : 0.0;
}

CurlTransport::CurlTransport(const std::atomic<bool>* cancel) : cancel_(cancel) { global_init(); }

HttpResponse CurlTransport::post(const HttpRequest& request) {
  std::unique_ptr<CURL, CurlDeleter> curl(curl_easy_init());
  if (!curl) throw TransportError(TransportError::Kind::kOther, "cannot start libcurl");
  curl_slist* list = nullptr;
  for (const auto& [name, value] : request.headers) {
    const std::string line = name + ": " + value;
    curl_slist* grown = curl_slist_append(list, line.c_str());
    if (grown == nullptr) {
      curl_slist_free_all(list);
      throw TransportError(TransportError::Kind::kOther, "out of memory");
    }
    list = grown;
  }
  const std::unique_ptr<curl_slist, SlistDeleter> headers(list);
  Received received;
  received.cancel = cancel_;
  char error[CURL_ERROR_SIZE] = "";
  CURL* c = curl.get();
  curl_easy_setopt(c, CURLOPT_URL, request.url.c_str());
  curl_easy_setopt(c, CURLOPT_POST, 1L);
  curl_easy_setopt(c, CURLOPT_POSTFIELDS, request.body.data());
  curl_easy_setopt(c, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(request.body.size()));
  curl_easy_setopt(c, CURLOPT_HTTPHEADER, headers.get());
  curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, on_body);
  curl_easy_setopt(c, CURLOPT_WRITEDATA, &received);
  curl_easy_setopt(c, CURLOPT_HEADERFUNCTION, on_header);
  curl_easy_setopt(c, CURLOPT_HEADERDATA, &received);
  curl_easy_setopt(c, CURLOPT_XFERINFOFUNCTION, on_progress);
  curl_easy_setopt(c, CURLOPT_XFERINFODATA, &received);
  curl_easy_setopt(c, CURLOPT_NOPROGRESS, 0L);
  curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(c, CURLOPT_ERRORBUFFER, error);
  curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT_MS,
                   static_cast<long>(request.connect_timeout_s * 1000));
  curl_easy_setopt(c, CURLOPT_TIMEOUT_MS, static_cast<long>(request.total_timeout_s * 1000));
  const CURLcode rc = curl_easy_perform(c);
  if (rc != CURLE_OK) {
    const std::string why = error[0] != '\0' ? error : curl_easy_strerror(rc);
    switch (rc) {
      case CURLE_ABORTED_BY_CALLBACK:
        throw TransportError(TransportError::Kind::kCancelled, "cancelled");
      case CURLE_OPERATION_TIMEDOUT:
        throw TransportError(TransportError::Kind::kTimeout, why);
      case CURLE_COULDNT_CONNECT:
      case CURLE_COULDNT_RESOLVE_HOST:
      case CURLE_COULDNT_RESOLVE_PROXY:
        throw TransportError(TransportError::Kind::kConnect, why);
      default:
        throw TransportError(TransportError::Kind::kOther, why);
    }
  }
  HttpResponse out;
  curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &out.status);
  out.body = std::move(received.body);
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  out.retry_after_s = parse_retry_after(received.retry_after, now);
  return out;
}

}  // namespace tandem::planner::llm
