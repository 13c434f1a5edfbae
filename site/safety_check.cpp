#include "site/safety_check.hpp"

#include <algorithm>

namespace tandem::site {
namespace {

std::string_view verb(Drive d) {
  switch (d) {
    case Drive::kEntering:
      return "enters";
    case Drive::kLeaving:
      return "leaves";
    case Drive::kWithin:
    case Drive::kNone:
      break;
  }
  return "drives in";
}

bool is_loading(const Place* p) { return p != nullptr && p->kind == PlaceKind::kLoadingSite; }

}  // namespace

std::vector<SafetyFinding> check_safety(const Site& site,
                                        const std::vector<MachineSituation>& machines) {
  std::vector<SafetyFinding> out;
  std::string working;  // the first excavator out of its initial pose
  for (const MachineSituation& m : machines) {
    if (working.empty() && m.machine->type == MachineType::kExcavator && !m.in_initial_pose)
      working = m.machine->id;
  }
  if (site.safety.truck_moves_need_initial_pose && !working.empty()) {
    const std::string why = " while " + working + " is out of its initial pose";
    for (const MachineSituation& m : machines) {
      if (m.machine->type != MachineType::kDumpTruck) continue;
      const std::string& id = m.machine->id;
      if (m.drive != Drive::kNone && is_loading(m.drive_place)) {
        out.push_back({"truck_moved_near_working_excavator",
                       "moving:" + id,
                       id + " " + std::string(verb(m.drive)) + " " + m.drive_place->name + why,
                       {id, working}});
      } else if (is_loading(m.stopped_short_in)) {
        out.push_back(
            {"truck_stopped_short_near_working_excavator",
             "short:" + id,
             id + " is stopped in " + m.stopped_short_in->name + " short of its stop" + why,
             {id, working}});
      }
    }
  }
  // In the site's place order, so messages are stable.
  for (const Place& p : site.places) {
    if (!site.is_exclusive(p)) continue;
    std::vector<std::string> inside;
    for (const MachineSituation& m : machines) {
      if (std::find(m.occupies.begin(), m.occupies.end(), &p) != m.occupies.end())
        inside.push_back(m.machine->id);
    }
    if (inside.size() < 2) continue;
    std::string who;
    for (const std::string& id : inside) who += (who.empty() ? "" : " and ") + id;
    out.push_back(
        {"exclusive_place", "exclusive:" + p.name, who + " are in " + p.name + " at once", inside});
  }
  return out;
}

}  // namespace tandem::site
