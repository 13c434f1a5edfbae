#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {

NodeStatus FallbackNode::tick() {
  if (!is_active(status())) skipped_ = 0;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus s = child(current_).execute_tick();
    if (suspended()) return NodeStatus::kRunning;
    switch (s) {
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kSuccess:
        reset_children();
        current_ = 0;
        return s;
      case NodeStatus::kFailure:
        ++current_;
        break;
      case NodeStatus::kSkipped:
        ++current_;
        ++skipped_;
        break;
      case NodeStatus::kIdle:
        fail("a child returned IDLE");
    }
  }
  const bool all_skipped = skipped_ == child_count();
  reset_children();
  current_ = 0;
  skipped_ = 0;
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

void FallbackNode::halt() {
  current_ = 0;
  skipped_ = 0;
  ControlNode::halt();
}

NodeStatus ReactiveFallbackNode::tick() {
  bool all_skipped = true;
  set_status(NodeStatus::kRunning);
  for (std::size_t i = resume_index(); i < child_count(); ++i) {
    const NodeStatus s = child(i).execute_tick();
    if (suspended()) {
      suspend_at(i);
      return NodeStatus::kRunning;
    }
    all_skipped = all_skipped && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kRunning:
        for (std::size_t k = 0; k < child_count(); ++k) {
          if (k == i) continue;
          if (context().dialect == Dialect::kRos2Tms && k < i) continue;
          halt_child(k);
        }
        return s;
      case NodeStatus::kFailure:
        break;
      case NodeStatus::kSuccess:
        reset_children();
        return s;
      case NodeStatus::kSkipped:
        halt_child(i);
        break;
      case NodeStatus::kIdle:
        fail("a child returned IDLE");
    }
  }
  reset_children();
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

}  // namespace tandem::executor
