// An LLM's reply is untrusted text: read as a structured plan, a plain-text plan and a
// task, each checked and verified, and as stage 2's trees (JSON or XML documents in
// prose), loaded, lifted and verified against a plan; it must never crash, hang or leak.

#include <cstdint>
#include <string>

#include "planner/llm/llm_planner.hpp"
#include "planner/llm/tree_stage.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/sync/task.hpp"
#include "site/site_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  static const auto loaded = site::load_site_file("assets/sites/two_trucks.json");
  if (!loaded.site) return 0;
  static const std::optional<planner::ActionSequence> plan = [] {
    using Kind = planner::TaskStep::Kind;
    const planner::CoordinatedPlan p =
        planner::coordinate({{{Kind::kLoad, "dump_truck_1", "", 1, ""},
                              {Kind::kTransport, "dump_truck_1", "dumping_site", 1, ""}}},
                            *loaded.site);
    if (!p.sequence) return std::optional<planner::ActionSequence>();
    return std::optional(planner::check_plan(*p.sequence, *loaded.site).explicit_sequence);
  }();
  static const std::optional<planner::WorkSummary> work =
      plan ? planner::llm::plan_work(*plan, *loaded.site, "btcpp4") : std::nullopt;
  const std::string reply(reinterpret_cast<const char*>(data), size);
  std::optional<planner::ActionSequence> sequence;
  std::string text;
  for (const bool structured : {false, true}) {
    (void)planner::llm::judge_reply(reply, structured, planner::llm::FlagMode::kLlm, *loaded.site,
                                    sequence, text);
  }
  (void)planner::llm::judge_reply(reply, true, planner::llm::FlagMode::kDerive, *loaded.site,
                                  sequence, text);
  if (plan) {
    std::vector<planner::llm::WrittenTree> trees;
    std::optional<planner::VerifyReport> report;
    for (const bool structured : {false, true}) {
      (void)planner::llm::judge_trees(reply, structured, *plan, *loaded.site, "btcpp4", work, trees,
                                      report);
    }
  }
  return 0;
}
