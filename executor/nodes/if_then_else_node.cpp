#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {

// IfThenElse: the condition (child 0) is ticked once; then the chosen branch runs to
// completion without re-checking it.
NodeStatus IfThenElseNode::tick() {
  set_status(NodeStatus::kRunning);
  if (branch_ == 0) {
    const NodeStatus c = child(0).execute_tick();
    if (suspended() || c == NodeStatus::kRunning) return NodeStatus::kRunning;
    if (c == NodeStatus::kSkipped) return c;
    if (c == NodeStatus::kSuccess) {
      branch_ = 1;
    } else if (child_count() == 3) {
      branch_ = 2;
    } else {
      return c;
    }
  }
  const NodeStatus s = child(branch_).execute_tick();
  if (suspended() || s == NodeStatus::kRunning) return NodeStatus::kRunning;
  reset_children();
  branch_ = 0;
  return s;
}

void IfThenElseNode::halt() {
  branch_ = 0;
  ControlNode::halt();
}

// WhileDoElse: reactive; the condition is re-checked every tick and a branch that is
// no longer chosen is halted.
NodeStatus WhileDoElseNode::tick() {
  set_status(NodeStatus::kRunning);
  const std::size_t resume = resume_index();
  NodeStatus c = NodeStatus::kSuccess;
  if (resume == 0) {
    c = child(0).execute_tick();
    if (suspended()) {
      suspend_at(0);
      return NodeStatus::kRunning;
    }
    if (c == NodeStatus::kRunning || c == NodeStatus::kSkipped) return c;
  } else {
    c = resume == 1 ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  NodeStatus s = NodeStatus::kFailure;
  std::size_t branch = 0;
  if (c == NodeStatus::kSuccess) {
    if (child_count() == 3) halt_child(2);
    branch = 1;
  } else if (child_count() == 3) {
    halt_child(1);
    branch = 2;
  }
  if (branch != 0) {
    s = child(branch).execute_tick();
    if (suspended()) {
      suspend_at(branch);
      return NodeStatus::kRunning;
    }
  }
  if (s == NodeStatus::kRunning) return s;
  reset_children();
  return s;
}

}  // namespace tandem::executor
