// An LLM's reply is untrusted text: read as a structured plan, a plain-text plan and a
// task, each checked and verified, it must never crash, hang or leak.

#include <cstdint>
#include <string>

#include "planner/llm/llm_planner.hpp"
#include "site/site_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  static const auto loaded = site::load_site_file("assets/sites/two_trucks.json");
  if (!loaded.site) return 0;
  const std::string reply(reinterpret_cast<const char*>(data), size);
  std::optional<planner::ActionSequence> sequence;
  std::string text;
  for (const bool structured : {false, true}) {
    (void)planner::llm::judge_reply(reply, structured, planner::llm::FlagMode::kLlm, *loaded.site,
                                    sequence, text);
  }
  (void)planner::llm::judge_reply(reply, true, planner::llm::FlagMode::kDerive, *loaded.site,
                                  sequence, text);
  return 0;
}
