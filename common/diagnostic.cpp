#include "common/diagnostic.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace tandem::common {

const char* to_string(Severity severity) {
  return severity == Severity::kError ? "error" : "warning";
}

std::string Diagnostic::format() const {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  out += ": ";
  if (!pointer.empty()) out += pointer + ": ";
  out += to_string(severity);
  out += ": ";
  out += message;
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  return count(diagnostics, Severity::kError) > 0;
}

int count(const std::vector<Diagnostic>& diagnostics, Severity severity) {
  return static_cast<int>(
      std::count_if(diagnostics.begin(), diagnostics.end(),
                    [&](const Diagnostic& d) { return d.severity == severity; }));
}

void to_json(nlohmann::json& out, const Diagnostic& d) {
  out = nlohmann::json::object();
  out["severity"] = to_string(d.severity);
  if (!d.file.empty()) out["file"] = d.file;
  if (d.line > 0) out["line"] = d.line;
  if (d.column > 0) out["column"] = d.column;
  if (!d.pointer.empty()) out["pointer"] = d.pointer;
  out["message"] = d.message;
}

}  // namespace tandem::common
