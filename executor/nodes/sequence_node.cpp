#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {
namespace {

NodeStatus other_outcome(NodeStatus stop_on) {
  return stop_on == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

}  // namespace

NodeStatus OrderedControlNode::tick() {
  const NodeStatus go_on = other_outcome(stop_on_);
  if (!is_active(status())) skipped_ = 0;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus before = child(current_).status();
    const NodeStatus s = child(current_).execute_tick();
    if (suspended() || s == NodeStatus::kRunning) return NodeStatus::kRunning;
    if (s == stop_on_) {
      reset_children();
      current_ = 0;
      return s;
    }
    if (s == NodeStatus::kIdle) fail("a child returned IDLE");
    if (s == NodeStatus::kSkipped) ++skipped_;
    ++current_;
    if (async_ && s == go_on && before == NodeStatus::kIdle && current_ < child_count())
      return NodeStatus::kRunning;
  }
  const bool all_skipped = skipped_ == child_count();
  reset_children();
  current_ = 0;
  skipped_ = 0;
  return all_skipped ? NodeStatus::kSkipped : go_on;
}

void OrderedControlNode::halt() {
  current_ = 0;
  skipped_ = 0;
  ControlNode::halt();
}

// Unlike Sequence, a failure does not restart the sequence: the next tick retries the
// child that failed. As in BehaviorTree.CPP 4.10, a child that started and succeeded
// within one tick, with more to go, hands back the flow (RUNNING): one synchronous
// child per tick. BehaviorTree.CPP 3.8's SequenceStar goes on within the tick.
NodeStatus SequenceWithMemoryNode::tick() {
  const bool wake_up = context().dialect != Dialect::kRos2Tms;
  if (!is_active(status())) skipped_ = 0;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus before = child(current_).status();
    const NodeStatus s = child(current_).execute_tick();
    if (suspended() || s == NodeStatus::kRunning) return NodeStatus::kRunning;
    if (s == NodeStatus::kFailure) {
      for (std::size_t i = current_; i < child_count(); ++i) halt_child(i);
      return s;
    }
    if (s == NodeStatus::kIdle) fail("a child returned IDLE");
    if (s == NodeStatus::kSkipped) ++skipped_;
    ++current_;
    if (wake_up && s == NodeStatus::kSuccess && before == NodeStatus::kIdle &&
        current_ < child_count())
      return NodeStatus::kRunning;
  }
  const bool all_skipped = skipped_ == child_count();
  reset_children();
  current_ = 0;
  skipped_ = 0;
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

// Every tick starts again from the first child, so conditions are re-checked while a
// later child runs. When a child is RUNNING, every other child is halted (4.x, and 3.8
// from 3.8.7 on: tests/executor/conformance/v3_reactive_*).
NodeStatus ReactiveControlNode::tick() {
  const NodeStatus go_on = other_outcome(stop_on_);
  bool all_skipped = true;
  set_status(NodeStatus::kRunning);
  for (std::size_t i = resume_index(); i < child_count(); ++i) {
    const NodeStatus s = child(i).execute_tick();
    if (suspended()) {
      suspend_at(i);
      return NodeStatus::kRunning;
    }
    all_skipped = all_skipped && s == NodeStatus::kSkipped;
    if (s == NodeStatus::kRunning) {
      for (std::size_t k = 0; k < child_count(); ++k) {
        if (k != i) halt_child(k);
      }
      return s;
    }
    if (s == stop_on_) {
      reset_children();
      return s;
    }
    if (s == NodeStatus::kIdle) fail("a child returned IDLE");
    // The skipped child is reset, so that it can be skipped (or run) again.
    if (s == NodeStatus::kSkipped) halt_child(i);
  }
  reset_children();
  return all_skipped ? NodeStatus::kSkipped : go_on;
}

}  // namespace tandem::executor
