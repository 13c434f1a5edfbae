#pragma once
// A rehearsal is one trajectory; a sweep samples many. Each run of a sweep varies, from
// its own seed, what differs between two days on a real site: the twin's and sensing's
// noise, each sensing rule's processing delay (within the bounds its site file states)
// and where in its period its scans fall, when in each tick period each machine's tree
// ticks, and each machine's top speeds (within +-10%). The same seed replays the same
// run (`tandem rehearse ... --seed S --vary`).

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "rehearsal/rehearsal.hpp"
#include "site/site.hpp"

namespace tandem::rehearsal {

/// Machines' top speeds vary by up to this fraction either way.
inline constexpr double kSpeedVariation = 0.10;

/// `base` varied as run `seed` of a sweep (its seed set to `seed` too).
[[nodiscard]] RehearsalOptions vary(const site::Site& site, RehearsalOptions base,
                                    std::uint64_t seed);

/// What was varied, for sweep.json: latencies and phases per flag, tick phases and
/// speed factors per machine.
[[nodiscard]] nlohmann::json variation_json(const RehearsalOptions& options);

/// What went wrong in a failed run, without times or amounts, so that runs that failed
/// the same way share it: "deadlock: excavator waits at ...", "violation
/// truck_moved_near_working_excavator", "collision excavator/bucket dump_truck/cab".
/// Empty for a successful run.
[[nodiscard]] std::string failure_kind(const RehearsalResult& result);

}  // namespace tandem::rehearsal
