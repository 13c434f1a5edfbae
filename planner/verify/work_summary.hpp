#pragma once
// The work a plan does, as the verifier's abstract site counts it: bucket loads dug at
// each place, bucket or truck loads delivered to each place, loads left in each bed, where each
// machine ends. A plan whose trees all finish does the same work in every interleaving, or its
// outcome depends on timing; and it is the work the task asked for, or the plan is wrong however
// well it is synchronized.

#include <map>
#include <string>
#include <vector>

namespace tandem::planner {

struct WorkSummary {
  std::map<std::string, int> dug;     ///< place -> bucket loads dug there (only places with any)
  std::map<std::string, int> soil;    ///< place -> loads delivered there (only places with any)
  std::map<std::string, int> loaded;  ///< truck -> bucket loads released into it in all
  std::map<std::string, int> dumps;   ///< truck -> times it dumped
  std::map<std::string, int> beds;    ///< truck -> bucket loads in its bed at the end
  std::map<std::string, std::string> places;  ///< machine -> the place it ends at
  int cap = 0;  ///< the model counts loads up to this; a count at it means "at least"

  [[nodiscard]] bool operator==(const WorkSummary& other) const {
    return dug == other.dug && soil == other.soil && beds == other.beds && places == other.places;
  }
  /// "2 loads dug at mound", "2 loads to dumping_site", "dump_truck ends at loading_site", ...
  [[nodiscard]] std::vector<std::string> lines() const;
  /// lines() joined with "; ".
  [[nodiscard]] std::string text() const;
};

/// How `actual` differs from `expected`, one sentence per difference; empty when equal.
[[nodiscard]] std::vector<std::string> work_differences(const WorkSummary& expected,
                                                        const WorkSummary& actual);

}  // namespace tandem::planner
