#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {

// (The loader holds it to at least 2 children: the manifest's minimum.)
NodeStatus TryCatchNode::tick() {
  if (!is_active(status())) {
    skipped_ = 0;
    in_catch_ = false;
  }
  set_status(NodeStatus::kRunning);
  const std::size_t tries = child_count() - 1;
  for (;;) {
    if (in_catch_) {
      const NodeStatus c = child(tries).execute_tick();
      if (suspended() || c == NodeStatus::kRunning) return NodeStatus::kRunning;
      reset_children();
      current_ = 0;
      in_catch_ = false;
      return NodeStatus::kFailure;  // whatever the catch block returned
    }
    while (current_ < tries) {
      const NodeStatus s = child(current_).execute_tick();
      if (suspended() || s == NodeStatus::kRunning) return NodeStatus::kRunning;
      if (s == NodeStatus::kIdle) fail("a child returned IDLE");
      if (s == NodeStatus::kFailure) break;
      if (s == NodeStatus::kSkipped) ++skipped_;
      ++current_;
    }
    if (current_ < tries) {  // a child of the try block failed: into the catch block
      reset_children();
      current_ = 0;
      in_catch_ = true;
      continue;
    }
    const bool all_skipped = skipped_ == tries;
    reset_children();
    current_ = 0;
    skipped_ = 0;
    return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
  }
}

void TryCatchNode::halt() {
  // Halted while the try block runs: with catch_on_halt, the catch block runs once (and
  // is halted if it would run longer than this tick).
  const std::optional<Value> on_halt = input("catch_on_halt");
  const bool catch_on_halt = on_halt && to_bool(*on_halt).value_or(false);
  if (catch_on_halt && !in_catch_ && is_active(status())) {
    for (std::size_t i = 0; i + 1 < child_count(); ++i) halt_child(i);
    if (child(child_count() - 1).execute_tick() == NodeStatus::kRunning)
      halt_child(child_count() - 1);
  }
  current_ = 0;
  skipped_ = 0;
  in_catch_ = false;
  ControlNode::halt();
}

}  // namespace tandem::executor
