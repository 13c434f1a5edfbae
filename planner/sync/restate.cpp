#include "planner/sync/restate.hpp"

#include <map>

namespace tandem::planner {
namespace {

std::string buckets(int n) { return std::to_string(n) + (n == 1 ? " bucket" : " buckets"); }

}  // namespace

std::vector<std::string> restate(const Task& task, const site::Site& site) {
  using Kind = TaskStep::Kind;
  std::string excavator;
  for (const site::Machine* m : site.machines_of_type(site::MachineType::kExcavator)) {
    if (excavator.empty()) excavator = m->id;
  }
  std::map<std::string, std::string> place;
  for (const site::Machine& m : site.machines) place[m.id] = m.initial_place;
  // Where the excavator digs when a step does not say: as the coordinator decides.
  const auto dig_place = [&](const std::string& source) {
    if (!source.empty()) return source;
    const site::Place* stand = site.find_place(place[excavator]);
    if (stand != nullptr && !stand->record_for("excavate", stand->name).empty()) return stand->name;
    const auto mound = first_place_of_kind(site, site::PlaceKind::kMound);
    return mound ? *mound : std::string("the mound");
  };
  std::map<std::string, std::vector<std::string>> said;  // machine -> phrases, in order
  std::map<std::string, int> trips;
  std::vector<std::string> order;
  const auto say = [&](const std::string& machine, std::string phrase) {
    if (!said.count(machine)) order.push_back(machine);
    said[machine].push_back(std::move(phrase));
  };
  for (const TaskStep& s : task.steps) {
    switch (s.kind) {
      case Kind::kExcavateTo:
        say(excavator, buckets(s.count) + " from " + dig_place(s.source) + " to " + s.place);
        break;
      case Kind::kLoad:
        say(s.machine, "trip " + std::to_string(++trips[s.machine]) + ": " + buckets(s.count) +
                           " from " + dig_place(s.source));
        place[s.machine] = "the loading site";
        break;
      case Kind::kTransport:
        if (!trips[s.machine])
          say(s.machine,
              "trip " + std::to_string(++trips[s.machine]) + ": 1 bucket from " + dig_place(""));
        said[s.machine].back() +=
            ", dumped at " + (s.place.empty() ? std::string("the dumping site") : s.place);
        place[s.machine] = s.place;
        break;
      case Kind::kDumpAt:
        say(s.machine, "dumps " + (s.place.empty() ? "where it stands" : "at " + s.place));
        if (!s.place.empty()) place[s.machine] = s.place;
        break;
      case Kind::kMove:
        say(s.machine, "drives to " + s.place);
        place[s.machine] = s.place;
        break;
      case Kind::kInitialPose:
        say(excavator, "back to its initial pose");
        break;
      case Kind::kLevelBed:
        say(excavator, "levels the soil on the bed of " + s.machine);
        break;
      case Kind::kLevelPlace:
        say(excavator, "levels " + s.place);
        break;
      case Kind::kGather:
        say(excavator, "gathers the soil at " + s.place);
        break;
    }
  }
  std::vector<std::string> out;
  for (const std::string& machine : order) {
    std::string line = machine + ": ";
    if (trips[machine] > 0)
      line += std::to_string(trips[machine]) + (trips[machine] == 1 ? " trip; " : " trips; ");
    bool first = true;
    for (const std::string& phrase : said[machine]) {
      line += (first ? "" : "; ") + phrase;
      first = false;
    }
    out.push_back(line);
  }
  return out;
}

}  // namespace tandem::planner
