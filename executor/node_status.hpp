#pragma once
// Node status and node kinds, as BehaviorTree.CPP names them.

#include <string_view>

namespace tandem::executor {

enum class NodeStatus { kIdle, kRunning, kSuccess, kFailure, kSkipped };

/// IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED (BehaviorTree.CPP's spelling).
[[nodiscard]] std::string_view to_string(NodeStatus status);
[[nodiscard]] inline bool is_completed(NodeStatus s) {
  return s == NodeStatus::kSuccess || s == NodeStatus::kFailure;
}
[[nodiscard]] inline bool is_active(NodeStatus s) {
  return s != NodeStatus::kIdle && s != NodeStatus::kSkipped;
}

enum class NodeKind { kAction, kCondition, kControl, kDecorator, kSubTree };
[[nodiscard]] std::string_view to_string(NodeKind kind);

/// Which BehaviorTree.CPP a tree is written for; decides where 3.8 and 4.x differ.
enum class Dialect {
  kBtcpp4,   ///< `BTCPP_format="4"`: BehaviorTree.CPP 4.x semantics
  kRos2Tms,  ///< ROS2-TMS for Construction, BehaviorTree.CPP 3.8 semantics
};
[[nodiscard]] std::string_view to_string(Dialect dialect);

}  // namespace tandem::executor
