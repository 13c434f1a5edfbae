#pragma once
// Runs that share their beginning. Two sets of trees rehearsed with the same options
// are the same run for as long as the trees call the Global Blackboard, the machines
// and the gate the same way with the same arguments and end their ticks the same way:
// everything else in a run is a function of those calls. So one run of a plan is
// recorded (tree_tape.hpp), another set of trees replayed on the record without the
// twin to find the first step where they differ, and the plan's run, repeated, hands
// its state to those trees at that step (rehearse_from_branches, fork(2)): what the
// other trees' own run would have done before it is what the plan's did, bit for bit.

#include <cstddef>
#include <memory>
#include <vector>

#include "executor/multi_tree_runner.hpp"
#include "hal/clock.hpp"
#include "rehearsal/rehearsal.hpp"
#include "rehearsal/tree_tape.hpp"

namespace tandem::rehearsal {

/// Trees replayed on a tape up to a step, ready to go on in the run itself.
struct Branch {
  std::unique_ptr<site::Site> permissions;  ///< what these trees may write
  std::unique_ptr<TapedServices> services;  ///< replaying until go_live()
  hal::ManualClock clock;                   ///< the tape's step times
  std::unique_ptr<executor::MultiTreeRunner> runner;
};

/// The step (an index into tape.steps) at which `trees` first call or end a tick
/// otherwise than the recorded ones did, rehearsed with `options`;
/// tape.steps.size() when they never do. 0 when they cannot be replayed at all (other
/// machines, a tree that does not load).
[[nodiscard]] std::size_t first_difference(const TreeTape& tape, const site::Site& site,
                                           const std::vector<TreeSource>& trees,
                                           const RehearsalOptions& options);

/// `trees` replayed on the tape through the steps before `step`, their proxies over the
/// run's real services (flags, machines by model name, gate). std::logic_error when they
/// differ from the tape before `step`.
[[nodiscard]] std::unique_ptr<Branch> replay_until(
    const TreeTape& tape, std::size_t step, const site::Site& site,
    const std::vector<TreeSource>& trees, const RehearsalOptions& options,
    executor::GlobalBlackboard& flags, const std::map<std::string, hal::Machine*>& machines,
    executor::HumanGate& gate);

}  // namespace tandem::rehearsal
