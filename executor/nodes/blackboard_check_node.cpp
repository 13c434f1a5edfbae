// BehaviorTree.CPP 3.8's BlackboardCheckInt/Double/String/Bool
// (decorators/blackboard_precondition.h): ROS2-TMS trees guard work with them.

#include <cmath>
#include <limits>

#include "executor/nodes/decorator_nodes.hpp"

namespace tandem::executor {

bool BlackboardCheckNode::values_match() const {
  const std::optional<Value> a = input("value_A");
  const std::optional<Value> b = input("value_B");
  if (!a || !b) return false;  // a port that cannot be read is a mismatch
  switch (type_) {
    case Type::kInt: {
      const auto x = to_integer(*a), y = to_integer(*b);
      return x && y && *x == *y;
    }
    case Type::kDouble: {
      const auto x = to_number(*a), y = to_number(*b);
      return x && y && std::abs(*x - *y) <= std::numeric_limits<float>::epsilon();
    }
    case Type::kBool: {
      const auto x = to_bool(*a), y = to_bool(*b);
      return x && y && *x == *y;
    }
    case Type::kString:
      return common::to_string(*a) == common::to_string(*b);
  }
  return false;
}

NodeStatus BlackboardCheckNode::tick() {
  set_status(NodeStatus::kRunning);
  if (values_match()) return child().execute_tick();
  reset_child();
  const std::optional<Value> mismatch = input("return_on_mismatch");
  if (!mismatch) return NodeStatus::kFailure;
  const std::optional<NodeStatus> s = parse_node_status(common::to_string(*mismatch));
  if (!s || *s == NodeStatus::kIdle) {
    fail("port 'return_on_mismatch' must be SUCCESS, FAILURE, RUNNING or SKIPPED, found '" +
         common::to_string(*mismatch) + "'");
  }
  return *s;
}

}  // namespace tandem::executor
