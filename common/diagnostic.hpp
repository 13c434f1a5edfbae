#pragma once
// A finding about user input: what is wrong and where, in a form a person can act on.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace tandem::common {

enum class Severity { kError, kWarning };

/// One problem found in a file. Text inputs locate it by line and column (1-based,
/// columns in code points); JSON inputs by JSON pointer. Either may be absent.
struct Diagnostic {
  Severity severity = Severity::kError;
  std::string file;
  int line = 0;
  int column = 0;
  std::string pointer;
  std::string message;

  /// `file:line:col: error: message`, or `file: /pointer: error: message`.
  [[nodiscard]] std::string format() const;
};

[[nodiscard]] const char* to_string(Severity severity);
[[nodiscard]] bool has_errors(const std::vector<Diagnostic>& diagnostics);
[[nodiscard]] int count(const std::vector<Diagnostic>& diagnostics, Severity severity);

/// {"severity","file","line","column","pointer","message"}; absent parts are omitted.
void to_json(nlohmann::json& out, const Diagnostic& diagnostic);

}  // namespace tandem::common
