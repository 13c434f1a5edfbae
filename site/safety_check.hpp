#pragma once
// The site's state safety rules (its `safety` member), as one function over what each
// machine is doing. The verifier fills the situation from an abstract state and the
// rehearsal's safety monitor from the twin's measured state; both then call
// check_safety, so "verified safe" and "no violation on the twin" mean the same rules.

#include <string>
#include <vector>

#include "site/site.hpp"

namespace tandem::site {

/// How a machine drives with respect to a place zone.
enum class Drive {
  kNone,
  kWithin,    ///< driving inside the zone (what the twin measures)
  kEntering,  ///< driving into the zone (a move toward it)
  kLeaving,   ///< driving out of the zone (a move away from it)
};

/// One machine as the safety rules see it, however it was observed.
struct MachineSituation {
  const Machine* machine = nullptr;
  /// Places it occupies for exclusivity: where its base stands, or (the verifier,
  /// conservatively) the destination a move under way claims.
  std::vector<const Place*> occupies;
  Drive drive = Drive::kNone;
  const Place* drive_place = nullptr;  ///< the zone `drive` refers to
  /// Stopped inside this zone short of where its move ends (a halted move).
  const Place* stopped_short_in = nullptr;
  bool in_initial_pose = true;  ///< excavators; others are always "in pose"
};

struct SafetyFinding {
  std::string rule;     ///< "exclusive_place", "truck_moved_near_working_excavator", ...
  std::string key;      ///< the ongoing condition ("exclusive:loading_site"), for reporting once
  std::string message;  ///< "dump_truck enters loading_site while excavator is out of ..."
  std::vector<std::string> machines;  ///< the machines involved (an interlock stops them)
};

/// Every state rule of `site.safety` that `machines` break now. Trucks driving in or
/// stopped short inside a loading zone while an excavator is out of its initial pose
/// (truck_moves_need_initial_pose); two machines in an exclusive place.
[[nodiscard]] std::vector<SafetyFinding> check_safety(
    const Site& site, const std::vector<MachineSituation>& machines);

}  // namespace tandem::site
