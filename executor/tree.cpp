#include "executor/tree.hpp"

namespace tandem::executor {

NodeStatus Tree::tick() {
  context_->suspended_at = nullptr;
  ++context_->tick_count;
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
