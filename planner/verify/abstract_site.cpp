#include "planner/verify/abstract_site.hpp"

#include <algorithm>

#include "site/reach.hpp"

namespace tandem::planner::internal {

std::string State::key() const {
  std::string k;
  for (const MachineState& m : machines) {
    for (int v : {m.place, m.dest, m.leg, int(m.initial_pose), m.loads, m.pc, m.phase,
                  int(m.failed), m.received, m.dumps})
      k.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  for (const std::vector<int>* counts : {&soil, &dug}) {
    for (int v : *counts) k.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  for (const common::FlagValue& f : flags) {
    k += common::to_string(f);
    k += '\0';
  }
  return k;
}

AbstractSite::AbstractSite(const PlanModel& model, const site::Site& site, int max_loads,
                           bool failures)
    : model_(model), site_(site), max_loads_(max_loads), failures_(failures) {
  for (const site::Machine& m : site.machines) machine_ids_.push_back(m.id);
  steps_of_.resize(machine_ids_.size());
  for (std::size_t i = 0; i < model.steps.size(); ++i) {
    steps_of_[machine_index(model.steps[i].machine)].push_back(i);
  }
  for (const site::Place& p : site.places) place_names_.push_back(p.name);
  // What sensing a pile's volume needs, once: sensed() runs for every flag of every state.
  bucket_m3_ = site.bucket_m3();
  for (const std::string& p : place_names_) {
    pile_buckets_.push_back(site.pile_buckets(p));
    pile_m3_.push_back(site.pile_m3(p));
  }
  for (const site::Machine& m : site.machines) bed_buckets_.push_back(site.bed_buckets(m));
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
  rules_.push_back(d != nullptr && d->rule ? d : nullptr);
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

State AbstractSite::initial_state() const {
  State s;
  for (const site::Machine& m : site_.machines) {
    MachineState ms;
    ms.place = place_index(m.initial_place);
    s.machines.push_back(ms);
  }
  s.soil.assign(place_names_.size(), 0);
  s.dug.assign(place_names_.size(), 0);
  s.flags = initial_flags_;
  for (const Effect& e : model_.initial_writes) {
    auto it = std::find(flag_names_.begin(), flag_names_.end(), e.flag);
    if (it != flag_names_.end())
      s.flags[static_cast<std::size_t>(it - flag_names_.begin())] = e.value;
  }
  // A machine the plan does not use stays parked in its travel (initial) pose.
  for (std::size_t m = 0; m < s.machines.size(); ++m)
    s.machines[m].initial_pose = steps_of_[m].empty();
  for (std::size_t f = 0; f < flag_names_.size(); ++f) {
    if (const auto v = sensed(s, f)) s.flags[f] = *v;
  }
  return s;
}

int AbstractSite::zone_of(const MachineState& ms) const {
  if (ms.dest == kNowhere || ms.leg == 0) return ms.place;
  return ms.leg == 2 ? ms.dest : kNowhere;
}

// Sensing reads a flag from what it sees: presence in a zone always (a moving machine
// too, once it is inside); a bed's load only while a truck is in the zone (with none
// there it keeps its last value, as the twin's honest sensing does); a pile's volume
// from soil delivered.
std::optional<common::FlagValue> AbstractSite::sensed(const State& s, std::size_t f) const {
  const site::DefaultFlag* d = rules_[f];
  if (d == nullptr) return std::nullopt;
  const site::SensingRule& r = *d->rule;
  const int at = place_index(r.place);
  if (r.kind == site::SensingRuleKind::kPileVolume) {
    if (at == kNowhere) return std::nullopt;
    const std::optional<double> m3 = pile_volume(s, at);
    if (!m3) {
      // No bucket stated: nothing to count a pile's volume by. A flag that starts true
      // stays true; one that starts false turns true once soil is put there.
      const bool initially = std::get_if<bool>(&d->initial) && std::get<bool>(d->initial);
      if (initially) return std::nullopt;
      return common::FlagValue{s.soil[static_cast<std::size_t>(at)] > 0};
    }
    // The twin's rule: on at the threshold, off only below threshold - hysteresis.
    const bool* last = std::get_if<bool>(&s.flags[f]);
    const bool on = last != nullptr && *last;
    return common::FlagValue{*m3 >= r.threshold_m3 - (on ? r.hysteresis_m3 : 0)};
  }
  bool present = false, loaded = false, unknown = false;
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    const MachineState& ms = s.machines[m];
    if (zone_of(ms) != at || at == kNowhere) continue;
    if (r.machine_type && site_.machines[m].type != *r.machine_type) continue;
    present = true;
    loaded = loaded || ms.loads > 0;
    unknown = unknown || ms.loads < 0;
  }
  if (r.kind == site::SensingRuleKind::kObjectInZone) return common::FlagValue{present};
  if (present && !unknown) return common::FlagValue{loaded};
  return std::nullopt;
}

bool AbstractSite::evaluate_gate(const ModelStep& step,
                                 const std::vector<common::FlagValue>& flags) const {
  if (!step.gate) return true;
  return evaluate(*step.gate, [&](std::string_view name) -> std::optional<common::FlagValue> {
    auto it = std::find(flag_names_.begin(), flag_names_.end(), name);
    if (it == flag_names_.end()) return std::nullopt;
    return flags[static_cast<std::size_t>(it - flag_names_.begin())];
  });
}

bool AbstractSite::gate_holds(const State& s, const ModelStep& step) const {
  return evaluate_gate(step, s.flags);
}

bool AbstractSite::gate_holds_settled(const State& s, const ModelStep& step) const {
  if (!step.gate) return true;
  std::vector<common::FlagValue> flags = s.flags;
  for (std::size_t f = 0; f < flags.size(); ++f) {
    if (const auto v = sensed(s, f)) flags[f] = *v;
  }
  return evaluate_gate(step, flags);
}

const ModelStep* AbstractSite::current(const State& s, std::size_t m) const {
  const MachineState& ms = s.machines[m];
  if (ms.pc >= static_cast<int>(steps_of_[m].size())) return nullptr;
  return &model_.steps[steps_of_[m][static_cast<std::size_t>(ms.pc)]];
}

void AbstractSite::write(State& s, const std::vector<Effect>& effects) const {
  for (const Effect& e : effects) s.flags[flag_index(e.flag)] = e.value;
}

std::vector<Event> AbstractSite::enabled(const State& s) const {
  std::vector<Event> out;
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    const ModelStep* step = current(s, m);
    if (step == nullptr) continue;
    const MachineState& ms = s.machines[m];
    const int i = static_cast<int>(m);
    const bool holds = gate_holds(s, *step);
    const bool reactive = step->gate && step->reactive_gate;
    const bool halts = reactive && step->semantics == GateSemantics::kHalt && !holds;
    if (ms.phase == 0) {
      if (holds) out.push_back({EventKind::kStart, i});
      continue;
    }
    if (ms.phase == 1) {
      if (step->skill == ModelSkill::kMove && ms.leg == 0) {
        out.push_back({EventKind::kLeave, i});
      } else if (step->skill == ModelSkill::kMove && ms.leg == 1) {
        out.push_back({EventKind::kEnter, i});
      } else {
        out.push_back({EventKind::kAct, i});
      }
    } else if (!reactive || holds) {
      out.push_back({EventKind::kEnd, i});
    }
    if (halts) out.push_back({EventKind::kHalt, i});
    if (failures_ && ms.phase == 1 && step->skill != ModelSkill::kOther)
      out.push_back({EventKind::kFail, i});
  }
  for (std::size_t f = 0; f < flag_names_.size(); ++f) {
    const auto v = sensed(s, f);
    if (v && !(*v == s.flags[f])) out.push_back({EventKind::kSense, static_cast<int>(f)});
  }
  return out;
}

State AbstractSite::apply(const State& from, const Event& e, std::vector<Violation>& found) const {
  State s = from;
  if (e.kind == EventKind::kSense) {
    const std::size_t f = static_cast<std::size_t>(e.index);
    s.flags[f] = *sensed(from, f);
    return s;
  }
  const std::size_t m = static_cast<std::size_t>(e.index);
  MachineState& ms = s.machines[m];
  const ModelStep& step = *current(from, m);
  const std::string who = machine_ids_[m];
  switch (e.kind) {
    case EventKind::kStart:
      ms.phase = 1;
      switch (step.skill) {
        case ModelSkill::kLevel:
          if (const site::Machine* truck = site_.find_machine(step.place);
              truck != nullptr && site_.safety.level_needs_load) {
            const int loads = from.machines[machine_index(truck->id)].loads;
            if (loads <= 0)
              found.push_back(
                  {false, who + " levels the bed of " + truck->id +
                              (loads == 0 ? ", which is empty" : ", which no step has loaded") +
                              " (step " + std::to_string(step.number) + ")"});
          }
          check_reach(from, m, target_place(from, step.place), "level", step.number, found);
          ms.initial_pose = false;
          break;
        case ModelSkill::kExcavateAndRelease:
          check_reach(from, m, target_place(from, step.place), "excavate", step.number, found);
          ms.initial_pose = false;
          break;
        case ModelSkill::kGather:
          check_reach(from, m, target_place(from, step.place), "gather", step.number, found);
          ms.initial_pose = false;
          break;
        case ModelSkill::kInitialPose:
          ms.initial_pose = false;
          break;
        case ModelSkill::kMove:
          // A halted move goes on from where it stopped.
          if (ms.dest == kNowhere) {
            ms.dest = place_index(step.place);
            ms.leg = ms.dest == ms.place ? 2 : 0;
          }
          break;
        case ModelSkill::kDumpSoil:
          if (ms.loads == 0 && site_.safety.dump_needs_load)
            found.push_back(
                {false, who + " dumps while empty (step " + std::to_string(step.number) + ")"});
          break;
        case ModelSkill::kOther:
          break;
      }
      write(s, step.on_start);
      break;
    case EventKind::kLeave:
      ms.leg = 1;
      break;
    case EventKind::kEnter:
      ms.leg = 2;
      break;
    case EventKind::kAct:
      ms.phase = 2;
      if (step.skill == ModelSkill::kInitialPose) ms.initial_pose = true;
      if (step.skill == ModelSkill::kMove) {
        ms.place = ms.dest;
        ms.dest = kNowhere;
        ms.leg = 0;
      }
      if (step.skill == ModelSkill::kDumpSoil && ms.place != kNowhere) {
        if (ms.loads != 0 && !place(ms.place)->accepts_soil)
          found.push_back({true, who + " dumps its load at " + place(ms.place)->name +
                                     ", where the site takes no soil (step " +
                                     std::to_string(step.number) + ")"});
        int& soil = s.soil[static_cast<std::size_t>(ms.place)];
        soil = std::min(max_loads_, soil + std::max(ms.loads, 1));
        ms.loads = 0;
        ms.dumps = std::min(max_loads_, ms.dumps + 1);
      }
      if (step.skill == ModelSkill::kExcavateAndRelease) {
        if (const int source = place_index(step.place); source != kNowhere)
          dig(s, m, source, step, found);
        release(s, m, step, found);
      }
      break;
    case EventKind::kEnd:
      ms.phase = 0;
      ++ms.pc;
      write(s, step.on_done);
      break;
    case EventKind::kHalt:
      // The machine stops where it is; its step starts over once the gate holds.
      ms.phase = 0;
      break;
    case EventKind::kFail:
      // Stopped where it is (a move keeps its destination: stopped short of it); the
      // tree is over, with none of its later writes.
      ms.phase = 0;
      ms.failed = true;
      ms.pc = static_cast<int>(steps_of_[m].size());
      break;
    case EventKind::kSense:
      break;
  }
  check_state(s, found);
  return s;
}

// The bucket's soil goes into the named truck, or into whichever truck stands at the
// named place, or onto the named place (an error where the site takes no soil, and on
// the loading site when a release needs a truck there); each within the excavator's
// reach of where it stands.
void AbstractSite::release(State& s, std::size_t m, const ModelStep& step,
                           std::vector<Violation>& found) const {
  const std::string& who = machine_ids_[m];
  const std::string number = " (step " + std::to_string(step.number) + ")";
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
    const std::string& name = machine_ids_[static_cast<std::size_t>(truck)];
    if (ts.dest != kNowhere && is_loading(ts.dest) && site_.safety.release_needs_truck) {
      found.push_back({false, who + " releases soil toward " + name +
                                  ", which has not stopped at its loading pose" + number});
    } else if ((ts.dest != kNowhere || !is_loading(ts.place)) && site_.safety.release_needs_truck) {
      found.push_back({false, who + " releases soil toward " + name +
                                  ", which is not in the loading zone" + number});
    } else {
      check_reach(s, m, place(ts.dest != kNowhere ? ts.dest : ts.place), "release", step.number,
                  found);
      ts.loads = std::min(max_loads_, std::max(ts.loads, 0) + 1);
      ts.received = std::min(max_loads_, ts.received + 1);
      const std::optional<int> cap = bed_buckets_[static_cast<std::size_t>(truck)];
      if (cap && ts.loads > *cap)
        found.push_back({true, who + " loads " + name + " beyond its payload" + number + ": " +
                                   site_.why_overloaded(
                                       site_.machines[static_cast<std::size_t>(truck)], ts.loads)});
    }
    return;
  }
  const int at = place_index(step.release_place);
  if (at == kNowhere || (is_loading(at) && site_.safety.release_needs_truck)) {
    if (site_.safety.release_needs_truck)
      found.push_back(
          {false, who + " releases soil at " +
                      (step.release_place.empty() ? step.release_truck : step.release_place) +
                      " with no truck there" + number});
    return;
  }
  check_reach(s, m, place(at), "release", step.number, found);
  if (!place(at)->accepts_soil)
    found.push_back({true, who + " releases soil onto " + place(at)->name +
                               ", where the site takes no soil" + number});
  s.soil[static_cast<std::size_t>(at)] =
      std::min(max_loads_, s.soil[static_cast<std::size_t>(at)] + 1);
}

std::optional<int> AbstractSite::loads_left(const State& s, int p) const {
  const std::size_t i = static_cast<std::size_t>(p);
  if (!pile_buckets_[i]) return std::nullopt;
  return *pile_buckets_[i] + s.soil[i] - s.dug[i];
}

std::optional<double> AbstractSite::pile_volume(const State& s, int p) const {
  if (bucket_m3_ <= 0) return std::nullopt;
  const std::size_t i = static_cast<std::size_t>(p);
  return pile_m3_[i] + (s.soil[i] - s.dug[i]) * bucket_m3_;
}

void AbstractSite::dig(State& s, std::size_t m, int source, const ModelStep& step,
                       std::vector<Violation>& found) const {
  const std::size_t i = static_cast<std::size_t>(source);
  if (const std::optional<int> left = loads_left(s, source); left && *left <= 0) {
    std::string why = machine_ids_[m] + " digs at " + place_names_[i] + " (step " +
                      std::to_string(step.number) + "), where no soil is left: ";
    why += site_.why_dug_out(place_names_[i], s.soil[i], s.dug[i]);
    found.push_back({true, why});
  }
  // Counted past max_loads_ where a pile holds more, so that running out is seen.
  const int cap = std::max(max_loads_, loads_left(s, source).value_or(0) + s.dug[i] + 1);
  s.dug[i] = std::min(cap, s.dug[i] + 1);
}

const site::Place* AbstractSite::target_place(const State& s, const std::string& name) const {
  if (const int at = place_index(name); at != kNowhere) return place(at);
  for (std::size_t t = 0; t < s.machines.size(); ++t) {
    if (machine_ids_[t] != name) continue;
    const MachineState& ts = s.machines[t];
    return place(ts.dest != kNowhere ? ts.dest : ts.place);
  }
  return nullptr;
}

void AbstractSite::check_reach(const State& s, std::size_t m, const site::Place* target,
                               std::string_view role, int step,
                               std::vector<Violation>& found) const {
  const MachineState& ms = s.machines[m];
  const site::Place* stand = ms.dest == kNowhere ? place(ms.place) : nullptr;
  if (stand == nullptr || target == nullptr) return;
  if (auto why = site::out_of_reach(site_, site_.machines[m], *stand, *target, role))
    found.push_back({true, *why + " (step " + std::to_string(step) + ")"});
}

bool AbstractSite::finished(const State& s) const {
  for (std::size_t m = 0; m < s.machines.size(); ++m) {
    if (s.machines[m].failed || current(s, m) != nullptr) return false;
  }
  return true;
}

}  // namespace tandem::planner::internal
