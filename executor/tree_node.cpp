#include "executor/tree_node.hpp"

#include "hal/clock.hpp"

namespace tandem::executor {
namespace {

// "{key}" -> "key"; "{=}" -> the port's own name.
std::optional<std::string> blackboard_key(const std::string& text, const std::string& port) {
  if (text.size() >= 2 && text.front() == '{' && text.back() == '}') {
    std::string key = text.substr(1, text.size() - 2);
    return key == "=" ? port : key;
  }
  return std::nullopt;
}

}  // namespace

NodeStatus TreeNode::execute_tick() {
  NodeStatus next;
  if (auto pre = check_preconditions()) {
    next = *pre;
  } else {
    next = tick();
  }
  if (suspended()) {
    // A 3.8 blocking wait below: nothing completes in this tick.
    set_status(NodeStatus::kRunning);
    return NodeStatus::kRunning;
  }
  if (is_completed(next)) run_postconditions(next);
  // SKIPPED is reported to the parent while the node itself stays IDLE.
  if (next != NodeStatus::kSkipped) set_status(next);
  after_tick();
  return next;
}

std::optional<NodeStatus> TreeNode::check_preconditions() {
  try {
    return evaluate_preconditions();
  } catch (const ScriptError& e) {
    fail(std::string("precondition script: ") + e.what());
  }
}

std::optional<NodeStatus> TreeNode::evaluate_preconditions() {
  for (std::size_t i = 0; i < config_.preconditions.size(); ++i) {
    const auto& script = config_.preconditions[i];
    if (!script) continue;
    const auto which = static_cast<PreCondition>(i);
    if (status_ == NodeStatus::kIdle || status_ == NodeStatus::kSkipped) {
      const bool value = script->evaluate_bool(blackboard(), context().enums);
      if (value) {
        if (which == PreCondition::kFailureIf) return NodeStatus::kFailure;
        if (which == PreCondition::kSuccessIf) return NodeStatus::kSuccess;
        if (which == PreCondition::kSkipIf) return NodeStatus::kSkipped;
      } else if (which == PreCondition::kWhile) {
        return NodeStatus::kSkipped;
      }
    } else if (status_ == NodeStatus::kRunning && which == PreCondition::kWhile) {
      if (!script->evaluate_bool(blackboard(), context().enums)) {
        halt_node();
        return NodeStatus::kSkipped;
      }
    }
  }
  return std::nullopt;
}

void TreeNode::run_postconditions(NodeStatus status) {
  const auto& post = config_.postconditions;
  if (status == NodeStatus::kSuccess && post[2]) run_script(*post[2]);
  if (status == NodeStatus::kFailure && post[1]) run_script(*post[1]);
  if (post[3]) run_script(*post[3]);
}

void TreeNode::run_script(const Script& script) const {
  try {
    (void)script.evaluate(blackboard(), context().enums);
  } catch (const ScriptError& e) {
    fail("script '" + script.source() + "': " + e.what());
  }
}

void TreeNode::halt_node() {
  if (context().observer != nullptr) context().observer->on_halted(*this);
  halt();
  // As BehaviorTree.CPP's ControlNode, DecoratorNode and StatefulActionNode do.
  reset_status();
  if (const auto& on_halted = config_.postconditions[0]) run_script(*on_halted);
}

void TreeNode::set_status(NodeStatus status) {
  if (status == status_) return;
  const NodeStatus previous = status_;
  status_ = status;
  if (context().observer != nullptr) context().observer->on_status_change(*this, previous, status);
}

double TreeNode::now() const {
  return config_.context->clock != nullptr ? config_.context->clock->now() : 0.0;
}

void TreeNode::fail(const std::string& message) const {
  throw RuntimeError(config_.path + " (uid " + std::to_string(config_.uid) + "): " + message);
}

std::optional<Value> TreeNode::input(const std::string& port) const {
  auto it = config_.ports.find(port);
  std::optional<std::string> text;
  if (it != config_.ports.end()) {
    text = it->second;
  } else if (config_.port_info != nullptr) {
    for (const PortInfo& p : *config_.port_info) {
      if (p.name == port && p.default_value) text = *p.default_value;
    }
  }
  if (!text) return std::nullopt;
  if (auto key = blackboard_key(*text, port)) return blackboard().get(*key);
  return Value{*text};
}

std::string TreeNode::input_string(const std::string& port) const {
  auto v = input(port);
  if (!v) fail("input port '" + port + "' has no value");
  return common::to_string(*v);
}

double TreeNode::input_number(const std::string& port) const {
  auto v = input(port);
  if (!v) fail("input port '" + port + "' has no value");
  auto d = to_number(*v);
  if (!d) fail("input port '" + port + "': '" + common::to_string(*v) + "' is not a number");
  return *d;
}

std::int64_t TreeNode::input_integer(const std::string& port) const {
  auto v = input(port);
  if (!v) fail("input port '" + port + "' has no value");
  auto i = to_integer(*v);
  if (!i) fail("input port '" + port + "': '" + common::to_string(*v) + "' is not an integer");
  return *i;
}

bool TreeNode::input_bool(const std::string& port) const {
  auto v = input(port);
  if (!v) fail("input port '" + port + "' has no value");
  auto b = to_bool(*v);
  if (!b) fail("input port '" + port + "': '" + common::to_string(*v) + "' is not a boolean");
  return *b;
}

void TreeNode::set_output(const std::string& port, Value value) {
  auto it = config_.ports.find(port);
  if (it == config_.ports.end()) fail("output port '" + port + "' is not connected");
  const std::string key = blackboard_key(it->second, port).value_or(it->second);
  blackboard().set(key, std::move(value));
}

void ControlNode::reset_children() {
  for (TreeNode* c : children_) {
    if (c->status() == NodeStatus::kRunning) c->halt_node();
    c->reset_status();
  }
}

void ControlNode::halt_child(std::size_t index) {
  TreeNode* c = children_[index];
  if (c->status() == NodeStatus::kRunning) c->halt_node();
  c->reset_status();
}

void DecoratorNode::after_tick() {
  // A child that ended is reset after the decorator's own change, as BehaviorTree.CPP
  // does for every decorator (most reset it in their tick already).
  if (child_ != nullptr &&
      (child_->status() == NodeStatus::kSuccess || child_->status() == NodeStatus::kFailure))
    child_->reset_status();
}

void DecoratorNode::reset_child() {
  if (child_ == nullptr) return;
  if (child_->status() == NodeStatus::kRunning) child_->halt_node();
  child_->reset_status();
}

}  // namespace tandem::executor
