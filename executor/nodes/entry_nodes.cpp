// The nodes that look at a blackboard entry rather than its value: UnsetBlackboard,
// WasEntryUpdated, SkipUnlessUpdated and WaitValueUpdate (BehaviorTree.CPP 4.10's
// unset_blackboard_node.h, updated_action.cpp, updated_decorator.cpp).

#include <utility>

#include "executor/nodes/decorator_nodes.hpp"
#include "executor/nodes/leaf_nodes.hpp"

namespace tandem::executor {

std::string entry_key_of(const NodeConfig& config, const std::string& port) {
  const auto it = config.ports.find(port);
  const std::string text = it == config.ports.end() ? std::string() : it->second;
  if (text.size() >= 2 && text.front() == '{' && text.back() == '}')
    return text.substr(1, text.size() - 2);
  return text;
}

NodeStatus UnsetBlackboardNode::tick() {
  blackboard().unset(input_string("key"));
  return NodeStatus::kSuccess;
}

WasEntryUpdatedNode::WasEntryUpdatedNode(NodeConfig config)
    : TreeNode(std::move(config)), key_(entry_key_of(this->config(), "entry")) {}

NodeStatus WasEntryUpdatedNode::tick() {
  const std::optional<std::uint64_t> now = blackboard().sequence(key_);
  if (!now) return NodeStatus::kFailure;
  const std::uint64_t before = std::exchange(seen_, *now);
  return before != *now ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

EntryUpdatedDecorator::EntryUpdatedDecorator(NodeConfig config, NodeStatus if_not_updated)
    : DecoratorNode(std::move(config)),
      key_(entry_key_of(this->config(), "entry")),
      if_not_updated_(if_not_updated) {}

// Like BehaviorTree.CPP's, it sets no status of its own before the child's: what it
// returns is the child's, or `if_not_updated`.
NodeStatus EntryUpdatedDecorator::tick() {
  if (!child_running_) {
    const std::optional<std::uint64_t> now = blackboard().sequence(key_);
    if (!now) return if_not_updated_;
    const std::uint64_t before = std::exchange(seen_, *now);
    if (before == *now) return if_not_updated_;
  }
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  child_running_ = s == NodeStatus::kRunning;
  return s;
}

void EntryUpdatedDecorator::halt() {
  child_running_ = false;
  DecoratorNode::halt();
}

}  // namespace tandem::executor
