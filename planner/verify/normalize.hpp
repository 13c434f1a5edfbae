#pragma once
// Rewrites a sequence to fewer flags: each generated flag in turn is dropped (its
// tests and its writes) when the verifier shows that without it every checked
// property still holds and every cross-machine order of the original is kept (a step
// that always acted before another started still does). Greedy, in flag order.

#include <string>
#include <vector>

#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner {

struct NormalizeResult {
  bool ok = false;  ///< false when the input itself does not verify (nothing is changed)
  std::string why_not;
  ActionSequence sequence;           ///< the normalized sequence (effects explicit)
  std::vector<std::string> removed;  ///< flags dropped, in order
  /// Flags kept, each with what dropping it would break.
  std::vector<std::pair<std::string, std::string>> kept;
  std::string diff;  ///< "-"/"+" lines between the printed input and output
};

[[nodiscard]] NormalizeResult normalize_sequence(const ActionSequence& explicit_sequence,
                                                 const site::Site& site);

/// A line diff of two texts: unchanged lines with "  ", removed "- ", added "+ ".
[[nodiscard]] std::string line_diff(const std::string& before, const std::string& after);

}  // namespace tandem::planner
