// WaitForClick: ROS2-TMS's human gate, decided by the tree's HumanGate.

#include "executor/ros2tms/log_stamp.hpp"
#include "executor/ros2tms/ros2tms_nodes.hpp"
#include "executor/services.hpp"

namespace tandem::executor::ros2tms {

NodeStatus WaitForClickNode::tick() {
  const std::string button = input_string("button_info");
  const std::string title = input_string("window_title");
  ExecutorServices* s = context().services;
  if (s == nullptr || s->gate == nullptr) {
    fail("WaitForClick needs a human gate (rehearsal confirms by itself)");
  }
  const bool go = s->gate->confirm(button, title);
  s->log.push_back(log_stamp(now()) + " " + path() + ": " + (go ? "confirmed" : "declined") + " '" +
                   button + "'");
  return go ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

}  // namespace tandem::executor::ros2tms
