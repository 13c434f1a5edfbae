#pragma once
// The instruction corpus (tests/planner/corpus/*.json, format in its README.md): English
// instructions, each with the work a person would expect from it (bucket loads dug and
// delivered per place, loads per truck, dumps, beds, final places) or the words a
// refusal must quote. judge_entry() plans an entry with stage 1 and judges the plan's
// work as the verifier counts it and, when asked, the rehearsal on the twin against
// criteria derived from the same expectation.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/verify/work_summary.hpp"
#include "rehearsal/corpus_file.hpp"
#include "rehearsal/scenario_run.hpp"

namespace tandem::rehearsal {

enum class CorpusVerdict {
  kRight,            ///< the expected work (verified, and on the twin when rehearsed), or
                     ///< the expected refusal quoting its words
  kRefused,          ///< work was expected; stage 1, the check or the verifier refused
  kRefusalUnquoted,  ///< refused as expected, without quoting the words
  kMisreadCaught,    ///< other work than expected, and the verifier refused the plan
  kSilentMisread,    ///< other work than expected (or a plan where a refusal was
                     ///< expected), and the plan verified: the worst outcome
  kTwinFailed,       ///< the expected work, verified, but the rehearsal failed
};

[[nodiscard]] std::string_view to_string(CorpusVerdict verdict);

struct CorpusOutcome {
  std::string category, id, instruction;
  CorpusVerdict verdict = CorpusVerdict::kRefused;
  std::string detail;     ///< why not right: the refusal, the differences, the failed criteria
  std::string plan_work;  ///< the verifier's account of the plan's work
  bool rehearsed = false;
  [[nodiscard]] nlohmann::json to_json() const;
};

[[nodiscard]] CorpusOutcome corpus_outcome_from_json(const nlohmann::json& j);

/// How the plan's work differs from the expected, one sentence per difference.
[[nodiscard]] std::vector<std::string> work_mismatches(const CorpusWork& expected,
                                                       const planner::WorkSummary& actual);

/// The entry as a scenario whose criteria on the twin follow from its expected work,
/// with `bucket_m3` the excavator's heaped bucket (a load delivered weighs in at half
/// to one and a half of it).
[[nodiscard]] Scenario scenario_of(const CorpusEntry& entry, double bucket_m3);

/// A site as the judge uses it: with its excavator's heaped bucket, read once from the
/// machine's URDF (0.8 m3 when the site has no excavator; only the twin criteria use it).
struct CorpusSite {
  site::Site site;
  double bucket_m3 = 0.8;
};
[[nodiscard]] CorpusSite corpus_site(site::Site site);

/// Plans `entry` on `site` with `stage1` (unset: the offline planner) and judges it;
/// with `rehearse`, a plan that does the expected work is also rehearsed once.
[[nodiscard]] CorpusOutcome judge_entry(const CorpusEntry& entry, const CorpusSite& site,
                                        bool rehearse, const Stage1& stage1 = {});

/// Counts per category and over all.
struct CorpusTable {
  struct Row {
    int entries = 0;
    std::map<CorpusVerdict, int> verdicts;
  };
  std::map<std::string, Row> categories;
  Row all;
  std::vector<CorpusOutcome> not_right;

  [[nodiscard]] std::string to_markdown() const;
  [[nodiscard]] nlohmann::json to_json() const;
};

[[nodiscard]] CorpusTable tabulate_corpus(const std::vector<CorpusOutcome>& outcomes);

}  // namespace tandem::rehearsal
