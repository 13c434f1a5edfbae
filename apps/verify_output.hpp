#pragma once
// Verifier findings as text and JSON, for `tandem verify` and plan.json.

#include <ostream>

#include <nlohmann/json.hpp>

#include "planner/verify/model_checker.hpp"

namespace tandem::apps {

[[nodiscard]] nlohmann::json verify_json(const planner::VerifyReport& report);
void print_verify(std::ostream& out, const std::string& file, const planner::VerifyReport& report);

}  // namespace tandem::apps
