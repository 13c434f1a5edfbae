// LoopInt, LoopBool, LoopDouble, LoopString (BehaviorTree.CPP 4.10's loop_node.h), with
// queues written as text: a literal `queue="1;2;3"`, or a blackboard entry holding such
// text, copied when the node starts so that the entry is left as it was.

#include <charconv>

#include "executor/nodes/decorator_nodes.hpp"
#include "executor/port_types.hpp"

namespace tandem::executor {

Value LoopNode::element_of(std::string_view text) const {
  const std::string piece(text);
  switch (element_) {
    case Element::kString:
      return piece;
    case Element::kBool: {
      const std::optional<bool> b = to_bool(Value{piece});
      if (!b) fail("queue element '" + piece + "' is not a bool");
      return *b;
    }
    case Element::kInt: {
      std::int64_t i = 0;
      const auto [end, error] = std::from_chars(piece.data(), piece.data() + piece.size(), i);
      if (error != std::errc() || end != piece.data() + piece.size() || piece.empty())
        fail("queue element '" + piece + "' is not an integer");
      return i;
    }
    case Element::kDouble: {
      const std::optional<double> d = to_number(Value{piece});
      if (!d) fail("queue element '" + piece + "' is not a number");
      return *d;
    }
  }
  return piece;
}

NodeStatus LoopNode::tick() {
  if (status() == NodeStatus::kIdle) {
    child_running_ = false;
    queue_.clear();
    const std::optional<Value> text = input("queue");
    if (text) {
      const std::string* s = std::get_if<std::string>(&*text);
      if (s == nullptr) fail("port 'queue' must hold text such as \"1;2;3\"");
      for (const std::string_view p : split_semicolons(*s)) queue_.push_back(element_of(p));
    }
  }
  bool popped = false;
  if (!child_running_ && !queue_.empty()) {
    // As in BehaviorTree.CPP, an unconnected `value` is no error: the element is dropped.
    if (config().ports.count("value") != 0) set_output("value", std::move(queue_.front()));
    queue_.pop_front();
    popped = true;
  }
  if (!popped && !child_running_) {
    const std::string empty = input_string("if_empty");
    const std::optional<NodeStatus> s = parse_node_status(empty);
    if (!s) fail("port 'if_empty' must be SUCCESS, FAILURE or SKIPPED, found '" + empty + "'");
    return *s;
  }
  if (status() == NodeStatus::kIdle) set_status(NodeStatus::kRunning);
  const NodeStatus s = child().execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  child_running_ = s == NodeStatus::kRunning;
  if (is_completed(s)) reset_child();
  return s == NodeStatus::kFailure ? NodeStatus::kFailure : NodeStatus::kRunning;
}

void LoopNode::halt() {
  child_running_ = false;
  queue_.clear();
  DecoratorNode::halt();
}

}  // namespace tandem::executor
