#pragma once
// Typed access to a parsed JSON document that records every problem under its JSON
// pointer instead of throwing at the first one. Shared by every loader of JSON files.

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/diagnostic.hpp"

namespace tandem::common {

/// `base` + "/" + escaped `token`, per RFC 6901.
[[nodiscard]] std::string pointer_append(const std::string& base, std::string_view token);
[[nodiscard]] std::string pointer_append(const std::string& base, std::size_t index);

class JsonReader {
 public:
  JsonReader(std::string file, std::vector<Diagnostic>& out) : file_(std::move(file)), out_(out) {}

  void error(const std::string& pointer, std::string message);
  void warning(const std::string& pointer, std::string message);

  /// The member `key` of `object`, or nullptr (an error when `required`).
  const nlohmann::json* member(const nlohmann::json& object, const std::string& pointer,
                               const char* key, bool required);
  std::optional<std::string> string(const nlohmann::json& object, const std::string& pointer,
                                    const char* key, bool required);
  std::optional<double> number(const nlohmann::json& object, const std::string& pointer,
                               const char* key, bool required);
  std::optional<bool> boolean(const nlohmann::json& object, const std::string& pointer,
                              const char* key, bool required);
  /// An array of numbers; `exact` > 0 demands that many.
  std::optional<std::vector<double>> numbers(const nlohmann::json& object,
                                             const std::string& pointer, const char* key,
                                             std::size_t exact, bool required);
  std::optional<std::vector<std::string>> strings(const nlohmann::json& object,
                                                  const std::string& pointer, const char* key,
                                                  bool required);
  /// The array member `key`, reporting a non-array; nullptr when absent or wrong.
  const nlohmann::json* array(const nlohmann::json& object, const std::string& pointer,
                              const char* key, bool required);
  /// Warns about members not in `known`: a misspelt key must not pass silently.
  void check_keys(const nlohmann::json& object, const std::string& pointer,
                  std::initializer_list<const char*> known);
  /// Reports a non-object and returns false.
  bool expect_object(const nlohmann::json& value, const std::string& pointer);

  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<Diagnostic>& out_;
};

[[nodiscard]] std::string json_type_name(const nlohmann::json& value);

}  // namespace tandem::common
