#pragma once
// Stage 2 by a language model (`--bt-stage llm`), for comparison with the deterministic
// compiler as the paper's second stage: the model named by the stage-1 options writes
// the trees; they are taken only when they load, verify and do the plan's work.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/stage1.hpp"
#include "planner/llm/structured_plan.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "planner/verify/model_checker.hpp"
#include "rehearsal/scenario_run.hpp"
#include "site/site.hpp"

namespace tandem::apps {

struct Stage2Result {
  std::vector<planner::llm::WrittenTree> trees;   ///< one per machine when they passed
  std::vector<int> node_counts;                   ///< NN of each tree, as loaded
  std::optional<planner::VerifyReport> verified;  ///< the verifier's report on them
  long tokens = 0;
  double llm_seconds = 0;
  nlohmann::json llm;  ///< the model's rounds for plan.json (no key)
  std::string error;   ///< why there are no trees (also printed)
  bool cancelled = false;
  std::string usage_error;  ///< a bad option combination (exit 2)
};

/// `plan` is the checked plan with explicit effects; `dialect` "btcpp4" or "ros2-tms".
/// The model is --planner's when that names one, else --llm's; --model is required.
[[nodiscard]] Stage2Result run_llm_trees(const planner::ActionSequence& plan,
                                         const site::Site& site, const Stage1Options& o,
                                         const std::string& dialect, std::ostream& out);

/// Stage 2 as the options say, for a scenario run: the model's trees (btcpp4) under
/// --bt-stage llm; unset (the compiler) otherwise.
[[nodiscard]] rehearsal::Stage2 scenario_stage2(const Stage1Options& options);

}  // namespace tandem::apps
