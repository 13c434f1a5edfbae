#pragma once
// A loaded behavior tree: owns its nodes and blackboards; ticks like
// BehaviorTree.CPP's Tree::tickExactlyOnce.

#include <memory>
#include <string>
#include <vector>

#include "executor/blackboard.hpp"
#include "executor/tree_node.hpp"

namespace tandem::executor {

class Tree {
 public:
  /// One tick of the root. A completed root is reset to IDLE afterwards, so the next
  /// tick starts the tree again (as BehaviorTree.CPP does).
  NodeStatus tick();
  /// Halts every running node.
  void halt();

  [[nodiscard]] TreeNode& root() const { return *root_; }
  /// Every node in pre-order; nodes()[i]->uid() == i + 1.
  [[nodiscard]] const std::vector<TreeNode*>& nodes() const { return preorder_; }
  [[nodiscard]] Blackboard& blackboard() const { return *blackboards_.front(); }
  [[nodiscard]] TreeContext& context() const { return *context_; }
  [[nodiscard]] Dialect dialect() const { return context_->dialect; }
  [[nodiscard]] const std::string& main_tree_id() const { return main_tree_id_; }
  /// Whether a 3.8 blocking wait holds the tree inside its last tick.
  [[nodiscard]] bool waiting() const { return context_->suspended_at != nullptr; }

 private:
  friend class TreeBuilder;
  Tree() = default;

  std::unique_ptr<TreeContext> context_;
  std::vector<std::unique_ptr<Blackboard>> blackboards_;  // [0] is the root's
  std::vector<std::unique_ptr<TreeNode>> owned_;
  std::vector<TreeNode*> preorder_;
  TreeNode* root_ = nullptr;
  std::string main_tree_id_;
};

}  // namespace tandem::executor
