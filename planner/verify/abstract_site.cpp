#include "planner/verify/abstract_site.hpp"

#include <algorithm>

#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner::internal {

std::string State::key() const {
  std::string k;
  for (const MachineState& m : machines) {
    for (int v : {m.place, m.dest, int(m.initial_pose), m.loads, m.pc, m.phase})
      k.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  for (int v : soil) k.append(reinterpret_cast<const char*>(&v), sizeof v);
  for (const common::FlagValue& f : flags) {
    k += common::to_string(f);
    k += '\0';
  }
  return k;
}

AbstractSite::AbstractSite(const PlanModel& model, const site::Site& site, int max_loads)
    : model_(model), site_(site), max_loads_(max_loads) {
  for (const site::Machine& m : site.machines) machine_ids_.push_back(m.id);
  steps_of_.resize(machine_ids_.size());
  for (std::size_t i = 0; i < model.steps.size(); ++i) {
    steps_of_[machine_index(model.steps[i].machine)].push_back(i);
  }
  for (const site::Place& p : site.places) place_names_.push_back(p.name);
  // Flags: every one a gate reads or a step writes, and every default flag.
  for (const site::DefaultFlag& d : site.default_flags) add_flag(d.name);
  for (const Effect& e : model.initial_writes) {
    add_flag(e.flag);
    writers_[e.flag];  // known, though no step writes it
  }
  for (const ModelStep& s : model.steps) {
    if (s.gate) {
      std::set<std::string> read;
      collect_flags(*s.gate, read);
      for (const std::string& f : read) {
        add_flag(f);
        readers_[f].insert(s.machine);
      }
    }
    for (const auto* list : {&s.on_start, &s.on_done}) {
      for (const Effect& e : *list) {
        add_flag(e.flag);
        writers_[e.flag].insert(s.machine);
      }
    }
  }
}

std::size_t AbstractSite::machine_index(const std::string& id) const {
  return static_cast<std::size_t>(std::find(machine_ids_.begin(), machine_ids_.end(), id) -
                                  machine_ids_.begin());
}

int AbstractSite::place_index(const std::string& name) const {
  auto it = std::find(place_names_.begin(), place_names_.end(), name);
  return it == place_names_.end() ? kNowhere : static_cast<int>(it - place_names_.begin());
}

std::size_t AbstractSite::add_flag(const std::string& name) {
  auto it = std::find(flag_names_.begin(), flag_names_.end(), name);
  if (it != flag_names_.end()) return static_cast<std::size_t>(it - flag_names_.begin());
  flag_names_.push_back(name);
  const site::DefaultFlag* d = site_.find_default_flag(name);
  initial_flags_.push_back(d ? d->initial : common::FlagValue{false});
  return flag_names_.size() - 1;
}

// Every flag a step writes was added by the constructor.
std::size_t AbstractSite::flag_index(const std::string& name) const {
  return static_cast<std::size_t>(std::find(flag_names_.begin(), flag_names_.end(), name) -
                                  flag_names_.begin());
}

const site::Place* AbstractSite::place(int i) const {
  return i == kNowhere ? nullptr : &site_.places[static_cast<std::size_t>(i)];
}

bool AbstractSite::is_loading(int i) const {
  return place(i) && place(i)->kind == site::PlaceKind::kLoadingSite;
}

bool AbstractSite::is_truck(std::size_t m) const {
  return site_.machines[m].type == site::MachineType::kDumpTruck;
}

bool AbstractSite::is_exclusive(int i) const {
  return i != kNowhere && site_.is_exclusive(*place(i));
}

State AbstractSite::initial_state() const {
  State s;
  for (const site::Machine& m : site_.machines) {
    MachineState ms;
    ms.place = place_index(m.initial_place);
    s.machines.push_back(ms);
  }
  s.soil.assign(place_names_.size(), 0);
  s.flags = initial_flags_;
  for (const Effect& e : model_.initial_writes) {
    auto it = std::find(flag_names_.begin(), flag_names_.end(), e.flag);
    if (it != flag_names_.end())
      s.flags[static_cast<std::size_t>(it - flag_names_.begin())] = e.value;
  }
  // A machine the plan does not use stays parked in its travel (initial) pose.
  for (std::size_t m = 0; m < s.machines.size(); ++m)
    s.machines[m].initial_pose = steps_of_[m].empty();
  refresh_sensing(s);
  return s;
}

// Sensing recomputes a flag from what it sees: presence in a zone always; a bed's
// load only while a truck stands in the zone (with none there it keeps its last
// value, as the twin's honest sensing does); a pile's volume from soil delivered.
void AbstractSite::refresh_sensing(State& s) const {
  for (std::size_t f = 0; f < flag_names_.size(); ++f) {
    const site::DefaultFlag* d = site_.find_default_flag(flag_names_[f]);
    if (d == nullptr || !d->rule) continue;
    const site::SensingRule& r = *d->rule;
    const int at = place_index(r.place);
    if (r.kind == site::SensingRuleKind::kPileVolume) {
      const bool initially = std::get_if<bool>(&d->initial) && std::get<bool>(d->initial);
      if (!initially && at != kNowhere) s.flags[f] = s.soil[static_cast<std::size_t>(at)] > 0;
      continue;
    }
    bool present = false, loaded = false, unknown = false;
    for (std::size_t m = 0; m < s.machines.size(); ++m) {
      const MachineState& ms = s.machines[m];
      if (ms.dest != kNowhere || ms.place != at) continue;
      if (r.machine_type && site_.machines[m].type != *r.machine_type) continue;
      present = true;
      loaded = loaded || ms.loads > 0;
      unknown = unknown || ms.loads < 0;
    }
    if (r.kind == site::SensingRuleKind::kObjectInZone) {
      s.flags[f] = present;
    } else if (present && !unknown) {
      s.flags[f] = loaded;
    }
  }
}

bool AbstractSite::gate_holds(const State& s, const ModelStep& step) const {
  if (!step.gate) return true;
  return evaluate(*step.gate, [&](std::string_view name) -> std::optional<common::FlagValue> {
    auto it = std::find(flag_names_.begin(), flag_names_.end(), name);
    if (it == flag_names_.end()) return std::nullopt;
    return value(s, static_cast<std::size_t>(it - flag_names_.begin()));
  });
}

const ModelStep* AbstractSite::current(const State& s, std::size_t m) const {
  const MachineState& ms = s.machines[m];
  if (ms.pc >= static_cast<int>(steps_of_[m].size())) return nullptr;
  return &model_.steps[steps_of_[m][static_cast<std::size_t>(ms.pc)]];
}

void AbstractSite::write(State& s, const std::vector<Effect>& effects) const {
  for (const Effect& e : effects) s.flags[flag_index(e.flag)] = e.value;
}

State AbstractSite::apply(const State& from, const Event& e,
                          std::vector<std::string>& found) const {
  State s = from;
  const std::size_t m = static_cast<std::size_t>(e.machine);
  MachineState& ms = s.machines[m];
  const ModelStep& step = *current(from, m);
  const std::string who = machine_ids_[m];
  if (e.what == 0) {
    ms.phase = 1;
    switch (step.skill) {
      case ModelSkill::kInitialPose:
      case ModelSkill::kExcavateAndRelease:
      case ModelSkill::kLevel:
      case ModelSkill::kGather:
        ms.initial_pose = false;
        break;
      case ModelSkill::kMove:
        ms.dest = place_index(step.place);
        break;
      case ModelSkill::kDumpSoil:
        if (ms.loads == 0 && site_.safety.dump_needs_load)
          found.push_back(who + " dumps while empty (step " + std::to_string(step.number) + ")");
        break;
      case ModelSkill::kOther:
        break;
    }
    write(s, step.on_start);
  } else if (e.what == 1) {
    ms.phase = 2;
    if (step.skill == ModelSkill::kInitialPose) ms.initial_pose = true;
    if (step.skill == ModelSkill::kMove) {
      ms.place = ms.dest;
      ms.dest = kNowhere;
    }
    if (step.skill == ModelSkill::kDumpSoil && ms.place != kNowhere) {
      int& soil = s.soil[static_cast<std::size_t>(ms.place)];
      soil = std::min(max_loads_, soil + std::max(ms.loads, 1));
      ms.loads = 0;
    }
    if (step.skill == ModelSkill::kExcavateAndRelease) release(s, step, who, found);
  } else {
    ms.phase = 0;
    ++ms.pc;
    write(s, step.on_done);
  }
  refresh_sensing(s);
  check_state(s, found);
  return s;
}

// The bucket's soil goes into the named truck, or into whichever truck stands at the
// named place, or onto the named place when it is not the loading site.
void AbstractSite::release(State& s, const ModelStep& step, const std::string& who,
                           std::vector<std::string>& found) const {
  int truck = -1;
  for (std::size_t t = 0; t < s.machines.size(); ++t) {
    if (!is_truck(t)) continue;
    const MachineState& ts = s.machines[t];
    const bool standing = ts.dest == kNowhere;
    if (!step.release_truck.empty() ? machine_ids_[t] == step.release_truck
                                    : standing && ts.place == place_index(step.release_place)) {
      truck = static_cast<int>(t);
    }
  }
  if (truck >= 0) {
    MachineState& ts = s.machines[static_cast<std::size_t>(truck)];
    if ((ts.dest != kNowhere || !is_loading(ts.place)) && site_.safety.release_needs_truck) {
      found.push_back(
          who + " releases soil toward " + machine_ids_[static_cast<std::size_t>(truck)] +
          ", which is not in the loading zone (step " + std::to_string(step.number) + ")");
    } else {
      ts.loads = std::min(max_loads_, std::max(ts.loads, 0) + 1);
    }
  } else if (const int at = place_index(step.release_place); at != kNowhere && !is_loading(at)) {
    s.soil[static_cast<std::size_t>(at)] =
        std::min(max_loads_, s.soil[static_cast<std::size_t>(at)] + 1);
  } else if (site_.safety.release_needs_truck) {
    found.push_back(who + " releases soil at " +
                    (step.release_place.empty() ? step.release_truck : step.release_place) +
                    " with no truck there (step " + std::to_string(step.number) + ")");
  }
}

void AbstractSite::check_state(const State& s, std::vector<std::string>& found) const {
  const site::SafetyRules& rules = site_.safety;
  bool all_initial = true;
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    if (site_.machines[m].type == site::MachineType::kExcavator && !s.machines[m].initial_pose)
      all_initial = false;
  }
  std::map<int, std::vector<std::string>> inside;  // exclusive place -> machines there or entering
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    const MachineState& ms = s.machines[m];
    if (is_truck(m) && rules.truck_moves_need_initial_pose && ms.dest != kNowhere &&
        (is_loading(ms.place) || is_loading(ms.dest)) && !all_initial) {
      found.push_back(machine_ids_[m] +
                      (is_loading(ms.dest)
                           ? " enters " + place_names_[static_cast<std::size_t>(ms.dest)]
                           : " leaves " + place_names_[static_cast<std::size_t>(ms.place)]) +
                      " while the excavator is not in its initial pose");
    }
    const int there = ms.dest != kNowhere ? ms.dest : ms.place;
    if (is_exclusive(there)) inside[there].push_back(machine_ids_[m]);
  }
  for (const auto& [at, machines] : inside) {
    if (machines.size() > 1) {
      found.push_back(machines[0] + " and " + machines[1] + " are in " +
                      place_names_[static_cast<std::size_t>(at)] + " at once");
    }
  }
}

std::string AbstractSite::describe(const State& before, const State& after, const Event& e) const {
  const std::size_t m = static_cast<std::size_t>(e.machine);
  const ModelStep& step = *current(before, m);
  static const char* kWhat[] = {"starts", "acts in", "ends"};
  std::string out = machine_ids_[m] + " " + kWhat[e.what] + " step " + std::to_string(step.number) +
                    " " + step.label;
  std::string changed;
  for (std::size_t f = 0; f < flag_names_.size(); ++f) {
    const common::FlagValue a = value(before, f), b = value(after, f);
    if (!(a == b))
      changed += (changed.empty() ? "" : ", ") + flag_names_[f] + "=" + common::to_string(b);
  }
  return changed.empty() ? out : out + " | " + changed;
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
