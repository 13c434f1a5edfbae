#pragma once
// Records every status change and halt of one or more trees, for `tandem bt run`,
// the multi-tree runner's JSON-lines trace and conformance tests.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "executor/tree_node.hpp"

namespace tandem::executor {

/// Views name strings owned by the tree and the recorder: read a trace while both
/// live (copy what must outlive them). Keeping the event small keeps tracing cheap.
struct TraceEvent {
  std::uint64_t tick = 0;
  double time = 0;
  std::string_view tree;  ///< which tree (a machine id in multi-tree runs)
  int uid = 0;
  std::string_view path;
  bool halted = false;  ///< a HALTED event; from/to unused
  NodeStatus from = NodeStatus::kIdle;
  NodeStatus to = NodeStatus::kIdle;
};

class TraceRecorder final : public TreeObserver {
 public:
  /// `context` gives the tick count and clock of the tree observed. Events go to
  /// `sink` when given (several trees into one ordered trace), else to events().
  TraceRecorder(std::string tree, const TreeContext& context,
                std::vector<TraceEvent>* sink = nullptr)
      : tree_(std::move(tree)), context_(context), sink_(sink != nullptr ? sink : &events_) {}

  void on_status_change(const TreeNode& node, NodeStatus previous, NodeStatus next) override;
  void on_halted(const TreeNode& node) override;

  [[nodiscard]] const std::vector<TraceEvent>& events() const { return events_; }
  void clear() { events_.clear(); }

 private:
  std::string tree_;
  const TreeContext& context_;
  std::vector<TraceEvent> events_;
  std::vector<TraceEvent>* sink_;
};

/// `<tick> <uid> <path> <OLD> -> <NEW>`, or `HALTED <uid> <path>`.
[[nodiscard]] std::string format_trace_line(const TraceEvent& event);

/// One JSON object per line: {"t":..,"tick":..,"tree":..,"uid":..,"path":..,
/// "from":..,"to":..}, or with "event":"halted" instead of from/to.
[[nodiscard]] std::string format_trace_json(const TraceEvent& event);

}  // namespace tandem::executor
