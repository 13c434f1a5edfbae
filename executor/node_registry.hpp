#pragma once
// Which node IDs exist, with their ports, child counts and descriptions (the node
// catalog), and how to build each one.

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "executor/tree_node.hpp"

namespace tandem::executor {

struct NodeManifest {
  std::string id;
  NodeKind kind = NodeKind::kAction;
  std::vector<PortInfo> ports;
  std::string description;
  int min_children = 0;
  int max_children = 0;  ///< -1: any number
  std::function<std::unique_ptr<TreeNode>(NodeConfig)> create;
};

class NodeRegistry {
 public:
  /// Throws std::logic_error for a duplicate ID.
  void add(NodeManifest manifest);
  [[nodiscard]] const NodeManifest* find(std::string_view id) const;
  [[nodiscard]] const std::vector<NodeManifest>& all() const { return manifests_; }
  [[nodiscard]] std::vector<std::string> ids() const;

 private:
  std::vector<NodeManifest> manifests_;
};

/// Every built-in node: BehaviorTree.CPP's standard library, ROS2-TMS for
/// Construction's custom nodes, the paper's DBReader/DBWriter, machine actions and
/// TestAction.
[[nodiscard]] const NodeRegistry& builtin_registry();

}  // namespace tandem::executor
