#pragma once
// A task said back in plain English, one line per machine: what the reader (or an LLM)
// understood, for the person who gave the instruction to check before anything moves.
// "dump_truck: 2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; ...".
// The work it states is counted too, so that it can be held to what the plan does.

#include <map>
#include <string>
#include <vector>

#include "planner/sequence/action_sequence.hpp"
#include "planner/sync/task.hpp"
#include "site/site.hpp"

namespace tandem::planner {

/// The work a restatement states, in bucket loads, as the verifier counts a plan's.
struct StatedWork {
  std::map<std::string, int> dug;           ///< place -> buckets dug there
  std::map<std::string, int> delivered;     ///< place -> buckets released or dumped there
  std::map<std::string, int> loaded;        ///< truck -> buckets released into it
  std::map<std::string, int> dumps;         ///< truck -> times it dumps
  std::map<std::string, int> beds;          ///< truck -> buckets left in its bed
  std::map<std::string, std::string> ends;  ///< machine -> where it ends
};

struct Restatement {
  std::vector<std::string> lines;
  StatedWork work;
};

/// The task as sentences, and the work they state; where each machine ends is read from
/// `sequence` (the task coordinated), which may park trucks the task does not mention.
[[nodiscard]] Restatement restate(const Task& task, const ActionSequence& sequence,
                                  const site::Site& site);

}  // namespace tandem::planner
