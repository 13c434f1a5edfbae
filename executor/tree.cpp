#include "executor/tree.hpp"

#include "hal/clock.hpp"

namespace tandem::executor {

NodeStatus Tree::tick() {
  context_->suspended_at = nullptr;
  ++context_->tick_count;
  context_->tick_time = context_->clock != nullptr ? context_->clock->now() : 0.0;
  const NodeStatus s = root_->execute_tick();
  if (context_->suspended_at != nullptr) return NodeStatus::kRunning;
  if (is_completed(s)) root_->reset_status();
  return s;
}

void Tree::halt() {
  if (root_->status() == NodeStatus::kRunning) root_->halt_node();
  root_->reset_status();
  context_->suspended_at = nullptr;
}

}  // namespace tandem::executor
