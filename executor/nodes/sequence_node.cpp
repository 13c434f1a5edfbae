#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {

NodeStatus SequenceNode::tick() {
  if (!is_active(status())) skipped_ = 0;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus s = child(current_).execute_tick();
    if (suspended()) return NodeStatus::kRunning;
    switch (s) {
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kFailure:
        reset_children();
        current_ = 0;
        return s;
      case NodeStatus::kSuccess:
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
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

void SequenceNode::halt() {
  current_ = 0;
  skipped_ = 0;
  ControlNode::halt();
}

// Unlike Sequence, a failure does not restart the sequence: the next tick retries the
// child that failed.
NodeStatus SequenceWithMemoryNode::tick() {
  if (!is_active(status())) skipped_ = 0;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus s = child(current_).execute_tick();
    if (suspended()) return NodeStatus::kRunning;
    switch (s) {
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kFailure:
        for (std::size_t i = current_; i < child_count(); ++i) halt_child(i);
        return s;
      case NodeStatus::kSuccess:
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
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

}  // namespace tandem::executor
