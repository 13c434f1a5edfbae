#pragma once
// Verifier findings as text and JSON, for `tandem verify` and plan.json.

#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "planner/verify/model_checker.hpp"

namespace tandem::apps {

[[nodiscard]] nlohmann::json verify_json(const planner::VerifyReport& report);
/// The work as plan.json states it ({soil_loads, bed_loads, final_places, text}).
[[nodiscard]] nlohmann::json work_json(const planner::WorkSummary& work);
/// Reads work_json's form; nullopt with `error` set when it is not that.
[[nodiscard]] std::optional<planner::WorkSummary> work_from_json(const nlohmann::json& j,
                                                                 std::string& error);
void print_verify(std::ostream& out, const std::string& file, const planner::VerifyReport& report);

}  // namespace tandem::apps
