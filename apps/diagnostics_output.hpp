#pragma once
// Printing diagnostics for people (one line each) and for programs (JSON).

#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/diagnostic.hpp"

namespace tandem::apps {

void print_diagnostics(std::ostream& out, const std::vector<common::Diagnostic>& diagnostics);

/// JSON array of the diagnostics.
[[nodiscard]] nlohmann::json diagnostics_json(const std::vector<common::Diagnostic>& diagnostics);

/// Dumps JSON with invalid UTF-8 from user input replaced, so output never throws.
[[nodiscard]] std::string dump_json(const nlohmann::json& value);

}  // namespace tandem::apps
