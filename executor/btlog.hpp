#pragma once
// BehaviorTree.CPP's FileLogger2 format (.btlog), which Groot2 replays: the bytes
// "BTCPP4-FileLogger2", protocol 1, the tree's XML (every node with its _uid) preceded by
// its length (int32), the first timestamp (int64, microseconds since the epoch), then 9
// bytes per status change: 6 bytes of microseconds after the first timestamp, the node's
// uid (uint16), its new status (uint8: IDLE 0, RUNNING 1, SUCCESS 2, FAILURE 3,
// SKIPPED 4). Little-endian, as BehaviorTree.CPP writes it on x86 and ARM.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "executor/multi_tree_runner.hpp"
#include "executor/trace.hpp"
#include "executor/tree.hpp"

namespace tandem::executor {

/// The tree as a .btlog carries it: one BehaviorTree per tree and included subtree, each
/// node with its ID, name, _uid and the ports as written.
[[nodiscard]] std::string btlog_tree_xml(const Tree& tree);

/// Writes `events` (halts are no events of their own: a halted node's change to IDLE
/// is) to `path`, whose name must end in ".btlog" as Groot2 requires. Event times are the
/// tree's simulated seconds, counted from `start_epoch_us`. An error message, or nullopt.
[[nodiscard]] std::optional<std::string> write_btlog(const Tree& tree,
                                                     const std::vector<TraceEvent>& events,
                                                     const std::string& path,
                                                     std::int64_t start_epoch_us);

/// One FileLogger2 log per tree of `runner`, `<dir>/<machine>.btlog` (the directory made
/// if need be): the files written, or the first error.
struct BtlogFiles {
  std::vector<std::string> paths;
  std::optional<std::string> error;
};
[[nodiscard]] BtlogFiles write_btlogs(const MultiTreeRunner& runner, const std::string& dir);

}  // namespace tandem::executor
