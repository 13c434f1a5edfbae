#include "executor/multi_tree_runner.hpp"

#include <algorithm>
#include <cmath>

#include <stdexcept>

#include "hal/clock.hpp"

namespace tandem::executor {

MultiTreeRunner::MultiTreeRunner(const hal::Clock& clock, double tick_rate_hz)
    : clock_(clock), period_s_(1.0 / tick_rate_hz), start_(clock.now()) {
  if (!(tick_rate_hz > 0)) throw std::invalid_argument("tick rate must be positive");
}

void MultiTreeRunner::add(std::string machine, std::unique_ptr<Tree> tree,
                          ExecutorServices services, double phase_s) {
  if (!(phase_s >= 0 && phase_s < period_s_))
    throw std::invalid_argument("tick phase must be in [0, one tick period)");
  auto slot = std::make_unique<Slot>();
  slot->next_tick = start_ + phase_s;
  slot->machine = std::move(machine);
  slot->tree = std::move(tree);
  slot->services = std::move(services);
  if (slot->services.writer.empty()) slot->services.writer = slot->machine;
  slot->recorder = std::make_unique<TraceRecorder>(slot->machine, slot->tree->context(), &trace_);
  TreeContext& context = slot->tree->context();
  context.clock = &clock_;
  context.observer = slot->recorder.get();
  context.services = &slot->services;
  slots_.push_back(std::move(slot));
}

bool MultiTreeRunner::step() {
  for (auto& slot : slots_) {
    // A small tolerance so that accumulated clock steps do not skip a tick.
    if (slot->result != NodeStatus::kIdle || clock_.now() + 1e-9 < slot->next_tick) continue;
    // After a late step (the wall clock overran), the ticks passed are skipped, never
    // run in a burst.
    slot->next_tick +=
        period_s_ *
        std::max(1.0, std::floor((clock_.now() - slot->next_tick) / period_s_ + 1e-9) + 1);
    const NodeStatus s = slot->tree->tick();
    if (is_completed(s)) slot->result = s;
  }
  return finished();
}

bool MultiTreeRunner::due() const {
  for (const auto& slot : slots_) {
    if (slot->result == NodeStatus::kIdle && clock_.now() + 1e-9 >= slot->next_tick) return true;
  }
  return false;
}

void MultiTreeRunner::take_trees(MultiTreeRunner& other) {
  bool same = other.slots_.size() == slots_.size() && other.period_s_ == period_s_;
  for (std::size_t i = 0; same && i < slots_.size(); ++i) {
    const Slot &mine = *slots_[i], &theirs = *other.slots_[i];
    same = mine.machine == theirs.machine && mine.result == theirs.result &&
           mine.next_tick == theirs.next_tick;
  }
  if (!same)
    throw std::logic_error("trees taken from another runner must stand where this one's do");
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = *slots_[i];
    Slot& from = *other.slots_[i];
    slot.tree = std::move(from.tree);
    slot.services = std::move(from.services);
    slot.recorder = std::make_unique<TraceRecorder>(slot.machine, slot.tree->context(), &trace_);
    TreeContext& context = slot.tree->context();
    context.clock = &clock_;
    context.observer = slot.recorder.get();
    context.services = &slot.services;
  }
  // The old trees' events name their nodes: they go with them, and the new trees'
  // events name their trees by this runner's machine names, not the other's.
  trace_ = std::move(other.trace_);
  for (TraceEvent& e : trace_) {
    for (const auto& slot : slots_) {
      if (e.tree == slot->machine) e.tree = slot->machine;
    }
  }
  other.slots_.clear();
  other.trace_.clear();
}

bool MultiTreeRunner::finished() const {
  for (const auto& slot : slots_) {
    if (slot->result == NodeStatus::kIdle) return false;
  }
  return true;
}

void MultiTreeRunner::write_json_lines(std::ostream& out) const {
  for (const TraceEvent& e : trace_) out << format_trace_json(e) << '\n';
}

}  // namespace tandem::executor
