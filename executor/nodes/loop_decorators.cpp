// Repeat and RetryUntilSuccessful: the decorators whose semantics differ between
// BehaviorTree.CPP 3.8 and 4.x (DESIGN.md, "Two semantics that decide whether real
// trees work").
//
// 4.x: after a child that completes synchronously (it was IDLE before this tick), the
// loop yields RUNNING instead of ticking it again in the same tick.
// 3.8: the loop goes on inside the tick. With a finite count that is an immediate
// retry; with -1 it is a blocking wait, which here suspends the whole tick so that
// simulated time can pass and the next tick polls again from this node.

#include "executor/nodes/decorator_nodes.hpp"

namespace tandem::executor {
namespace {

// 3.8 retries a finite count inside one tick. Past this many in one tick the loop
// yields like the -1 case instead, so that a tree with an absurd count cannot hang
// the simulation (BehaviorTree.CPP 3.8 would spin there).
constexpr int kMaxInTickLoops = 1000;

}  // namespace

NodeStatus RetryNode::tick() {
  const std::int64_t max = input_integer("num_attempts");
  const bool v38 = context().dialect == Dialect::kRos2Tms;
  set_status(NodeStatus::kRunning);
  for (int loops = 1; tries_ < max || max == -1; ++loops) {
    const NodeStatus before = child().status();
    const NodeStatus s = child().execute_tick();
    if (suspended()) return NodeStatus::kRunning;
    switch (s) {
      case NodeStatus::kSuccess:
        tries_ = 0;
        reset_child();
        return s;
      case NodeStatus::kFailure: {
        ++tries_;
        reset_child();
        const bool again = tries_ < max || max == -1;
        if (!again) break;
        if (v38 && (max == -1 || loops >= kMaxInTickLoops)) {
          context().suspended_at = this;
          return NodeStatus::kRunning;
        }
        if (!v38 && before == NodeStatus::kIdle) return NodeStatus::kRunning;
        break;
      }
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kSkipped:
        return s;
      case NodeStatus::kIdle:
        fail("the child returned IDLE");
    }
  }
  tries_ = 0;
  return NodeStatus::kFailure;
}

void RetryNode::halt() {
  tries_ = 0;
  DecoratorNode::halt();
}

NodeStatus RepeatNode::tick() {
  const std::int64_t cycles = input_integer("num_cycles");
  const bool v38 = context().dialect == Dialect::kRos2Tms;
  set_status(NodeStatus::kRunning);
  for (int loops = 1; count_ < cycles || cycles == -1; ++loops) {
    const NodeStatus before = child().status();
    const NodeStatus s = child().execute_tick();
    if (suspended()) return NodeStatus::kRunning;
    switch (s) {
      case NodeStatus::kSuccess: {
        ++count_;
        reset_child();
        const bool again = count_ < cycles || cycles == -1;
        if (!again) break;
        if (v38 && (cycles == -1 || loops >= kMaxInTickLoops)) {
          context().suspended_at = this;
          return NodeStatus::kRunning;
        }
        if (!v38 && before == NodeStatus::kIdle) return NodeStatus::kRunning;
        break;
      }
      case NodeStatus::kFailure:
        count_ = 0;
        reset_child();
        return s;
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kSkipped:
        return s;  // the counter is kept, as in BehaviorTree.CPP
      case NodeStatus::kIdle:
        fail("the child returned IDLE");
    }
  }
  count_ = 0;
  return NodeStatus::kSuccess;
}

void RepeatNode::halt() {
  count_ = 0;
  DecoratorNode::halt();
}

}  // namespace tandem::executor
