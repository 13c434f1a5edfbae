#include "executor/nodes/leaf_nodes.hpp"

#include "executor/nodes/decorator_nodes.hpp"

namespace tandem::executor {

ScriptNode::ScriptNode(NodeConfig config, bool condition)
    : TreeNode(std::move(config)), condition_(condition) {
  script_ = Script::parse(input_string("code"));
}

NodeStatus ScriptNode::tick() {
  try {
    if (condition_) {
      return script_.evaluate_bool(blackboard(), context().enums) ? NodeStatus::kSuccess
                                                                  : NodeStatus::kFailure;
    }
    (void)script_.evaluate(blackboard(), context().enums);
  } catch (const ScriptError& e) {
    fail("script '" + script_.source() + "': " + e.what());
  }
  return NodeStatus::kSuccess;
}

NodeStatus SetBlackboardNode::tick() {
  auto value = input("value");
  if (!value) fail("port 'value' has no value");
  // Literal text is typed as BehaviorTree.CPP converts strings: "3" is a number.
  if (const auto* text = std::get_if<std::string>(&*value))
    *value = common::parse_flag_value(*text);
  set_output("output_key", *value);
  return NodeStatus::kSuccess;
}

NodeStatus SleepNode::tick() {
  if (!until_) {
    const double msec = input_number("msec");
    if (msec <= 0) return NodeStatus::kSuccess;
    until_ = now() + msec / 1000.0;
    return NodeStatus::kRunning;
  }
  if (now() < *until_) return NodeStatus::kRunning;
  until_.reset();
  return NodeStatus::kSuccess;
}

NodeStatus TestActionNode::tick() {
  if (status() == NodeStatus::kIdle) {
    running_ticks_ = input_integer("running_ticks");
    const std::string result = input_string("result");
    const auto s = parse_node_status(result);
    if (!s || *s == NodeStatus::kIdle || *s == NodeStatus::kRunning) {
      fail("port 'result' must be SUCCESS, FAILURE or SKIPPED, found '" + result + "'");
    }
    result_ = *s;
    ticks_ = 0;
  }
  if (ticks_ < running_ticks_) {
    ++ticks_;
    return NodeStatus::kRunning;
  }
  ticks_ = 0;
  return result_;
}

}  // namespace tandem::executor
