#include "executor/node_status.hpp"

namespace tandem::executor {

std::string_view to_string(NodeStatus status) {
  switch (status) {
    case NodeStatus::kIdle:
      return "IDLE";
    case NodeStatus::kRunning:
      return "RUNNING";
    case NodeStatus::kSuccess:
      return "SUCCESS";
    case NodeStatus::kFailure:
      return "FAILURE";
    case NodeStatus::kSkipped:
      return "SKIPPED";
  }
  return "?";
}

std::string_view to_string(NodeKind kind) {
  switch (kind) {
    case NodeKind::kAction:
      return "Action";
    case NodeKind::kCondition:
      return "Condition";
    case NodeKind::kControl:
      return "Control";
    case NodeKind::kDecorator:
      return "Decorator";
    case NodeKind::kSubTree:
      return "SubTree";
  }
  return "?";
}

std::string_view to_string(Dialect dialect) {
  return dialect == Dialect::kBtcpp4 ? "btcpp4" : "ros2-tms";
}

}  // namespace tandem::executor
