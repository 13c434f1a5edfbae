// BlackboardValueReaderMongo and MongoValueWriter: the flags of the Global Blackboard
// under ROS2-TMS record and parameter names.

#include "executor/global_blackboard.hpp"
#include "executor/ros2tms/log_stamp.hpp"
#include "executor/ros2tms/ros2tms_nodes.hpp"
#include "executor/services.hpp"

namespace tandem::executor::ros2tms {
namespace {

ExecutorServices& services_of(const TreeNode& node, const TreeContext& context) {
  if (context.services == nullptr || context.services->flags == nullptr) {
    throw RuntimeError(node.path() + ": no Global Blackboard is connected to this tree");
  }
  return *context.services;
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
  const Value value = common::parse_flag_value(input_string("input_value"));
  if (auto refusal = s.flags->write(key, value, s.writer, now())) {
    s.log.push_back(log_stamp(now()) + " " + path() + ": write refused: " + *refusal);
    return NodeStatus::kFailure;
  }
  return NodeStatus::kSuccess;
}

}  // namespace tandem::executor::ros2tms
