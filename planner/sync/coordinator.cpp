// The coordinator's actions: each piece of work of a task written as steps, with
// the gates that order the machines at the loading site.

#include <algorithm>

#include "planner/sync/coordinator.hpp"
#include "site/reach.hpp"

namespace tandem::planner {
namespace detail {

std::string Coordinator::place_of_kind(PlaceKind kind) {
  if (auto name = first_place_of_kind(site_, kind)) return *name;
  fail("the site has no " + std::string(site::to_string(kind)));
  return "";
}

void Coordinator::excavate_to_place(int times, const std::string& dest, const std::string& source) {
  if (!reachable("excavate", dig_place(source)) || !reachable("release", dest) ||
      !has_soil(dig_place(source), times)) {
    return;
  }
  if (const site::Place* p = site_.find_place(dest);
      p != nullptr && p->kind == PlaceKind::kLoadingSite) {
    fail("soil released at " + dest + " goes into a truck's bed: say which truck it loads");
    return;
  }
  // A truck loaded and waiting at the loading site to leave later: its way out is gated
  // on the excavator's initial pose, which this work leaves while the truck may already
  // be setting off (the verifier finds them both moving).
  const std::string loading = place_of_kind(PlaceKind::kLoadingSite);
  for (const auto& [truck, at] : place_) {
    if (at != loading || !loaded_[truck] || !leaves_later(truck)) continue;
    fail("the excavator's work at " + dest + " while " + truck + " waits loaded at " + loading +
         " is not coordinated (the truck could set off while "
         "the excavator swings): put that work before the loading or after the truck has left");
    return;
  }
  dug_[dig_place(source)] += times;
  put_[dest] += times;
  for (int k = 0; k < times; ++k) {
    worked_elsewhere_ = true;
    add(excavator(), "excavate_and_release", {dig_place(source), dest}, until_loading_clear(),
        "Excavate and release the soil at " + dest + ".");
  }
  in_initial_ = false;
}

void Coordinator::load(const std::string& truck, int loads, const std::string& source) {
  const std::string loading = place_of_kind(PlaceKind::kLoadingSite);
  if (!ok() || !reachable("excavate", dig_place(source)) || !reachable("release", loading) ||
      !has_soil(dig_place(source), loads)) {
    return;
  }
  if (const site::Machine* m = site_.find_machine(truck)) {
    const std::optional<int> cap = site_.bed_buckets(*m);
    if (cap && bed_[truck] + loads > *cap) {
      fail(truck + " cannot take " + std::to_string(bed_[truck] + loads) +
           " buckets: " + site_.why_overloaded(*m, bed_[truck] + loads));
      return;
    }
  }
  // Loaded again before it dumps, still standing at the loading site: the same visit
  // goes on when nothing came between, else the truck could not tell which load
  // completes it (its way out opens after the first).
  const bool topping_up = loaded_[truck] && place_[truck] == loading;
  if (topping_up) {
    const bool same_visit = last_truck_at_loading_ == truck && !seq_.steps.empty() &&
                            seq_.steps.size() - 1 == last_visit_done_ &&
                            seq_.steps.back().skill == "initial_pose" &&
                            seq_.steps.back().on_done.empty();
    if (!same_visit) {
      fail(truck +
           " is loaded again before it dumps, with other work of the excavator "
           "between the loads: nothing would tell " +
           truck +
           " which load completes it, "
           "and it could leave after the first. Load it in one go, or send it off between "
           "the loads");
      return;
    }
    seq_.steps.pop_back();  // the pose that let it leave comes after the last load
  }
  dug_[dig_place(source)] += loads;
  bed_[truck] += loads;
  leaving_.clear();  // a load waits on its own truck's arrival, not on the last one leaving
  if (!topping_up) ensure_initial_pose();
  if (place_[truck] != loading) {
    FlagExpr gate = compare(initial_flag(), true);
    const bool turn = !last_truck_at_loading_.empty() && last_truck_at_loading_ != truck;
    if (turn && place_[last_truck_at_loading_] == loading) {
      // The loading site holds one truck, and the one there is never sent on first.
      fail(last_truck_at_loading_ + " stays at " + loading + " (nothing sends it on before " +
           truck + " is to be loaded), and " + loading + " holds one truck: send " +
           last_truck_at_loading_ + " somewhere first, or load " + truck + " before it");
      return;
    }
    if (turn) queue(truck, loading);
    if (turn) {
      // Trucks take turns: this one goes in once the excavator is done with the one
      // before it (its LEFT flag alone may still be true from an earlier visit of
      // that truck, which would let this one in out of turn) and that one has left.
      const std::string ready = ready_flag(truck);
      seq_.steps[last_visit_done_].on_done.push_back({ready, true, {}});
      gate = conj(conj(std::move(gate), compare(ready, true)),
                  compare(left_flag(last_truck_at_loading_, loading), true));
    }
    // The excavator worked elsewhere before this visit: its initial-pose flag was true
    // before that work too, and a truck moving in on it then would meet the excavator
    // leaving the pose. The truck waits for the pose that ends the work.
    const bool after_work = !turn && worked_elsewhere_;
    if (after_work) {
      const std::string ready = ready_flag(truck);
      for (std::size_t k = seq_.steps.size(); k-- > 0;) {
        if (seq_.steps[k].machine() != excavator_) continue;
        seq_.steps[k].on_done.push_back({ready, true, {}});
        break;
      }
      gate = conj(std::move(gate), compare(ready, true));
    }
    worked_elsewhere_ = false;
    move(truck, loading, std::move(gate), "Move next to the excavator once it is safe.");
    // Cleared once it is in, not as it starts: the move's gate reads it while it runs.
    if (turn || after_work) seq_.steps.back().on_done.push_back({ready_flag(truck), false, {}});
  }
  last_truck_at_loading_ = truck;
  if (!topping_up) ++trips_[truck];
  for (int k = 0; k < loads; ++k) {
    FlagExpr gate =
        conj(compare(at_flag(truck, loading), true), compare("SENSING_ARRIVAL_FLG", true));
    // The first load of a trip waits until the truck has dumped the last one: on a
    // repeat the truck is still at the loading site, waiting to leave, when the
    // excavator reaches the next trip's load.
    if (k == 0 && !topping_up) gate = conj(std::move(gate), compare(loaded_flag(truck), false));
    add(excavator(), "excavate_and_release", {dig_place(source), truck}, std::move(gate),
        "Excavate and load the soil onto " + truck + ".");
    in_initial_ = false;
  }
  add(excavator(), "initial_pose", {}, std::nullopt,
      "Return to the initial pose so that the truck may leave.");
  last_visit_done_ = seq_.steps.size() - 1;
  in_initial_ = true;
  loaded_[truck] = true;
}

void Coordinator::queue(const std::string& truck, const std::string& loading) {
  const site::Machine* m = site_.find_machine(truck);
  if (m == nullptr || site_.find_path(truck, m->initial_place, loading) == nullptr) return;
  park(truck, "Wait at " + m->initial_place + " for the turn at " + loading + ".");
}

bool Coordinator::park(const std::string& truck, std::string why) {
  const site::Machine* m = site_.find_machine(truck);
  if (m == nullptr || m->type != MachineType::kDumpTruck) return false;
  const std::string& parking = m->initial_place;
  const site::Place* place = site_.find_place(parking);
  if (place == nullptr || place->kind != PlaceKind::kParking) return false;
  if (place_[truck] == parking) return true;
  if (site_.find_path(truck, place_[truck], parking) == nullptr) return false;
  add(truck, "move", {parking}, std::nullopt, std::move(why));
  place_[truck] = parking;
  return true;
}

void Coordinator::transport(const std::string& truck, std::string dest) {
  if (dest.empty()) dest = place_of_kind(PlaceKind::kDumpingSite);
  if (!ok()) return;
  if (!loaded_[truck]) load(truck, 1);
  leave(truck, dest);
  dump_soil(truck);
}

void Coordinator::dump_at(const std::string& truck, const std::string& at) {
  if (!at.empty() && place_[truck] != at) leave(truck, at);
  dump_soil(truck);
}

void Coordinator::move_machine(const std::string& machine, const std::string& to) {
  if (place_[machine] == to) return;  // already there
  const site::Machine* m = site_.find_machine(machine);
  if (m == nullptr) {
    fail("the site has no machine '" + machine + "'");
    return;
  }
  if (m->type == MachineType::kExcavator) {
    worked_elsewhere_ = true;
    add(machine, "move", {to}, until_loading_clear(), "Move to " + to + ".");
    place_[machine] = to;
    return;
  }
  if (to == place_of_kind(PlaceKind::kLoadingSite)) {
    // The loading site holds one truck: one there already must have been sent on, and
    // this one goes in once it has left.
    FlagExpr gate = compare(initial_flag(), true);
    for (const auto& [other, at] : place_) {
      if (other == machine || at != to) continue;
      fail(other + " is at " + to + " and nothing sends it on before " + machine +
           " is to go there: " + to + " holds one truck");
      return;
    }
    if (!last_truck_at_loading_.empty() && last_truck_at_loading_ != machine)
      gate = conj(std::move(gate), compare(left_flag(last_truck_at_loading_, to), true));
    move(machine, to, std::move(gate), "Move to the loading site once it is safe.");
    last_truck_at_loading_ = machine;
  } else {
    leave(machine, to);
  }
}

void Coordinator::initial_pose() {
  // Already there: a second initial_pose would clear the flag the trucks move on
  // while it runs, for nothing.
  if (in_initial_) return;
  add(excavator(), "initial_pose", {}, std::nullopt, "Return to the initial pose.");
  in_initial_ = true;
}

void Coordinator::level(const std::optional<std::string>& truck, const std::string& place) {
  // Leveling the bed of a truck just loaded: stay at the truck, so the initial pose
  // that would let it leave comes only after the leveling.
  if (truck && ok() && !seq_.steps.empty() && seq_.steps.size() - 1 == last_visit_done_ &&
      seq_.steps.back().skill == "initial_pose" && seq_.steps.back().on_done.empty()) {
    seq_.steps.pop_back();
  }
  if (truck) {
    const std::string loading = place_of_kind(PlaceKind::kLoadingSite);
    if (ok() && place_[*truck] != loading) {
      fail(*truck + " is at " + place_[*truck] + " when its bed is to be levelled: the excavator " +
           "levels a bed only at " + loading);
      return;
    }
    if (!reachable("level", loading)) return;
    add(excavator(), "level", {*truck}, compare(at_flag(*truck, loading), true),
        "Level the soil on the bed of " + *truck + ".");
  } else {
    if (!reachable("level", place)) return;
    worked_elsewhere_ = true;
    add(excavator(), "level", {place}, until_loading_clear(), "Level the soil at " + place + ".");
  }
  in_initial_ = false;
  // The truck leaves only once the excavator is clear again.
  if (truck) initial_pose();
}

void Coordinator::gather(const std::string& place) {
  if (!reachable("gather", place)) return;
  worked_elsewhere_ = true;
  add(excavator(), "gather", {place}, until_loading_clear(), "Gather the soil at " + place + ".");
  in_initial_ = false;
}

bool Coordinator::reachable(const std::string& role, const std::string& place) {
  const site::Place* p = site_.find_place(place);
  if (!ok() || excavator_.empty()) return false;
  if (p == nullptr) {
    fail("the site has no place '" + place + "'");
    return false;
  }
  const std::string what = role == "excavate"  ? "dig at "
                           : role == "release" ? "release soil at "
                                               : role + " at ";
  if (!p->record_for(role, place_[excavator_]).empty()) {
    // The record is not enough: the place must lie within the excavator's reach of
    // where it stands, as the verifier holds it (site::out_of_reach, one definition).
    const site::Machine* m = site_.find_machine(excavator_);
    const site::Place* stand = site_.find_place(place_[excavator_]);
    if (m == nullptr || stand == nullptr) return true;
    const std::optional<std::string> why = site::out_of_reach(site_, *m, *stand, *p, role);
    if (!why) return true;
    fail(*why);
    return false;
  }
  fail("the excavator cannot " + what + place + " from " + place_[excavator_] +
       ": the site has no '" + role + "' record for it");
  return false;
}

bool Coordinator::has_soil(const std::string& place, int buckets) {
  if (!ok() || site_.find_place(place) == nullptr) return false;
  const std::optional<int> pile = site_.pile_buckets(place);
  if (!pile || *pile + put_[place] - dug_[place] >= buckets) return true;
  fail("there is no soil for " + std::to_string(buckets) + " more bucket" +
       (buckets == 1 ? "" : "s") + " at " + place + ": " +
       site_.why_dug_out(place, put_[place], dug_[place]));
  return false;
}

std::optional<FlagExpr> Coordinator::until_loading_clear() {
  if (leaving_.empty()) return std::nullopt;
  const std::string truck = std::exchange(leaving_, "");
  // Its LEFT flag says "left and not heading back": between two of its trips it never
  // turns true, and there is no flag yet for "out of the loading zone this trip".
  if (loads_after(truck)) {
    fail("the excavator's work between two trips of " + truck +
         " is not coordinated (it would wait for the truck to leave for good, and the truck "
         "for the excavator): put that work before the first trip or after the last");
    return std::nullopt;
  }
  return compare(left_flag(truck, place_of_kind(PlaceKind::kLoadingSite)), true);
}

bool Coordinator::leaves_later(const std::string& truck) const {
  return std::any_of(remaining_.begin(), remaining_.end(), [&](const TaskStep& t) {
    return t.machine == truck &&
           (t.kind == TaskStep::Kind::kMove || t.kind == TaskStep::Kind::kTransport ||
            t.kind == TaskStep::Kind::kDumpAt);
  });
}

bool Coordinator::loads_after(const std::string& truck) const {
  return std::any_of(remaining_.begin(), remaining_.end(), [&](const TaskStep& t) {
    return t.machine == truck &&
           (t.kind == TaskStep::Kind::kLoad || t.kind == TaskStep::Kind::kTransport);
  });
}

const std::string& Coordinator::excavator() {
  if (excavator_.empty()) fail("the site has no excavator");
  return excavator_;
}

void Coordinator::fail(const std::string& message) {
  if (error_.empty()) error_ = message;
}

ActionSequence Coordinator::finish() {
  // Trucks wait for the excavator's initial pose only where the excavator works.
  const bool excavator_works =
      std::any_of(seq_.steps.begin(), seq_.steps.end(),
                  [&](const Step& s) { return s.machine() == excavator_; });
  if (!excavator_works) drop_flag("EXCAVATOR_INITIAL_POSE_FLG");
  // The "loaded this trip" flags guard against a SENSING_LOADED_FLG still true from
  // an earlier load when a truck arrives; with a single loading in the whole plan
  // there is no earlier load, and the flags would be redundant.
  int loadings = 0;
  for (const auto& [truck, trips] : trips_) loadings += trips;
  if (loadings <= 1) {
    for (const auto& [truck, trips] : trips_) drop_flag(loaded_flag(truck));
  }
  for (const GeneratedFlag& f : flags_) {
    if (f.explicit_effects) {
      seq_.flags.push_back({f.name, f.description, {}});
      continue;
    }
    for (const InferredEffect& e : infer_effects(seq_, site_, f.name, f.meaning)) {
      Step& s = seq_.steps[e.step_index];
      (e.on_start ? s.on_start : s.on_done).push_back(e.effect);
    }
    seq_.flags.push_back({f.name, f.description, {}});
  }
  return seq_;
}

}  // namespace detail

namespace {

using detail::Coordinator;

// A truck step must name a dump truck of the site: the protocol's flags are per truck.
bool is_truck(const site::Site& site, const std::string& id) {
  const site::Machine* m = site.find_machine(id);
  return m != nullptr && m->type == site::MachineType::kDumpTruck;
}

}  // namespace

std::string dig_place(const site::Site& site, const std::string& stand, const std::string& source) {
  if (!source.empty()) return source;
  const site::Place* at = site.find_place(stand);
  if (at != nullptr && !at->record_for("excavate", at->name).empty()) return at->name;
  return first_place_of_kind(site, site::PlaceKind::kMound).value_or("");
}

std::optional<std::string> first_place_of_kind(const site::Site& site, site::PlaceKind kind) {
  for (const site::Place& p : site.places) {
    if (p.kind == kind) return p.name;
  }
  return std::nullopt;
}

CoordinatedPlan coordinate(const Task& task, const site::Site& site) {
  Coordinator c(site);
  for (std::size_t k = 0; k < task.steps.size(); ++k) {
    const TaskStep& t = task.steps[k];
    if (!c.ok()) break;
    c.set_remaining({task.steps.begin() + static_cast<std::ptrdiff_t>(k) + 1, task.steps.end()});
    using Kind = TaskStep::Kind;
    const bool truck_step = t.kind == Kind::kLoad || t.kind == Kind::kTransport ||
                            t.kind == Kind::kDumpAt || t.kind == Kind::kLevelBed;
    if (truck_step && !is_truck(site, t.machine)) {
      c.fail("'" + t.machine + "' is not a dump truck of the site");
      break;
    }
    if ((t.kind == Kind::kExcavateTo || t.kind == Kind::kLoad) && t.count < 1) {
      c.fail("a count of " + std::to_string(t.count) + " buckets: there must be at least one");
      break;
    }
    switch (t.kind) {
      case Kind::kExcavateTo:
        c.excavate_to_place(t.count, t.place, t.source);
        break;
      case Kind::kLoad:
        c.load(t.machine, t.count, t.source);
        break;
      case Kind::kTransport:
        c.transport(t.machine, t.place);
        break;
      case Kind::kDumpAt:
        c.dump_at(t.machine, t.place);
        break;
      case Kind::kMove:
        c.move_machine(t.machine, t.place);
        break;
      case Kind::kInitialPose:
        c.initial_pose();
        break;
      case Kind::kLevelBed:
        c.level(t.machine, "");
        break;
      case Kind::kLevelPlace:
        c.level(std::nullopt, t.place);
        break;
      case Kind::kGather:
        c.gather(t.place);
        break;
    }
  }
  CoordinatedPlan out;
  if (!c.ok()) {
    out.error = c.error();
    return out;
  }
  out.sequence = c.finish();
  return out;
}

}  // namespace tandem::planner
