#pragma once
// The custom nodes of ROS2-TMS for Construction, with its semantics: flag reader and
// writer on the Global Blackboard, ConditionalExpression, KeepRunningUntilFlgup,
// SetLocalBlackboard, WaitForClick.

#include <memory>

#include "executor/tree_node.hpp"

namespace tandem::executor {
class NodeRegistry;
}  // namespace tandem::executor

namespace tandem::executor::ros2tms {

struct ConditionalExpression;  // executor/ros2tms/conditional_expression.hpp

/// BlackboardValueReaderMongo(mongo_record_name, mongo_param_name, output_port):
/// copies the flag into the local key named by output_port. Returns at once:
/// SUCCESS, or FAILURE when the flag does not exist.
class FlagReaderNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
};

/// MongoValueWriter(input_value, mongo_record_name, mongo_param_name): writes the value,
/// typed as MongoValueWriter types it. A write the site refuses fails the node.
class FlagWriterNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
};

/// ConditionalExpression(conditional_expression): `A == true and B != 3 or C < 2.5`
/// over local keys; a missing key reads as "".
class ConditionalExpressionNode final : public TreeNode {
 public:
  explicit ConditionalExpressionNode(NodeConfig config);
  ~ConditionalExpressionNode() override;

 protected:
  NodeStatus tick() override;

 private:
  std::unique_ptr<ConditionalExpression> expr_;
};

/// KeepRunningUntilFlgup(key): re-runs the child each time it completes until the
/// local key is true, then succeeds.
class KeepRunningUntilFlgupNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

/// SetLocalBlackboard(value, output_key): local key named by output_key := value.
class SetLocalBlackboardNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
};

/// WaitForClick(button_info, window_title): a human gate, decided by the HumanGate.
class WaitForClickNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  NodeStatus tick() override;
};

/// "GLOBAL_BLACKBOARD"/name -> name; other records keep "record/name".
[[nodiscard]] std::string flag_key(const std::string& record, const std::string& param);

/// Registers the family in `registry`: the nodes above under their ROS2-TMS IDs (and
/// the paper's DBReader/DBWriter), and LeafNodeZx200/LeafNodeMst110cr on the machine
/// action node.
void add_nodes(NodeRegistry& registry);

}  // namespace tandem::executor::ros2tms
