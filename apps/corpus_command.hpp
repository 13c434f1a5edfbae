#pragma once
// The corpus judge, shared by `tandem corpus` and `tandem bench --corpus`.

#include <string>

#include "apps/stage1.hpp"

namespace tandem::apps {

struct CorpusOptions {
  std::string path = "tests/planner/corpus";
  std::string out;
  bool rehearse = true;
  int jobs = 2;
  int sample = 0;  ///< judge only the first N entries of each file (0: all)
  Stage1Options stage1;
};

/// Judges the corpus at `o.path`, prints the table per category, writes corpus.md and
/// corpus.json under `o.out` when set; the exit code (1 when an entry is not right).
[[nodiscard]] int run_corpus(const CorpusOptions& o);

}  // namespace tandem::apps
