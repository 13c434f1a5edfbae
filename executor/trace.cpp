#include "executor/trace.hpp"

#include "hal/clock.hpp"

namespace tandem::executor {

void TraceRecorder::on_status_change(const TreeNode& node, NodeStatus previous, NodeStatus next) {
  const double t = context_.clock != nullptr ? context_.clock->now() : 0.0;
  events_.push_back(
      {context_.tick_count, t, tree_, node.uid(), node.path(), false, previous, next});
}

void TraceRecorder::on_halted(const TreeNode& node) {
  const double t = context_.clock != nullptr ? context_.clock->now() : 0.0;
  events_.push_back(
      {context_.tick_count, t, tree_, node.uid(), node.path(), true, node.status(), node.status()});
}

std::string format_trace_line(const TraceEvent& e) {
  if (e.halted) return "HALTED " + std::to_string(e.uid) + " " + e.path;
  return std::to_string(e.tick) + " " + std::to_string(e.uid) + " " + e.path + " " +
         std::string(to_string(e.from)) + " -> " + std::string(to_string(e.to));
}

}  // namespace tandem::executor
