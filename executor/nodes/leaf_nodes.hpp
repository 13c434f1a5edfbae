#pragma once
// Built-in leaves: AlwaysSuccess/AlwaysFailure, Script, ScriptCondition,
// SetBlackboard, Sleep, and TestAction (the substitute used to check semantics
// against BehaviorTree.CPP trace for trace).

#include <optional>

#include "executor/tree_node.hpp"

namespace tandem::executor {

class ConstantNode final : public TreeNode {
 public:
  ConstantNode(NodeConfig config, NodeStatus result)
      : TreeNode(std::move(config)), result_(result) {}

 protected:
  NodeStatus tick() override { return result_; }

 private:
  NodeStatus result_;
};

/// Script(code) runs the code and succeeds; ScriptCondition(code) succeeds when the
/// code evaluates to true.
class ScriptNode final : public TreeNode {
 public:
  ScriptNode(NodeConfig config, bool condition);

 protected:
  NodeStatus tick() override;

 private:
  Script script_;
  bool condition_;
};

class SetBlackboardNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
};

/// Sleep(msec): RUNNING until msec of clock time have passed.
class SleepNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
  void halt() override { until_.reset(); }

 private:
  std::optional<double> until_;
};

/// TestAction(running_ticks, result): RUNNING for running_ticks ticks, then result. Its
/// ports are read when it starts, as a StatefulActionNode reads them in onStart.
class TestActionNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
  void halt() override { ticks_ = 0; }

 private:
  std::int64_t ticks_ = 0;
  std::int64_t running_ticks_ = 0;
  NodeStatus result_ = NodeStatus::kSuccess;
};

/// UnsetBlackboard(key): the entry reads as absent until it is set again; SUCCESS.
class UnsetBlackboardNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
};

/// WasEntryUpdated(entry): SUCCESS when the entry was set since this node last looked
/// (or, the first time, ever), FAILURE when not or when it is absent.
class WasEntryUpdatedNode final : public TreeNode {
 public:
  explicit WasEntryUpdatedNode(NodeConfig config);

 protected:
  NodeStatus tick() override;

 private:
  std::string key_;
  std::uint64_t seen_ = 0;
};

/// The blackboard key a port names: `{key}` or the bare text, as BehaviorTree.CPP's
/// entry-updated nodes read their `entry` port.
[[nodiscard]] std::string entry_key_of(const NodeConfig& config, const std::string& port);

}  // namespace tandem::executor
