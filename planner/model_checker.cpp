#include "planner/model_checker.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

#include "planner/action_sequence_printer.hpp"

namespace tandem::planner {
namespace {

constexpr int kNowhere = -1;

struct MachineState {
  int place = kNowhere;       ///< where it stands, or where a move started
  int dest = kNowhere;        ///< destination of a move under way, else kNowhere
  bool initial_pose = false;  ///< unknown at the start: a plan must put it there
  int loads = -1;             ///< bucket loads in a truck's bed; -1 unknown (not known empty)
  int pc = 0;                 ///< index into the machine's own steps
  int phase = 0;              ///< 0 idle, 1 started, 2 had its effect
};

struct State {
  std::vector<MachineState> machines;
  std::vector<int> soil;               ///< loads delivered per place
  std::vector<site::FlagValue> flags;  ///< generated flags (and default flags without a rule)

  [[nodiscard]] std::string key() const {
    std::string k;
    for (const MachineState& m : machines) {
      for (int v : {m.place, m.dest, int(m.initial_pose), m.loads, m.pc, m.phase})
        k.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    for (int v : soil) k.append(reinterpret_cast<const char*>(&v), sizeof v);
    for (const site::FlagValue& f : flags) {
      k += site::to_string(f);
      k += '\0';
    }
    return k;
  }
};

struct Event {
  int machine = 0;
  int what = 0;  // 0 start, 1 effect, 2 end
};

class Checker {
 public:
  Checker(const PlanModel& model, const site::Site& site, const VerifyOptions& options)
      : model_(model), site_(site), options_(options) {
    for (const site::Machine& m : site.machines) machine_ids_.push_back(m.id);
    steps_of_.resize(machine_ids_.size());
    for (std::size_t i = 0; i < model.steps.size(); ++i) {
      steps_of_[machine_index(model.steps[i].machine)].push_back(i);
    }
    for (const site::Place& p : site.places) place_names_.push_back(p.name);
    // Flags: every one a gate reads or a step writes, and every default flag.
    for (const site::DefaultFlag& d : site.default_flags) flag_index(d.name);
    for (const Effect& e : model.initial_writes) {
      flag_index(e.flag);
      writers_[e.flag];  // known, though no step writes it
    }
    for (const ModelStep& s : model.steps) {
      if (s.gate) {
        std::set<std::string> read;
        collect_flags(*s.gate, read);
        for (const std::string& f : read) {
          flag_index(f);
          readers_[f].insert(s.machine);
        }
      }
      for (const auto* list : {&s.on_start, &s.on_done}) {
        for (const Effect& e : *list) {
          flag_index(e.flag);
          writers_[e.flag].insert(s.machine);
        }
      }
    }
  }

  VerifyReport run();

 private:
  std::size_t machine_index(const std::string& id) const {
    return static_cast<std::size_t>(std::find(machine_ids_.begin(), machine_ids_.end(), id) -
                                    machine_ids_.begin());
  }
  int place_index(const std::string& name) const {
    auto it = std::find(place_names_.begin(), place_names_.end(), name);
    return it == place_names_.end() ? kNowhere : static_cast<int>(it - place_names_.begin());
  }
  std::size_t flag_index(const std::string& name) {
    auto it = std::find(flag_names_.begin(), flag_names_.end(), name);
    if (it != flag_names_.end()) return static_cast<std::size_t>(it - flag_names_.begin());
    flag_names_.push_back(name);
    const site::DefaultFlag* d = site_.find_default_flag(name);
    initial_flags_.push_back(d ? d->initial : site::FlagValue{false});
    return flag_names_.size() - 1;
  }
  const site::Place* place(int i) const {
    return i == kNowhere ? nullptr : &site_.places[static_cast<std::size_t>(i)];
  }
  bool is_loading(int i) const {
    return place(i) && place(i)->kind == site::PlaceKind::kLoadingSite;
  }
  bool is_truck(std::size_t m) const {
    return site_.machines[m].type == site::MachineType::kDumpTruck;
  }
  bool is_exclusive(int i) const { return i != kNowhere && site_.is_exclusive(*place(i)); }

  State initial_state() const {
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

  // What the flags read: stored values, sensing flags refreshed by refresh_sensing.
  site::FlagValue value(const State& s, std::size_t f) const { return s.flags[f]; }

  // Sensing recomputes a flag from what it sees: presence in a zone always; a bed's
  // load only while a truck stands in the zone (with none there it keeps its last
  // value, as the twin's honest sensing does); a pile's volume from soil delivered.
  void refresh_sensing(State& s) const {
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

  bool gate_holds(const State& s, const ModelStep& step) const {
    if (!step.gate) return true;
    return evaluate(*step.gate, [&](std::string_view name) -> std::optional<site::FlagValue> {
      auto it = std::find(flag_names_.begin(), flag_names_.end(), name);
      if (it == flag_names_.end()) return std::nullopt;
      return value(s, static_cast<std::size_t>(it - flag_names_.begin()));
    });
  }

  const ModelStep* current(const State& s, std::size_t m) const {
    const MachineState& ms = s.machines[m];
    if (ms.pc >= static_cast<int>(steps_of_[m].size())) return nullptr;
    return &model_.steps[steps_of_[m][static_cast<std::size_t>(ms.pc)]];
  }

  void write(State& s, const std::vector<Effect>& effects) {
    for (const Effect& e : effects) s.flags[flag_index(e.flag)] = e.value;
  }

  // Applies `e`; violations found on the way go to `found` (message only).
  State apply(const State& from, const Event& e, std::vector<std::string>& found);
  void check_state(const State& s, std::vector<std::string>& found) const;
  std::string describe(const State& before, const State& after, const Event& e) const;
  std::vector<std::string> trace(std::size_t state) const;
  void report(Finding::Kind kind, bool error, const std::string& message,
              std::vector<std::string> lines, int step = 0, const std::string& flag = "");
  // The trace to state `i` and then event `e` into `next`.
  std::vector<std::string> trace_through(std::size_t i, const Event& e, const State& next) const {
    std::vector<std::string> lines = trace(i);
    lines.push_back(std::to_string(lines.size() + 1) + ". " + describe(states_[i], next, e));
    return lines;
  }

  const PlanModel& model_;
  const site::Site& site_;
  VerifyOptions options_;
  std::vector<std::string> machine_ids_, place_names_, flag_names_;
  std::vector<site::FlagValue> initial_flags_;
  std::vector<std::vector<std::size_t>> steps_of_;
  std::map<std::string, std::set<std::string>> readers_, writers_;
  std::vector<State> states_;
  std::vector<std::pair<std::size_t, Event>> parent_;
  std::set<std::string> reported_;
  VerifyReport report_;
};

State Checker::apply(const State& from, const Event& e, std::vector<std::string>& found) {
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
      soil = std::min(options_.max_loads, soil + std::max(ms.loads, 1));
      ms.loads = 0;
    }
    if (step.skill == ModelSkill::kExcavateAndRelease) {
      // Into the named truck, or into whichever truck stands at the named place.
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
          ts.loads = std::min(options_.max_loads, std::max(ts.loads, 0) + 1);
        }
      } else if (const int at = place_index(step.release_place);
                 at != kNowhere && !is_loading(at)) {
        s.soil[static_cast<std::size_t>(at)] =
            std::min(options_.max_loads, s.soil[static_cast<std::size_t>(at)] + 1);
      } else if (site_.safety.release_needs_truck) {
        found.push_back(who + " releases soil at " +
                        (step.release_place.empty() ? step.release_truck : step.release_place) +
                        " with no truck there (step " + std::to_string(step.number) + ")");
      }
    }
  } else {
    ms.phase = 0;
    ++ms.pc;
    write(s, step.on_done);
  }
  refresh_sensing(s);
  check_state(s, found);
  return s;
}

void Checker::check_state(const State& s, std::vector<std::string>& found) const {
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

std::string Checker::describe(const State& before, const State& after, const Event& e) const {
  const std::size_t m = static_cast<std::size_t>(e.machine);
  const ModelStep& step = *current(before, m);
  static const char* kWhat[] = {"starts", "acts in", "ends"};
  std::string out = machine_ids_[m] + " " + kWhat[e.what] + " step " + std::to_string(step.number) +
                    " " + step.label;
  std::string changed;
  for (std::size_t f = 0; f < flag_names_.size(); ++f) {
    const site::FlagValue a = value(before, f), b = value(after, f);
    if (!(a == b))
      changed += (changed.empty() ? "" : ", ") + flag_names_[f] + "=" + site::to_string(b);
  }
  return changed.empty() ? out : out + " | " + changed;
}

std::vector<std::string> Checker::trace(std::size_t state) const {
  std::vector<std::string> lines;
  while (state != 0) {
    const auto& [p, e] = parent_[state];
    lines.push_back(describe(states_[p], states_[state], e));
    state = p;
  }
  std::reverse(lines.begin(), lines.end());
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i] = std::to_string(i + 1) + ". " + lines[i];
  return lines;
}

void Checker::report(Finding::Kind kind, bool error, const std::string& message,
                     std::vector<std::string> lines, int step, const std::string& flag) {
  if (!reported_.insert(std::string(to_string(kind)) + message).second) return;
  report_.findings.push_back({kind, error, message, step, flag, std::move(lines)});
}

std::string gate_text(const State& s, const ModelStep& step, const std::vector<std::string>& names,
                      const std::function<site::FlagValue(const State&, std::size_t)>& value) {
  std::set<std::string> read;
  collect_flags(*step.gate, read);
  std::string out = print_expr(*step.gate) + " (";
  bool first = true;
  for (std::size_t f = 0; f < names.size(); ++f) {
    if (!read.count(names[f])) continue;
    out += (first ? "" : ", ") + names[f] + "=" + site::to_string(value(s, f));
    first = false;
  }
  return out + ")";
}

VerifyReport Checker::run() {
  states_.push_back(initial_state());
  parent_.push_back({0, Event{}});
  std::unordered_map<std::string, std::size_t> seen{{states_[0].key(), 0}};
  std::vector<bool> started(model_.steps.size(), false);
  const std::size_t nf = flag_names_.size();
  std::vector<std::vector<char>> equal(nf, std::vector<char>(nf, 1));
  // ordered[a][b]: step a has acted whenever step b has started (other machines only).
  const std::size_t ns = model_.steps.size();
  std::vector<std::vector<char>> ordered(ns, std::vector<char>(ns, 1));
  std::vector<std::size_t> position(ns), owner(ns);
  for (std::size_t m = 0; m < steps_of_.size(); ++m) {
    for (std::size_t k = 0; k < steps_of_[m].size(); ++k) {
      position[steps_of_[m][k]] = k;
      owner[steps_of_[m][k]] = m;
    }
  }
  auto flag_value = [this](const State& st, std::size_t f) { return value(st, f); };
  {
    std::vector<std::string> found;
    check_state(states_[0], found);
    for (const std::string& f : found) report(Finding::Kind::kSafety, true, f, {});
  }
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (states_.size() > options_.max_states) {
      report_.complete = false;
      break;
    }
    const State s = states_[i];  // a copy: states_ grows below
    for (std::size_t b = 0; b < ns; ++b) {
      const MachineState& mb = s.machines[owner[b]];
      const bool b_started = mb.pc > static_cast<int>(position[b]) ||
                             (mb.pc == static_cast<int>(position[b]) && mb.phase >= 1);
      if (!b_started) continue;
      for (std::size_t a = 0; a < ns; ++a) {
        if (!ordered[a][b] || owner[a] == owner[b]) continue;
        const MachineState& ma = s.machines[owner[a]];
        const bool a_acted = ma.pc > static_cast<int>(position[a]) ||
                             (ma.pc == static_cast<int>(position[a]) && ma.phase == 2);
        if (!a_acted) ordered[a][b] = 0;
      }
    }
    // Flags are compared where no step is between its effect and its end: a flag a
    // step writes on_done lags the site by that one transition, which is no difference
    // in what it stands for.
    const bool stable = std::none_of(s.machines.begin(), s.machines.end(),
                                     [](const MachineState& m) { return m.phase == 2; });
    for (std::size_t f = 0; f < nf && stable; ++f) {
      const site::FlagValue vf = value(s, f);
      for (std::size_t g = 0; g < nf; ++g) {
        if (equal[f][g] && !(vf == value(s, g))) equal[f][g] = 0;
      }
    }
    bool moved = false, unfinished = false;
    std::string waiting;
    for (std::size_t m = 0; m < s.machines.size(); ++m) {
      const ModelStep* step = current(s, m);
      if (step == nullptr) continue;
      unfinished = true;
      const int phase = s.machines[m].phase;
      if (phase == 0 && !gate_holds(s, *step)) {
        waiting += (waiting.empty() ? "" : "; ") + machine_ids_[m] + " waits at step " +
                   std::to_string(step->number) + " " + step->label + " for " +
                   gate_text(s, *step, flag_names_, flag_value);
        continue;
      }
      moved = true;
      const Event e{static_cast<int>(m), phase};
      std::vector<std::string> found;
      const State n = apply(s, e, found);
      ++report_.transitions;
      if (phase == 0) started[steps_of_[m][static_cast<std::size_t>(s.machines[m].pc)]] = true;
      for (const std::string& f : found)
        report(Finding::Kind::kSafety, true, f, trace_through(i, e, n), step->number);
      if (step->gate && step->reactive_gate && phase < 2 && !gate_holds(n, *step)) {
        report(Finding::Kind::kRace, true,
               "step " + std::to_string(step->number) + " " + step->label + " (" + machine_ids_[m] +
                   ") falsifies its own gate " + print_expr(*step->gate) +
                   " while it runs: only timing decides " + "whether it completes",
               trace_through(i, e, n), step->number);
      }
      for (std::size_t o = 0; o < s.machines.size(); ++o) {
        const ModelStep* other = current(s, o);
        if (o == m || other == nullptr || s.machines[o].phase == 0 || !other->gate ||
            !other->reactive_gate)
          continue;
        if (gate_holds(s, *other) && !gate_holds(n, *other)) {
          report(Finding::Kind::kInterference, false,
                 "step " + std::to_string(step->number) + " of " + machine_ids_[m] +
                     " falsifies the gate " + print_expr(*other->gate) + " of running step " +
                     std::to_string(other->number) + " " + other->label + " (" + machine_ids_[o] +
                     ")",
                 trace_through(i, e, n), other->number);
        }
      }
      auto [it, fresh] = seen.emplace(n.key(), states_.size());
      if (fresh) {
        states_.push_back(n);
        parent_.push_back({i, e});
      }
    }
    if (!moved && unfinished)
      report(Finding::Kind::kDeadlock, true, "deadlock: " + waiting, trace(i));
  }
  report_.states = states_.size();
  for (std::size_t a = 0; a < ns; ++a) {
    for (std::size_t b = 0; b < ns; ++b) {
      if (owner[a] != owner[b] && ordered[a][b]) report_.orders.emplace_back(a, b);
    }
  }
  for (std::size_t k = 0; k < model_.steps.size(); ++k) {
    if (!started[k] && report_.complete) {
      report(Finding::Kind::kNeverRuns, false,
             "step " + std::to_string(model_.steps[k].number) + " " + model_.steps[k].label +
                 " can never start",
             {}, model_.steps[k].number);
    }
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const std::string& name = flag_names_[f];
    if (site_.find_default_flag(name) != nullptr) continue;
    const bool read = readers_.count(name) > 0, written = writers_.count(name) > 0;
    if (read && !written)
      report(Finding::Kind::kFlagNeverSet, true, name + " is read but no step sets it", {}, 0,
             name);
    if (written && !read)
      report(Finding::Kind::kFlagNeverRead, false, name + " is set but no step reads it", {}, 0,
             name);
    if (!read || !written) continue;
    std::string why;
    if (readers_[name].size() == 1 && writers_[name] == readers_[name]) {
      why = name + " only orders steps of " + *readers_[name].begin() +
            " with each other, which run in order anyway";
    } else {
      for (std::size_t g = 0; g < nf && why.empty(); ++g) {
        const bool other_kept = site_.find_default_flag(flag_names_[g]) != nullptr || g < f;
        if (g != f && other_kept && equal[f][g] &&
            (readers_.count(flag_names_[g]) || site_.find_default_flag(flag_names_[g]))) {
          why = name + " stands for the same state as " + flag_names_[g] +
                " (equal in every reachable state)";
        }
      }
    }
    if (!why.empty()) {
      report_.redundant_flags.push_back(name);
      report(Finding::Kind::kRedundantFlag, false, "redundant flag: " + why, {}, 0, name);
    }
  }
  if (!report_.complete) {
    report_.findings.push_back({Finding::Kind::kNeverRuns,
                                true,
                                "search stopped at " + std::to_string(options_.max_states) +
                                    " states: the plan is too large to verify completely",
                                0,
                                "",
                                {}});
  }
  return report_;
}

}  // namespace

std::string_view to_string(Finding::Kind kind) {
  switch (kind) {
    case Finding::Kind::kDeadlock:
      return "deadlock";
    case Finding::Kind::kSafety:
      return "safety";
    case Finding::Kind::kRace:
      return "race";
    case Finding::Kind::kInterference:
      return "interference";
    case Finding::Kind::kNeverRuns:
      return "never_runs";
    case Finding::Kind::kFlagNeverSet:
      return "flag_never_set";
    case Finding::Kind::kFlagNeverRead:
      return "flag_never_read";
    case Finding::Kind::kRedundantFlag:
      return "redundant_flag";
  }
  return "?";
}

bool VerifyReport::ok() const {
  return std::none_of(findings.begin(), findings.end(), [](const Finding& f) { return f.error; });
}

VerifyReport verify_model(const PlanModel& model, const site::Site& site,
                          const VerifyOptions& options) {
  return Checker(model, site, options).run();
}

}  // namespace tandem::planner
