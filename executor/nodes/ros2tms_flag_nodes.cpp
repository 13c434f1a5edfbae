#include <cstdio>

#include "executor/global_blackboard.hpp"
#include "executor/nodes/ros2tms_nodes.hpp"
#include "executor/services.hpp"

namespace tandem::executor {
namespace {

ExecutorServices& services_of(const TreeNode& node, const TreeContext& context) {
  if (context.services == nullptr || context.services->flags == nullptr) {
    throw RuntimeError(node.path() + ": no Global Blackboard is connected to this tree");
  }
  return *context.services;
}

std::string stamp(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", t);
  return buffer;
}

}  // namespace

std::string flag_key(const std::string& record, const std::string& param) {
  return record.empty() || record == "GLOBAL_BLACKBOARD" ? param : record + "/" + param;
}

NodeStatus FlagReaderNode::tick() {
  ExecutorServices& s = services_of(*this, context());
  const std::string key =
      flag_key(input_string("mongo_record_name"), input_string("mongo_param_name"));
  const auto record = s.flags->read(key);
  if (!record) return NodeStatus::kFailure;
  // output_port names the local key (ROS2-TMS writes the bare name; {key} works too).
  set_output("output_port", record->value);
  return NodeStatus::kSuccess;
}

NodeStatus FlagWriterNode::tick() {
  ExecutorServices& s = services_of(*this, context());
  const std::string key =
      flag_key(input_string("mongo_record_name"), input_string("mongo_param_name"));
  const Value value = site::parse_flag_value(input_string("input_value"));
  if (auto refusal = s.flags->write(key, value, s.writer, now())) {
    s.log.push_back(stamp(now()) + " " + path() + ": write refused: " + *refusal);
    return NodeStatus::kFailure;
  }
  return NodeStatus::kSuccess;
}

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
  set_output("output_key", site::parse_flag_value(input_string("value")));
  return NodeStatus::kSuccess;
}

NodeStatus WaitForClickNode::tick() {
  const std::string button = input_string("button_info");
  const std::string title = input_string("window_title");
  ExecutorServices* s = context().services;
  if (s == nullptr || s->gate == nullptr) {
    fail("WaitForClick needs a human gate (rehearsal confirms by itself)");
  }
  const bool go = s->gate->confirm(button, title);
  s->log.push_back(stamp(now()) + " " + path() + ": " + (go ? "confirmed" : "declined") + " '" +
                   button + "'");
  return go ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

}  // namespace tandem::executor
