#pragma once
// Stage 1 without an LLM: a reader of English earthwork instructions with a lexicon by
// word class and a clause grammar (planner/offline/reader.cpp), an interpreter that
// resolves counts, references and repetitions into a task (planner/sync/task.hpp), and
// the coordination protocol that turns the task into an Action Sequence with explicit
// effects and only the synchronization flags the cross-machine order needs. Words it
// cannot place, a truck it cannot tell apart and a count of zero are errors that say
// so; readings it had to choose are said back in the restatement.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "planner/sync/restate.hpp"
#include "site/site.hpp"

namespace tandem::planner {

struct OfflinePlan {
  std::optional<ActionSequence> sequence;  ///< set when the instruction was understood
  std::vector<common::Diagnostic> diagnostics;
  /// What was understood, in plain English, one line per machine and a line per note
  /// ("dump_truck: 2 trips; trip 1: 2 buckets from mound, dump at dumping_site; ...").
  std::vector<std::string> restatement;
  StatedWork stated_work;  ///< the work the restatement states, to hold it to the plan's
};

[[nodiscard]] OfflinePlan plan_offline(std::string_view instruction, const site::Site& site);

}  // namespace tandem::planner
