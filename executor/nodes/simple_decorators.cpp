// Inverter, ForceSuccess/ForceFailure, KeepRunningUntilFailure, RunOnce, Precondition,
// SubTree: decorators without timing or loops.

#include "executor/nodes/decorator_nodes.hpp"

namespace tandem::executor {

std::optional<NodeStatus> parse_node_status(std::string_view text) {
  for (NodeStatus s : {NodeStatus::kIdle, NodeStatus::kRunning, NodeStatus::kSuccess,
                       NodeStatus::kFailure, NodeStatus::kSkipped}) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

NodeStatus InverterNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (s == NodeStatus::kSuccess || s == NodeStatus::kFailure) {
    reset_child();
    return s == NodeStatus::kSuccess ? NodeStatus::kFailure : NodeStatus::kSuccess;
  }
  return s;
}

NodeStatus ForceStatusNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (is_completed(s)) {
    reset_child();
    return forced_;
  }
  return s;
}

NodeStatus KeepRunningUntilFailureNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (s == NodeStatus::kSuccess) {
    reset_child();
    return NodeStatus::kRunning;
  }
  if (s == NodeStatus::kFailure) reset_child();
  return s;
}

NodeStatus RunOnceNode::tick() {
  if (result_) return input_bool("then_skip") ? NodeStatus::kSkipped : *result_;
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (is_completed(s)) {
    result_ = s;
    reset_child();
  }
  return s;
}

PreconditionNode::PreconditionNode(NodeConfig config) : DecoratorNode(std::move(config)) {
  condition_ = Script::parse(input_string("if"));
}

// As BehaviorTree.CPP 4.10's: its status follows the child's (no RUNNING of its own
// first). Unlike 4.10, a halt makes the next start check the script again (4.10 keeps
// its "children running" mark through a halt and would skip the check).
NodeStatus PreconditionNode::tick() {
  const std::string otherwise = input_string("else");
  const auto else_status = parse_node_status(otherwise);
  if (!else_status) fail("port 'else' must be a status name, found '" + otherwise + "'");
  if (!child_running_) {
    bool holds = false;
    try {
      holds = condition_.evaluate_bool(blackboard(), context().enums);
    } catch (const ScriptError& e) {
      fail(std::string("script in 'if': ") + e.what());
    }
    if (!holds) return *else_status;
    child_running_ = true;
  }
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (is_completed(s)) {
    reset_child();
    child_running_ = false;
  }
  return s;
}

void PreconditionNode::halt() {
  child_running_ = false;
  DecoratorNode::halt();
}

NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::kIdle) set_status(NodeStatus::kRunning);
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (is_completed(s)) reset_child();
  return s;
}

}  // namespace tandem::executor
