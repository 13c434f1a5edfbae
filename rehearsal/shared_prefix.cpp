#include "rehearsal/shared_prefix.hpp"

#include <cstring>
#include <stdexcept>

#include "rehearsal/loaded_trees.hpp"

namespace tandem::rehearsal {
namespace {

double step_time(const TreeTape& tape, std::size_t step) {
  const TapeEntry& e = tape.entries[tape.steps[step]];
  double t = 0;
  std::memcpy(&t, e.key.data(), sizeof t);
  return t;
}

// `trees` loaded behind replaying proxies, on a runner that starts where the recorded
// one did; null when they drive other machines than the recorded trees.
std::unique_ptr<Branch> branch_of(const TreeTape& tape, const site::Site& site,
                                  const std::vector<TreeSource>& trees, const RehearsalOptions& o,
                                  executor::GlobalBlackboard& flags,
                                  const std::map<std::string, hal::Machine*>& machines,
                                  executor::HumanGate& gate) {
  LoadedTrees loaded = load_trees(site, trees);
  if (loaded.trees.size() != tape.machines.size()) return nullptr;
  for (std::size_t i = 0; i < loaded.trees.size(); ++i) {
    if (loaded.trees[i].machine != tape.machines[i]) return nullptr;
  }
  auto b = std::make_unique<Branch>();
  b->permissions = std::move(loaded.permissions);
  b->services = std::make_unique<TapedServices>(TapedServices::Mode::kReplay, tape, flags, machines,
                                                gate, b->permissions.get());
  b->clock.set(tape.start);
  b->runner = std::make_unique<executor::MultiTreeRunner>(b->clock, o.tick_hz);
  for (LoadedTree& t : loaded.trees) {
    const auto phase = o.tick_phase_s.find(t.machine);
    b->runner->add(t.machine, std::move(t.tree), b->services->services(site),
                   phase == o.tick_phase_s.end() ? 0.0 : phase->second);
  }
  return b;
}

// Replays steps [0, limit) of the tape; the number that went as recorded.
std::size_t replay(Branch& b, const TreeTape& tape, std::size_t limit) {
  for (std::size_t s = 0; s < limit; ++s) {
    const double t = step_time(tape, s);
    b.clock.set(t);
    try {
      if (!b.runner->due()) return s;
      b.services->begin_step(t);
      (void)b.runner->step();
      std::vector<executor::NodeStatus> results;
      for (std::size_t i = 0; i < b.runner->size(); ++i) results.push_back(b.runner->result(i));
      b.services->end_step(results);
    } catch (const std::exception&) {
      // A call the tape does not hold, or an error of the trees' own (which their run
      // meets at this step too): they part from the recorded run here.
      return s;
    }
  }
  return limit;
}

}  // namespace

std::size_t first_difference(const TreeTape& tape, const site::Site& site,
                             const std::vector<TreeSource>& trees, const RehearsalOptions& o) {
  // Nothing real behind the proxies: replaying asks nothing of the run.
  executor::MemoryGlobalBlackboard unused_flags;
  executor::AutoConfirmGate unused_gate;
  std::map<std::string, hal::Machine*> machines;
  for (const site::Machine& m : site.machines) machines[m.model_name] = nullptr;
  std::unique_ptr<Branch> b;
  try {
    b = branch_of(tape, site, trees, o, unused_flags, machines, unused_gate);
  } catch (const std::exception&) {
    return 0;
  }
  return b ? replay(*b, tape, tape.steps.size()) : 0;
}

std::unique_ptr<Branch> replay_until(const TreeTape& tape, std::size_t step, const site::Site& site,
                                     const std::vector<TreeSource>& trees,
                                     const RehearsalOptions& o, executor::GlobalBlackboard& flags,
                                     const std::map<std::string, hal::Machine*>& machines,
                                     executor::HumanGate& gate) {
  std::unique_ptr<Branch> b = branch_of(tape, site, trees, o, flags, machines, gate);
  if (!b) throw std::logic_error("trees of other machines cannot branch from this run");
  if (step > tape.steps.size() || replay(*b, tape, step) != step)
    throw std::logic_error("the trees part from the recorded run before step " +
                           std::to_string(step));
  return b;
}

}  // namespace tandem::rehearsal
