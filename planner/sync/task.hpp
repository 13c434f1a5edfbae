#pragma once
// A task: the work each machine must do, in the order it is to happen, with no
// synchronization in it. How a task was obtained (the offline reader of English, an
// LLM's structured reply, a person) does not matter here: coordinate() adds the
// coordination protocol, the flags that order the machines and their effects.

#include <optional>
#include <string>
#include <vector>

#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner {

/// One piece of work. `machine` names the dump truck (or, for kMove, the machine that
/// moves); the excavator's own work names none, it is the site's excavator.
struct TaskStep {
  enum class Kind {
    kExcavateTo,   ///< dig `count` buckets where the excavator works, release them at `place`
    kLoad,         ///< load truck `machine` with `count` buckets at the loading site
    kTransport,    ///< carry truck `machine`'s load to `place` (empty: the dumping site)
                   ///< and dump it; an empty truck is loaded once first
    kDumpAt,       ///< dump truck `machine`'s load at `place` (empty: where it stands)
    kMove,         ///< drive `machine` to `place`
    kInitialPose,  ///< the excavator back to its initial pose
    kLevelBed,     ///< level the soil on truck `machine`'s bed at the loading site
    kLevelPlace,   ///< level the soil at `place`
    kGather,       ///< gather the soil at `place`
  };
  Kind kind = Kind::kInitialPose;
  std::string machine;
  std::string place;
  int count = 1;
  /// kExcavateTo, kLoad: where the excavator digs; empty: where it works from where it
  /// stands (the place it stands at if soil is dug there, else the mound).
  std::string source;
};

struct Task {
  std::vector<TaskStep> steps;
};

struct CoordinatedPlan {
  std::optional<ActionSequence> sequence;  ///< set when the task could be coordinated
  std::string error;                       ///< why not, otherwise
};

/// The name of the site's first place of `kind`, or nullopt when it has none: where a
/// task's "the dumping site" or "the temporary site" is.
[[nodiscard]] std::optional<std::string> first_place_of_kind(const site::Site& site,
                                                             site::PlaceKind kind);

/// Where the excavator digs when a step names no place: `source` if given, else the
/// place it stands at if soil is dug there (an excavate record), else the site's mound;
/// empty when there is none.
[[nodiscard]] std::string dig_place(const site::Site& site, const std::string& stand,
                                    const std::string& source);

/// The task as an Action Sequence: the steps in order, with only the flags the
/// cross-machine order needs (trucks enter and leave the loading site while the
/// excavator is in its initial pose, a load is released only onto a truck that has
/// arrived, trucks take turns at the loading site and at a dumping site), default
/// sensing flags where the world state is what matters, and every effect explicit.
[[nodiscard]] CoordinatedPlan coordinate(const Task& task, const site::Site& site);

}  // namespace tandem::planner
