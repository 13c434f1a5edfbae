#pragma once
// Corpus files (tests/planner/corpus/*.json, format in its README.md): English
// instructions, each with the work a person would expect from it or the words a
// refusal must quote. Reading them needs only the site; judging is corpus.hpp.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"

namespace tandem::rehearsal {

/// The expected work. A map that is stated is compared in full (a place or truck it
/// does not name must have none); one that is not stated is not compared.
struct CorpusWork {
  std::optional<std::map<std::string, int>> dug, delivered, loaded, dumps, beds;
  std::map<std::string, std::string> final_places;  ///< only the machines named
};

struct CorpusEntry {
  std::filesystem::path file;
  std::string category, id, instruction;
  std::filesystem::path site;
  std::optional<CorpusWork> work;   ///< what it must do, or
  std::vector<std::string> refuse;  ///< the words its refusal must quote
};

struct CorpusLoadResult {
  std::vector<CorpusEntry> entries;
  std::vector<common::Diagnostic> diagnostics;
};

/// One corpus file; every problem is a diagnostic naming the file and JSON pointer.
[[nodiscard]] CorpusLoadResult load_corpus_file(const std::filesystem::path& file);
/// The text of a corpus file named `file` (for messages and the entries' `file`).
[[nodiscard]] CorpusLoadResult parse_corpus(std::string_view text,
                                            const std::filesystem::path& file);
/// Every *.json under `dir` (not recursing), in name order; a file itself works too.
[[nodiscard]] CorpusLoadResult load_corpus(const std::filesystem::path& dir);

}  // namespace tandem::rehearsal
