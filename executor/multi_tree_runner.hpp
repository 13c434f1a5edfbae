#pragma once
// Runs one tree per machine on a shared clock: every unfinished tree is ticked once
// per period at its own phase (0 by default: all at the same instant, in the order
// they were added), and every status change of every tree lands in one ordered trace.

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "executor/services.hpp"
#include "executor/trace.hpp"
#include "executor/tree.hpp"

namespace tandem::hal {
class Clock;
}

namespace tandem::executor {

class MultiTreeRunner {
 public:
  /// Trees tick every 1/tick_rate_hz seconds of `clock` time.
  MultiTreeRunner(const hal::Clock& clock, double tick_rate_hz);

  /// Adds `machine`'s tree; `services.writer` defaults to the machine id. It ticks
  /// `phase_s` (in [0, period)) after each period's start: on real machines each
  /// computer's ticks fall where they fall.
  void add(std::string machine, std::unique_ptr<Tree> tree, ExecutorServices services,
           double phase_s = 0);

  /// Ticks every unfinished tree whose tick is due at the clock's time; the caller
  /// advances the clock (rehearsal steps physics in between). Returns whether every
  /// tree has ended. A RuntimeError from a tree propagates.
  bool step();

  /// Whether step() would tick a tree at the clock's time.
  [[nodiscard]] bool due() const;

  /// Takes `other`'s trees, their services and its trace in place of this runner's own:
  /// a run that goes on with other trees from where they stand (rehearsal/
  /// shared_prefix.hpp). `other` must run the same machines in the same order, at the
  /// same point of the same schedule (std::logic_error otherwise); it is left empty.
  void take_trees(MultiTreeRunner& other);

  [[nodiscard]] bool finished() const;
  [[nodiscard]] std::size_t size() const { return slots_.size(); }
  [[nodiscard]] const std::string& machine(std::size_t i) const { return slots_[i]->machine; }
  [[nodiscard]] Tree& tree(std::size_t i) const { return *slots_[i]->tree; }
  [[nodiscard]] ExecutorServices& services(std::size_t i) const { return slots_[i]->services; }
  /// IDLE while running; SUCCESS or FAILURE once the tree ended.
  [[nodiscard]] NodeStatus result(std::size_t i) const { return slots_[i]->result; }
  [[nodiscard]] const std::vector<TraceEvent>& trace() const { return trace_; }
  void write_json_lines(std::ostream& out) const;

 private:
  struct Slot {
    std::string machine;
    std::unique_ptr<Tree> tree;
    ExecutorServices services;
    std::unique_ptr<TraceRecorder> recorder;
    NodeStatus result = NodeStatus::kIdle;
    double next_tick = 0;
  };
  const hal::Clock& clock_;
  double period_s_;
  double start_;
  std::vector<std::unique_ptr<Slot>> slots_;  // stable addresses for contexts
  std::vector<TraceEvent> trace_;
};

}  // namespace tandem::executor
