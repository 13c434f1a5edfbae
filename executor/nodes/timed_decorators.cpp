// Timeout and Delay on the injected clock. BehaviorTree.CPP uses a timer thread; here
// the deadline is checked when the node is ticked, which under a fixed tick rate
// is the same tick BehaviorTree.CPP's wake-up would produce.

#include "executor/nodes/decorator_nodes.hpp"

namespace tandem::executor {

NodeStatus TimeoutNode::tick() {
  if (!deadline_) {
    deadline_ = now() + input_number("msec") / 1000.0;
    set_status(NodeStatus::kRunning);
  }
  if (now() >= *deadline_ && child().status() == NodeStatus::kRunning) {
    reset_child();
    deadline_.reset();
    return NodeStatus::kFailure;
  }
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (is_completed(s)) {
    deadline_.reset();
    reset_child();
  }
  return s;
}

void TimeoutNode::halt() {
  deadline_.reset();
  DecoratorNode::halt();
}

NodeStatus DelayNode::tick() {
  if (!ready_at_) {
    ready_at_ = now() + input_number("delay_msec") / 1000.0;
    set_status(NodeStatus::kRunning);
  }
  if (now() < *ready_at_) return NodeStatus::kRunning;
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (is_completed(s)) {
    ready_at_.reset();
    reset_child();
  }
  return s;
}

void DelayNode::halt() {
  ready_at_.reset();
  DecoratorNode::halt();
}

}  // namespace tandem::executor
