#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {

// Every tick starts again from the first child, so conditions are re-checked while a
// later child runs. When a child is RUNNING, 4.x halts every other child; 3.8 only
// those after it.
NodeStatus ReactiveSequenceNode::tick() {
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
        reset_children();
        return s;
      case NodeStatus::kSuccess:
        break;
      case NodeStatus::kSkipped:
        halt_child(i);
        break;
      case NodeStatus::kIdle:
        fail("a child returned IDLE");
    }
  }
  reset_children();
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

}  // namespace tandem::executor
