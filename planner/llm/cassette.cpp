#include "planner/llm/cassette.hpp"

#include <cstdint>
#include <cstdio>
#include <system_error>

#include <nlohmann/json.hpp>

#include "common/file_io.hpp"

namespace tandem::planner::llm {

using nlohmann::json;

std::string request_hash(const std::string& body) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (unsigned char c : body) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

RecordingTransport::RecordingTransport(HttpTransport& inner, std::filesystem::path dir)
    : inner_(inner), dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_.string() + ": cannot create the cassette directory");
}

HttpResponse RecordingTransport::post(const HttpRequest& request) {
  HttpResponse r = inner_.post(request);
  const json parsed = json::parse(request.body, nullptr, false);
  json cassette = {{"origin", "recorded"},
                   {"request", parsed.is_discarded() ? json(request.body) : parsed},
                   {"status", r.status},
                   {"body", r.body}};
  if (r.retry_after_s) cassette["retry_after_s"] = *r.retry_after_s;
  const std::filesystem::path file = dir_ / (request_hash(request.body) + ".json");
  if (!common::write_file_atomically(file, cassette.dump(2) + "\n"))
    throw std::runtime_error(file.string() + ": cannot write the cassette");
  return r;
}

ReplayTransport::ReplayTransport(std::filesystem::path dir) : dir_(std::move(dir)) {}

HttpResponse ReplayTransport::post(const HttpRequest& request) {
  const std::filesystem::path file = dir_ / (request_hash(request.body) + ".json");
  const std::optional<std::string> text = common::read_text_file(file);
  if (!text) {
    throw TransportError(TransportError::Kind::kOther,
                         file.string() + ": no recorded reply for this request (a replay " +
                             "answers only what was recorded with the same --base-url, --model, " +
                             "--temperature, --max-tokens, --flags, prompts and instruction)");
  }
  const json j = json::parse(*text, nullptr, false);
  if (!j.is_object() || !j.contains("status") || !j["status"].is_number_integer() ||
      !j.contains("body") || !j["body"].is_string()) {
    throw TransportError(TransportError::Kind::kOther,
                         file.string() +
                             ": not a cassette (needs an integer \"status\" and a "
                             "string \"body\")");
  }
  HttpResponse r;
  r.status = j["status"].get<long>();
  r.body = j["body"].get<std::string>();
  if (j.contains("retry_after_s") && j["retry_after_s"].is_number())
    r.retry_after_s = j["retry_after_s"].get<double>();
  hand_written_ = hand_written_ || j.value("origin", "") == "hand";
  ++replayed_;
  return r;
}

}  // namespace tandem::planner::llm
