// What an abstract state says outside the model: the work it has done, how the site's
// safety rules see it, and the words of a counter-example's steps.

#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/verify/abstract_site.hpp"
#include "site/safety_check.hpp"

namespace tandem::planner::internal {

WorkSummary AbstractSite::work_of(const State& s) const {
  WorkSummary w;
  w.cap = max_loads_;
  for (std::size_t p = 0; p < s.soil.size(); ++p) {
    if (s.soil[p] != 0) w.soil[place_names_[p]] = s.soil[p];
    if (s.dug[p] != 0) w.dug[place_names_[p]] = s.dug[p];
  }
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    const MachineState& ms = s.machines[m];
    if (is_truck(m) && ms.loads > 0) w.beds[machine_ids_[m]] = ms.loads;
    if (is_truck(m) && ms.received > 0) w.loaded[machine_ids_[m]] = ms.received;
    if (is_truck(m) && ms.dumps > 0) w.dumps[machine_ids_[m]] = ms.dumps;
    if (const site::Place* at = place(ms.dest != kNowhere ? ms.dest : ms.place))
      w.places[machine_ids_[m]] = at->name;
  }
  return w;
}

// The abstract state as the site's safety rules see it (site/safety_check.hpp), so the
// verifier proves exactly what the rehearsal's monitor checks. A move under way claims
// its destination at once; a truck's move is a drive into (or out of) the loading
// zone at either end while it runs, and a halted one stops it short inside the zone
// it is in.
void AbstractSite::check_state(const State& s, std::vector<Violation>& found) const {
  std::vector<site::MachineSituation> situations;
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    const MachineState& ms = s.machines[m];
    site::MachineSituation& at = situations.emplace_back();
    at.machine = &site_.machines[m];
    at.in_initial_pose = site_.machines[m].type != site::MachineType::kExcavator || ms.initial_pose;
    if (const site::Place* there = place(ms.dest != kNowhere ? ms.dest : ms.place))
      at.occupies.push_back(there);
    if (ms.dest == kNowhere) continue;
    if (ms.phase == 1 && (is_loading(ms.place) || is_loading(ms.dest))) {
      at.drive = is_loading(ms.dest) ? site::Drive::kEntering : site::Drive::kLeaving;
      at.drive_place = place(is_loading(ms.dest) ? ms.dest : ms.place);
    } else if (ms.phase == 0) {
      at.stopped_short_in = place(zone_of(ms));
    }
  }
  for (site::SafetyFinding& f : site::check_safety(site_, situations))
    found.push_back({false, std::move(f.message)});
}

std::string AbstractSite::describe(const State& before, const State& after, const Event& e) const {
  std::string out;
  if (e.kind == EventKind::kSense) {
    const std::size_t f = static_cast<std::size_t>(e.index);
    return "sensing sees " + flag_names_[f] + "=" + common::to_string(after.flags[f]);
  }
  const std::size_t m = static_cast<std::size_t>(e.index);
  const ModelStep& step = *current(before, m);
  const MachineState& ms = before.machines[m];
  const auto name = [&](int place) {
    return place == kNowhere ? std::string("its place")
                             : place_names_[static_cast<std::size_t>(place)];
  };
  switch (e.kind) {
    case EventKind::kStart:
      out = "starts";
      break;
    case EventKind::kLeave:
      out = "leaves " + name(ms.place) + " in";
      break;
    case EventKind::kEnter:
      out = "enters " + name(ms.dest) + " in";
      break;
    case EventKind::kAct:
      out = "acts in";
      break;
    case EventKind::kEnd:
      out = "ends";
      break;
    case EventKind::kHalt:
      out = "is halted in";
      break;
    case EventKind::kFail:
      out = "fails (its command fails; it stops and its tree ends) in";
      break;
    case EventKind::kSense:
      break;
  }
  out = machine_ids_[m] + " " + out + " step " + std::to_string(step.number) + " " + step.label;
  std::string changed, seen;
  for (std::size_t f = 0; f < flag_names_.size(); ++f) {
    const common::FlagValue a = value(before, f), b = value(after, f);
    if (!(a == b))
      changed += (changed.empty() ? "" : ", ") + flag_names_[f] + "=" + common::to_string(b);
    const auto was = sensed(before, f), now = sensed(after, f);
    if (now && !(now == was) && !(*now == b))
      seen += (seen.empty() ? "" : ", ") + flag_names_[f] + "=" + common::to_string(*now);
  }
  if (!changed.empty()) out += " | " + changed;
  if (!seen.empty()) out += " (sensing will see " + seen + ")";
  return out;
}

std::string AbstractSite::waiting(const State& s) const {
  std::string out;
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    const ModelStep* step = current(s, m);
    if (step == nullptr || !step->gate || gate_holds(s, *step)) continue;
    const int phase = s.machines[m].phase;
    if (phase == 1) continue;
    out += (out.empty() ? "" : "; ") + machine_ids_[m] +
           (phase == 0 ? " waits at step " : " waits to end step ") + std::to_string(step->number) +
           " " + step->label + " for " + gate_text(s, *step);
  }
  return out;
}

std::string AbstractSite::gate_text(const State& s, const ModelStep& step) const {
  std::set<std::string> read;
  collect_flags(*step.gate, read);
  std::string out = print_expr(*step.gate) + " (";
  bool first = true;
  for (std::size_t f = 0; f < flag_names_.size(); ++f) {
    if (!read.count(flag_names_[f])) continue;
    out += (first ? "" : ", ") + flag_names_[f] + "=" + common::to_string(value(s, f));
    first = false;
  }
  return out + ")";
}

}  // namespace tandem::planner::internal
