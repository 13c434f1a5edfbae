#include <algorithm>

#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {

// A negative threshold counts from the number of children: -1 means all of them.
std::size_t ParallelNode::threshold(std::int64_t value) const {
  if (value >= 0) return static_cast<std::size_t>(value);
  const std::int64_t n = static_cast<std::int64_t>(child_count()) + value + 1;
  return static_cast<std::size_t>(std::max<std::int64_t>(n, 0));
}

void ParallelNode::clear() {
  completed_.clear();
  successes_ = 0;
  failures_ = 0;
}

NodeStatus ParallelNode::tick() {
  // BehaviorTree.CPP 3.x names the counts success_threshold and failure_threshold.
  const auto& ports = config().ports;
  const std::int64_t success_value =
      input_integer(ports.count("success_threshold") ? "success_threshold" : "success_count");
  const std::int64_t failure_value =
      input_integer(ports.count("failure_threshold") ? "failure_threshold" : "failure_count");
  const std::size_t need_success = threshold(success_value);
  const std::size_t need_failure = threshold(failure_value);
  if (child_count() < need_success) fail("fewer children than success_count: can never succeed");
  if (child_count() < need_failure) fail("fewer children than failure_count: can never fail");
  // 3.8's Parallel takes RUNNING from what it returns, after its children's changes.
  if (context().dialect != Dialect::kRos2Tms) set_status(NodeStatus::kRunning);
  // Skipped children are counted in this tick only, as BehaviorTree.CPP 4.10 does.
  std::size_t skipped = 0;
  for (std::size_t i = resume_index(); i < child_count(); ++i) {
    if (completed_.count(i) == 0) {
      const NodeStatus s = child(i).execute_tick();
      if (suspended()) {
        suspend_at(i);
        return NodeStatus::kRunning;
      }
      switch (s) {
        case NodeStatus::kSkipped:
          ++skipped;
          break;
        case NodeStatus::kSuccess:
          completed_.insert(i);
          ++successes_;
          break;
        case NodeStatus::kFailure:
          completed_.insert(i);
          ++failures_;
          break;
        case NodeStatus::kRunning:
          break;
        case NodeStatus::kIdle:
          fail("a child returned IDLE");
      }
    }
    if (successes_ >= need_success || (success_value < 0 && successes_ + skipped >= need_success)) {
      clear();
      reset_children();
      return NodeStatus::kSuccess;
    }
    if (child_count() - failures_ < need_success || failures_ == need_failure) {
      clear();
      reset_children();
      return NodeStatus::kFailure;
    }
  }
  return skipped == child_count() ? NodeStatus::kSkipped : NodeStatus::kRunning;
}

void ParallelNode::halt() {
  clear();
  ResumableControl::halt();
}

NodeStatus ParallelAllNode::tick() {
  const std::int64_t max_failures = input_integer("max_failures");
  const std::int64_t n = static_cast<std::int64_t>(child_count());
  const std::size_t failure_threshold = static_cast<std::size_t>(
      max_failures < 0 ? std::max<std::int64_t>(n + max_failures + 1, 0) : max_failures);
  set_status(NodeStatus::kRunning);
  std::size_t skipped = 0;
  for (std::size_t i = resume_index(); i < child_count(); ++i) {
    if (completed_.count(i) != 0) continue;
    const NodeStatus s = child(i).execute_tick();
    if (suspended()) {
      suspend_at(i);
      return NodeStatus::kRunning;
    }
    switch (s) {
      case NodeStatus::kSuccess:
        completed_.insert(i);
        break;
      case NodeStatus::kFailure:
        completed_.insert(i);
        ++failures_;
        break;
      case NodeStatus::kSkipped:
        ++skipped;
        break;
      case NodeStatus::kRunning:
        break;
      case NodeStatus::kIdle:
        fail("a child returned IDLE");
    }
  }
  if (skipped == child_count()) return NodeStatus::kSkipped;
  if (skipped + completed_.size() >= child_count()) {
    reset_children();
    completed_.clear();
    const NodeStatus result =
        failures_ >= failure_threshold ? NodeStatus::kFailure : NodeStatus::kSuccess;
    failures_ = 0;
    return result;
  }
  return NodeStatus::kRunning;
}

void ParallelAllNode::halt() {
  completed_.clear();
  failures_ = 0;
  ResumableControl::halt();
}

}  // namespace tandem::executor
