#pragma once
// Stateful actions that drive a machine: look the record up in the site database,
// send the command to the hal::Machine bound to model_name, stay RUNNING until it
// ends, cancel it when halted. Registered as ROS2-TMS's LeafNodeZx200 and
// LeafNodeMst110cr (model_name, record_name, subtask_name) and as the native
// MachineCommand (model_name, record_name, command, plan_only).

#include <optional>
#include <string>
#include <string_view>

#include "executor/tree_node.hpp"
#include "hal/machine.hpp"

namespace tandem::executor {

/// What a subtask does: the command it sends and whether it only plans.
struct SubtaskSpec {
  std::string_view name;
  std::string_view command;  ///< hal::command_name of the command it sends
  bool plan_only = false;
};

/// Every ROS2-TMS subtask name this executor maps, including all of those in the
/// authors' trees.
[[nodiscard]] const std::vector<SubtaskSpec>& ros2tms_subtasks();
[[nodiscard]] const SubtaskSpec* find_subtask(std::string_view name);

class MachineActionNode final : public TreeNode {
 public:
  /// `ros2tms`: ports model_name, record_name, subtask_name; else the native ports.
  /// Throws std::invalid_argument for an unknown literal subtask or command.
  MachineActionNode(NodeConfig config, bool ros2tms);

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  [[nodiscard]] NodeStatus start();
  void log(const std::string& event) const;
  bool ros2tms_;
  hal::Machine* machine_ = nullptr;
  std::optional<hal::CommandId> command_;
};

}  // namespace tandem::executor
