// ConditionalExpression: the gate node of ROS2-TMS for Construction. Its text is
// parsed once at load by the shared grammar (conditional_expression.hpp).

#include "executor/ros2tms/conditional_expression.hpp"
#include "executor/ros2tms/ros2tms_nodes.hpp"
#include "executor/script.hpp"

namespace tandem::executor::ros2tms {

ConditionalExpressionNode::ConditionalExpressionNode(NodeConfig config)
    : TreeNode(std::move(config)) {
  const std::string text = input_string("conditional_expression");
  try {
    expr_ = std::make_unique<ConditionalExpression>(parse_conditional_expression(text));
  } catch (const std::invalid_argument& e) {
    throw ScriptError(0, "conditional_expression '" + text + "': " + e.what());
  }
}

ConditionalExpressionNode::~ConditionalExpressionNode() = default;

NodeStatus ConditionalExpressionNode::tick() {
  return holds(*expr_, blackboard()) ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

}  // namespace tandem::executor::ros2tms
