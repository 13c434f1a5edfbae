// KeepRunningUntilFlgup and SetLocalBlackboard: ROS2-TMS's nodes on the tree's own
// blackboard.

#include "executor/ros2tms/ros2tms_nodes.hpp"

namespace tandem::executor::ros2tms {

NodeStatus KeepRunningUntilFlgupNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child().execute_tick();
  if (suspended() || !is_completed(s)) return NodeStatus::kRunning;
  reset_child();
  const auto flag = blackboard().get(input_string("key"));
  if (flag && to_bool(*flag).value_or(false)) return NodeStatus::kSuccess;
  return NodeStatus::kRunning;
}

NodeStatus SetLocalBlackboardNode::tick() {
  set_output("output_key", common::parse_flag_value(input_string("value")));
  return NodeStatus::kSuccess;
}

}  // namespace tandem::executor::ros2tms
