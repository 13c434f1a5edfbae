#pragma once
// Stage 1 as the command line chooses it: the offline planner, a language model
// (OpenAI-compatible or Anthropic, with repair rounds, record/replay and a person in
// the loop), or auto (offline first, the model when it refuses). What `tandem plan`
// and `tandem run` share.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/sequence/action_sequence.hpp"
#include "rehearsal/scenario_run.hpp"
#include "site/site.hpp"

namespace CLI {
class App;
}

namespace tandem::apps {

struct Stage1Options {
  std::string planner = "offline";  ///< offline, openai, anthropic, auto
  std::string llm = "openai";       ///< the model's API under auto
  std::string base_url;             ///< empty: the API's own
  std::string model;
  double temperature = 0;
  int max_tokens = 4096;
  double timeout_s = 300;
  int repair = 2;
  std::string flags = "llm";  ///< llm or derive
  bool structured = true;
  std::string prompts;   ///< a directory of prompt overrides
  std::string record;    ///< a cassette directory to write
  std::string replay;    ///< a cassette directory to answer from
  bool hitl = false;     ///< ask a person after each round (stdin)
  std::string feedback;  ///< a file of a person's answers, one line per round
  /// Stage 2: "compiler" (deterministic) or "llm" (the same model writes the trees).
  std::string bt_stage = "compiler";
};

/// Registers --planner, the LLM options and --bt-stage on `cmd`.
void add_stage1_options(CLI::App& cmd, Stage1Options& o);

struct Stage1Result {
  std::optional<planner::ActionSequence> sequence;
  std::string planner;  ///< which planner wrote it
  /// What was understood, in plain English (the offline planner's restatement).
  std::vector<std::string> restatement;
  long tokens = 0;  ///< TU: prompt + completion tokens
  double llm_seconds = 0;
  nlohmann::json llm;  ///< the model's rounds for plan.json (no key, no header); null offline
  std::string error;   ///< why there is no sequence (also printed)
  bool cancelled = false;
  std::string usage_error;  ///< a bad option combination (exit 2)
};

/// The options as command-line arguments again, for a child process (tandem bench runs
/// each scenario in one).
[[nodiscard]] std::vector<std::string> stage1_args(const Stage1Options& o);

/// Runs stage 1, printing diagnostics, the model's rounds and its errors to `out`.
[[nodiscard]] Stage1Result run_stage1(const std::string& instruction, const site::Site& site,
                                      const Stage1Options& o, std::ostream& out);

/// Stage 1 as the options say, for a scenario or corpus run; unset (the offline
/// planner's own path) for offline.
[[nodiscard]] rehearsal::Stage1 scenario_stage1(const Stage1Options& options);

}  // namespace tandem::apps
