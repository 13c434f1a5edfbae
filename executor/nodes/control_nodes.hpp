#pragma once
// Control nodes with BehaviorTree.CPP 4.x semantics (3.8 where a ROS2-TMS tree needs
// it). Each one's tick() lives in its own file.

#include <set>

#include "executor/tree_node.hpp"

namespace tandem::executor {

/// A control node that can be suspended inside a child by a 3.8 blocking wait and
/// must resume at that child on the next tick, skipping the ones before it.
class ResumableControl : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  /// The index to start this tick at (0 normally), clearing the remembered one.
  std::size_t resume_index() {
    const std::size_t i = resume_ < 0 ? 0 : static_cast<std::size_t>(resume_);
    resume_ = -1;
    return i;
  }
  void suspend_at(std::size_t i) { resume_ = static_cast<int>(i); }
  void halt() override {
    resume_ = -1;
    ControlNode::halt();
  }

 private:
  int resume_ = -1;
};

/// Sequence (stop_on = FAILURE) and Fallback (stop_on = SUCCESS): tick children in
/// order; the first child that returns stop_on ends the node with it and restarts it
/// from the first child next time; when every child returned the other outcome, the
/// node returns that.
///
/// AsyncSequence and AsyncFallback (`async`): after a child that started and completed
/// within one tick, with more children to go, the node returns RUNNING and goes on at
/// the next tick, so that it can be halted between children (BehaviorTree.CPP's
/// wake-up rule: one synchronous child per tick when ticked once at a time).
class OrderedControlNode final : public ControlNode {
 public:
  OrderedControlNode(NodeConfig config, NodeStatus stop_on, bool async = false)
      : ControlNode(std::move(config)), stop_on_(stop_on), async_(async) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  NodeStatus stop_on_;
  bool async_;
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

class SequenceWithMemoryNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;

 private:
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

/// ReactiveSequence (stop_on = FAILURE) and ReactiveFallback (stop_on = SUCCESS):
/// every tick starts again from the first child.
class ReactiveControlNode final : public ResumableControl {
 public:
  ReactiveControlNode(NodeConfig config, NodeStatus stop_on)
      : ResumableControl(std::move(config)), stop_on_(stop_on) {}

 protected:
  NodeStatus tick() override;

 private:
  NodeStatus stop_on_;
};

/// Parallel(success_count, failure_count); v3: success_threshold, failure_threshold.
class ParallelNode final : public ResumableControl {
 public:
  using ResumableControl::ResumableControl;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  [[nodiscard]] std::size_t threshold(std::int64_t value) const;
  void clear();
  std::set<std::size_t> completed_;
  std::size_t successes_ = 0, failures_ = 0;
};

/// ParallelAll(max_failures): ticks every child to completion.
class ParallelAllNode final : public ResumableControl {
 public:
  using ResumableControl::ResumableControl;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::set<std::size_t> completed_;
  std::size_t failures_ = 0;
};

class IfThenElseNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t branch_ = 0;
};

class WhileDoElseNode final : public ResumableControl {
 public:
  using ResumableControl::ResumableControl;

 protected:
  NodeStatus tick() override;
};

/// Switch2 .. Switch6: ticks the child whose case_N equals `variable` (as text, else
/// as integers, else as numbers within float precision, enums by their value), else the
/// last child (the default); a child that stops being chosen is halted.
class SwitchNode final : public ControlNode {
 public:
  SwitchNode(NodeConfig config, std::size_t cases)
      : ControlNode(std::move(config)), cases_(cases) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  [[nodiscard]] std::size_t chosen() const;
  std::size_t cases_;
  int running_ = -1;
};

/// TryCatch: the children but the last run as a Sequence (the try block); if one fails,
/// the last child (the catch block) runs to completion and the node fails. With
/// catch_on_halt, halting the try block runs the catch block once.
class TryCatchNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
  bool in_catch_ = false;
};

}  // namespace tandem::executor
