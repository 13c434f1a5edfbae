// The manifests of ROS2-TMS for Construction's nodes, as its trees name them.

#include "executor/manifest_helpers.hpp"
#include "executor/node_registry.hpp"
#include "executor/nodes/machine_action_node.hpp"
#include "executor/ros2tms/ros2tms_nodes.hpp"

namespace tandem::executor::ros2tms {

void add_nodes(NodeRegistry& r) {
  using manifest::in;
  using manifest::inout;
  using manifest::make;
  const auto leaf = [&](std::string id, std::string description, auto factory,
                        std::vector<PortInfo> ports = {}) {
    r.add({std::move(id), NodeKind::kAction, std::move(ports), std::move(description), 0, 0,
           std::move(factory)});
  };
  r.add({"KeepRunningUntilFlgup",
         NodeKind::kDecorator,
         {in("key", "std::string", "Local blackboard key")},
         "ROS2-TMS: re-runs the child until the local key is true, then succeeds.",
         1,
         1,
         make<KeepRunningUntilFlgupNode>()});

  const std::vector<PortInfo> reader = {
      in("mongo_record_name", "std::string", "Record holding the flag", "GLOBAL_BLACKBOARD"),
      in("mongo_param_name", "std::string", "Flag name"),
      in("output_port", "std::string", "Local blackboard key to copy the flag to")};
  const std::vector<PortInfo> writer = {
      in("input_value", "std::string", "Value; typed as true/false, double with '.', int, text"),
      in("mongo_record_name", "std::string", "Record holding the flag", "GLOBAL_BLACKBOARD"),
      in("mongo_param_name", "std::string", "Flag name")};
  leaf("BlackboardValueReaderMongo",
       "ROS2-TMS: copies a Global Blackboard flag to the local blackboard; FAILURE if missing.",
       make<FlagReaderNode>(), reader);
  leaf("DBReader", "The paper's name for BlackboardValueReaderMongo.", make<FlagReaderNode>(),
       reader);
  leaf("MongoValueWriter",
       "ROS2-TMS: writes a flag to the Global Blackboard; FAILURE if the site refuses it.",
       make<FlagWriterNode>(), writer);
  leaf("DBWriter", "The paper's name for MongoValueWriter.", make<FlagWriterNode>(), writer);
  // ROS2-TMS registers ConditionalExpression as an Action.
  leaf("ConditionalExpression",
       "ROS2-TMS: evaluates `A == true and B != 3 ...` over local keys (missing reads as \"\").",
       make<ConditionalExpressionNode>(),
       {in("conditional_expression", "std::string", "Expression with and/or and comparisons")});
  leaf("SetLocalBlackboard", "ROS2-TMS: local key output_key := value.",
       make<SetLocalBlackboardNode>(),
       {in("value", "std::string", "Value"),
        inout("output_key", "std::string", "Local key (name or {key})")});
  leaf("WaitForClick", "ROS2-TMS human gate: confirmed by the operator (by itself in rehearsal).",
       make<WaitForClickNode>(),
       {in("button_info", "std::string", "Button label", ""),
        in("window_title", "std::string", "Window title", "")});

  const std::vector<PortInfo> leaf_ports = {
      in("model_name", "std::string", "Machine model_name (zx200, mst110cr_2)"),
      inout("record_name", "std::string", "Parameter record in the site database"),
      inout("subtask_name", "std::string", "ROS2-TMS subtask")};
  leaf("LeafNodeZx200", "ROS2-TMS: runs a ZX200 subtask on its record.",
       make<MachineActionNode>(true), leaf_ports);
  leaf("LeafNodeMst110cr", "ROS2-TMS: runs an MST110CR subtask on its record.",
       make<MachineActionNode>(true), leaf_ports);
}

}  // namespace tandem::executor::ros2tms
