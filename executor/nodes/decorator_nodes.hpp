#pragma once
// Decorator nodes with BehaviorTree.CPP 4.x semantics (3.8 for ROS2-TMS trees where
// the two differ: RetryUntilSuccessful and Repeat loop inside the tick in 3.8).

#include <deque>
#include <optional>

#include "executor/tree_node.hpp"

namespace tandem::executor {

class InverterNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

/// ForceSuccess (forced = SUCCESS) and ForceFailure (forced = FAILURE).
class ForceStatusNode final : public DecoratorNode {
 public:
  ForceStatusNode(NodeConfig config, NodeStatus forced)
      : DecoratorNode(std::move(config)), forced_(forced) {}

 protected:
  NodeStatus tick() override;

 private:
  NodeStatus forced_;
};

class RepeatNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::int64_t count_ = 0;
};

class RetryNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::int64_t tries_ = 0;
};

class KeepRunningUntilFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

/// Timeout(msec): halts a child still running after msec of clock time; FAILURE.
class TimeoutNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::optional<double> deadline_;
};

/// Delay(delay_msec): waits on the clock, then ticks the child.
class DelayNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::optional<double> ready_at_;
};

class RunOnceNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;

 private:
  std::optional<NodeStatus> result_;
};

/// Precondition(if, else): when the script holds, ticks the child until it completes
/// (the script is not checked again meanwhile, as in BehaviorTree.CPP 4.10); else
/// returns `else`.
class PreconditionNode final : public DecoratorNode {
 public:
  explicit PreconditionNode(NodeConfig config);

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  Script condition_;
  bool child_running_ = false;
};

/// The root of an included BehaviorTree, on its own (remapped) blackboard.
class SubTreeNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

/// SkipUnlessUpdated (`if_not_updated` SKIPPED) and WaitValueUpdate (RUNNING): ticks the
/// child when the entry was set since the node last looked, and keeps ticking a child
/// that runs; otherwise returns `if_not_updated` without ticking it.
class EntryUpdatedDecorator final : public DecoratorNode {
 public:
  EntryUpdatedDecorator(NodeConfig config, NodeStatus if_not_updated);

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::string key_;
  std::uint64_t seen_ = 0;
  bool child_running_ = false;
  NodeStatus if_not_updated_;
};

/// LoopInt, LoopBool, LoopDouble, LoopString: pops the next element of `queue` (a
/// literal "1;2;3", or a blackboard entry holding such text, read when the node starts)
/// into `value` and ticks the child with it, until the queue is empty (then
/// `if_empty`) or the child fails.
class LoopNode final : public DecoratorNode {
 public:
  enum class Element { kInt, kBool, kDouble, kString };
  LoopNode(NodeConfig config, Element element)
      : DecoratorNode(std::move(config)), element_(element) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  [[nodiscard]] Value element_of(std::string_view text) const;
  Element element_;
  std::deque<Value> queue_;
  bool child_running_ = false;
};

/// BehaviorTree.CPP 3.8's BlackboardCheckInt, -Double, -String, -Bool: ticks the child
/// while value_A equals value_B (read as that type; doubles within a float's epsilon),
/// else halts a running child and returns return_on_mismatch (FAILURE by default).
class BlackboardCheckNode final : public DecoratorNode {
 public:
  enum class Type { kInt, kDouble, kString, kBool };
  BlackboardCheckNode(NodeConfig config, Type type)
      : DecoratorNode(std::move(config)), type_(type) {}

 protected:
  NodeStatus tick() override;

 private:
  [[nodiscard]] bool values_match() const;
  Type type_;
};

/// NodeStatus from "SUCCESS", "FAILURE", "RUNNING", "SKIPPED", "IDLE"; nullopt otherwise.
[[nodiscard]] std::optional<NodeStatus> parse_node_status(std::string_view text);

}  // namespace tandem::executor
