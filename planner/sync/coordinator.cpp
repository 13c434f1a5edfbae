#include "planner/sync/task.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "planner/sequence/effect_inference.hpp"
#include "site/reach.hpp"

namespace tandem::planner {
namespace {

using site::MachineType;
using site::PlaceKind;
using Predicate = FlagMeaning::Predicate;

// A generated flag: its name, what it means, and its description.
struct GeneratedFlag {
  std::string name;
  FlagMeaning meaning;
  std::string description;
  bool explicit_effects = false;  ///< the coordinator writes its effects; none are inferred
};

// Writes the steps of a task one piece of work at a time, tracking where each machine
// stands, which truck is loaded and whose turn it is at the loading site, and adds the
// gates that order the machines; finish() adds the effects of the flags it generated.
class Coordinator {
 public:
  explicit Coordinator(const site::Site& site) : site_(site) {
    for (const site::Machine& m : site_.machines) {
      place_[m.id] = m.initial_place;
      if (m.type == MachineType::kExcavator && excavator_.empty()) excavator_ = m.id;
    }
  }

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }

  // The first place of this kind; fails when the site has none.
  std::string place_of_kind(PlaceKind kind) {
    if (auto name = first_place_of_kind(site_, kind)) return *name;
    fail("the site has no " + std::string(site::to_string(kind)));
    return "";
  }

  // --- actions ---------------------------------------------------------------------

  void excavate_to_place(int times, const std::string& dest, const std::string& source) {
    if (!reachable("excavate", dig_place(source)) || !reachable("release", dest) ||
        !has_soil(dig_place(source), times)) {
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

  void load(const std::string& truck, int loads, const std::string& source = "") {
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

  // A truck whose turn at the loading site comes after another's waits at its parking
  // place, not where it dumped: the other truck comes to the dumping site next, and the
  // way back from the parking place does not cross the loaded truck's way out.
  void queue(const std::string& truck, const std::string& loading) {
    const site::Machine* m = site_.find_machine(truck);
    if (m == nullptr || site_.find_path(truck, m->initial_place, loading) == nullptr) return;
    park(truck, "Wait at " + m->initial_place + " for the turn at " + loading + ".");
  }

  // Sends a dump truck from where it stands to its parking place (where it started, a
  // parking); false when it cannot go there.
  bool park(const std::string& truck, std::string why) {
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

  void transport(const std::string& truck, std::string dest) {
    if (dest.empty()) dest = place_of_kind(PlaceKind::kDumpingSite);
    if (!ok()) return;
    if (!loaded_[truck]) load(truck, 1);
    leave(truck, dest);
    dump_soil(truck);
  }

  void dump_at(const std::string& truck, const std::string& at) {
    if (!at.empty() && place_[truck] != at) leave(truck, at);
    dump_soil(truck);
  }

  void move_machine(const std::string& machine, const std::string& to) {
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

  void initial_pose() {
    // Already there: a second initial_pose would clear the flag the trucks move on
    // while it runs, for nothing.
    if (in_initial_) return;
    add(excavator(), "initial_pose", {}, std::nullopt, "Return to the initial pose.");
    in_initial_ = true;
  }

  void level(const std::optional<std::string>& truck, const std::string& place) {
    // Leveling the bed of a truck just loaded: stay at the truck, so the initial pose
    // that would let it leave comes only after the leveling.
    if (truck && ok() && !seq_.steps.empty() && seq_.steps.size() - 1 == last_visit_done_ &&
        seq_.steps.back().skill == "initial_pose" && seq_.steps.back().on_done.empty()) {
      seq_.steps.pop_back();
    }
    if (truck) {
      const std::string loading = place_of_kind(PlaceKind::kLoadingSite);
      if (ok() && place_[*truck] != loading) {
        fail(*truck + " is at " + place_[*truck] +
             " when its bed is to be levelled: the excavator " + "levels a bed only at " + loading);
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

  void gather(const std::string& place) {
    if (!reachable("gather", place)) return;
    worked_elsewhere_ = true;
    add(excavator(), "gather", {place}, until_loading_clear(), "Gather the soil at " + place + ".");
    in_initial_ = false;
  }

  // Whether the excavator, where it stands, has a record for `role` at `place` (the
  // pose to dig or release there); fails with the reason when not.
  bool reachable(const std::string& role, const std::string& place) {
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

  // Whether there is soil for `buckets` more digs at `place`: the ground of an
  // excavation point, the buckets of a pile of the site's terrain, or soil the plan put
  // there before, less what it dug there. A bucket dug elsewhere scrapes bare ground: on
  // the twin it carries too little for sensing to see a truck loaded, and the truck
  // waits for ever. The verifier counts the same way (site::Site::pile_buckets).
  bool has_soil(const std::string& place, int buckets) {
    if (!ok() || site_.find_place(place) == nullptr) return false;
    const std::optional<int> pile = site_.pile_buckets(place);
    if (!pile || *pile + put_[place] - dug_[place] >= buckets) return true;
    fail("there is no soil for " + std::to_string(buckets) + " more bucket" +
         (buckets == 1 ? "" : "s") + " at " + place + ": " +
         site_.why_dug_out(place, put_[place], dug_[place]));
    return false;
  }

  // The gate of the excavator's first work away from the loading site after a truck was
  // sent off from it: the truck leaves only while the excavator is in its initial pose,
  // so the excavator waits until it has left. Nullopt when no truck is leaving.
  std::optional<FlagExpr> until_loading_clear() {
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

  /// The task's steps still to come, so that a gate can tell a truck's last trip.
  void set_remaining(std::vector<TaskStep> steps) { remaining_ = std::move(steps); }
  bool loads_after(const std::string& truck) const {
    return std::any_of(remaining_.begin(), remaining_.end(), [&](const TaskStep& t) {
      return t.machine == truck &&
             (t.kind == TaskStep::Kind::kLoad || t.kind == TaskStep::Kind::kTransport);
    });
  }

  [[nodiscard]] const std::string& excavator() {
    if (excavator_.empty()) fail("the site has no excavator");
    return excavator_;
  }

  void fail(const std::string& message) {
    if (error_.empty()) error_ = message;
  }

  /// The sequence, with effects from each generated flag's meaning.
  ActionSequence finish() {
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

 private:
  // Removes a generated flag and every comparison on it.
  void drop_flag(const std::string& name) {
    for (Step& s : seq_.steps) {
      if (s.depends_on) s.depends_on = without_flag(*s.depends_on, name);
    }
    flags_.erase(std::remove_if(flags_.begin(), flags_.end(),
                                [&](const GeneratedFlag& f) { return f.name == name; }),
                 flags_.end());
  }

  void add(const std::string& machine, const std::string& skill, std::vector<std::string> args,
           std::optional<FlagExpr> gate, std::string reasoning) {
    if (!ok() || machine.empty()) return;
    // A machine drives only along the site's paths: a move with none is refused here,
    // with the places named, rather than planned and refused by the compiler.
    if (skill == "move" && !args.empty() && place_[machine] != args.front() &&
        site_.find_path(machine, place_[machine], args.front()) == nullptr) {
      fail("the site has no path for " + machine + " from " + place_[machine] + " to " +
           args.front());
      return;
    }
    if (skill == "move" && !args.empty()) ++visits_[machine][args.front()];
    Step s;
    s.number = static_cast<int>(seq_.steps.size()) + 1;
    s.skill = skill;
    s.arguments.push_back({"", machine, {}});
    for (std::string& a : args) s.arguments.push_back({"", std::move(a), {}});
    s.depends_on = std::move(gate);
    s.reasoning = std::move(reasoning);
    seq_.steps.push_back(std::move(s));
  }

  void ensure_initial_pose() {
    if (!in_initial_) initial_pose();
  }

  void move(const std::string& truck, const std::string& to, FlagExpr gate, std::string why) {
    add(truck, "move", {to}, std::move(gate), std::move(why));
    place_[truck] = to;
  }

  // A loaded truck leaves the loading site once sensing sees the load and the
  // excavator is back in its initial pose.
  void leave(const std::string& truck, const std::string& to) {
    const std::string loading = place_of_kind(PlaceKind::kLoadingSite);
    if (place_[truck] == loading) leaving_ = truck;
    std::optional<FlagExpr> gate;
    // A dumping site holds one truck: one still standing there where it dumped goes
    // back to its parking place first, and this one sets off once it has left.
    std::optional<FlagExpr> clear;
    const site::Place* dest = site_.find_place(to);
    std::vector<std::string> standing;  // other trucks at that dumping site
    for (const auto& [other, at] : place_) {
      if (other != truck && at == to && dest != nullptr && dest->kind == PlaceKind::kDumpingSite)
        standing.push_back(other);
    }
    std::vector<std::string> handoffs;  // flags this move clears once it is in
    for (const std::string& other : standing) {
      // A truck back at `to` for a second time has had its LEFT flag true since it left
      // the first time, until it set off again: read then, it would let this truck in
      // while the other still stands there. Its parking move says so instead, for this
      // visit only.
      const bool stale_left = visits_[other][to] > 1;
      const std::size_t before = seq_.steps.size();
      if (!park(other, "Make way at " + to + " for the next truck.")) continue;
      FlagExpr left = compare(left_flag(other, to), true);
      if (stale_left && seq_.steps.size() > before) {
        const std::string made_way = made_way_flag(other, truck);
        seq_.steps.back().on_done.push_back({made_way, true, {}});
        handoffs.push_back(made_way);
        left = compare(made_way, true);
      }
      clear = clear ? conj(std::move(*clear), std::move(left)) : std::move(left);
    }
    if (place_[truck] == loading && loaded_[truck]) {
      // SENSING_LOADED_FLG alone is not enough on a second trip: right after the truck
      // comes back it may still hold the last trip's value. The excavator's own flag
      // says this trip's loading is done.
      gate = conj(conj(compare("SENSING_LOADED_FLG", true), compare(loaded_flag(truck), true)),
                  compare(initial_flag(), true));
    }
    if (clear) gate = gate ? conj(std::move(*gate), std::move(*clear)) : std::move(*clear);
    add(truck, "move", {to}, std::move(gate), "Carry the load to " + to + ".");
    place_[truck] = to;
    // Cleared once it is in, not as it starts: the move's gate reads them while it runs.
    for (std::string& f : handoffs) seq_.steps.back().on_done.push_back({std::move(f), false, {}});
  }

  void dump_soil(const std::string& truck) {
    put_[place_[truck]] += bed_[truck];
    bed_[truck] = 0;
    add(truck, "dump_soil", {}, std::nullopt, "Dump the soil here.");
    loaded_[truck] = false;
  }

  std::string dig_place(const std::string& source) {
    std::string place = planner::dig_place(site_, place_[excavator_], source);
    if (place.empty()) fail("the site has no mound");
    return place;
  }

  static FlagExpr compare(const std::string& flag, bool value) {
    FlagExpr e;
    e.kind = FlagExpr::Kind::kCompare;
    e.flag = flag;
    e.value = value;
    return e;
  }
  static FlagExpr conj(FlagExpr a, FlagExpr b) {
    FlagExpr e;
    e.kind = FlagExpr::Kind::kAnd;
    if (a.kind == FlagExpr::Kind::kAnd) {
      e.operands = std::move(a.operands);
    } else {
      e.operands.push_back(std::move(a));
    }
    e.operands.push_back(std::move(b));
    return e;
  }

  std::string machine_word(const std::string& id) const {
    const site::Machine* m = site_.find_machine(id);
    if (m->type == MachineType::kExcavator) return "EXCAVATOR";
    const auto trucks = site_.machines_of_type(MachineType::kDumpTruck);
    if (trucks.size() == 1) return "DUMPTRUCK";
    for (std::size_t k = 0; k < trucks.size(); ++k) {
      if (trucks[k]->id == id) return "DUMPTRUCK_" + std::to_string(k + 1);
    }
    return "DUMPTRUCK";
  }
  static std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
    return s;
  }
  std::string remember(std::string name, FlagMeaning meaning, std::string description) {
    const bool known = std::any_of(flags_.begin(), flags_.end(),
                                   [&](const GeneratedFlag& f) { return f.name == name; });
    if (!known) flags_.push_back({name, std::move(meaning), std::move(description)});
    return name;
  }
  std::string initial_flag() {
    return remember("EXCAVATOR_INITIAL_POSE_FLG", {Predicate::kInitialPose, excavator_, ""},
                    "True when the excavator is in its initial pose; False otherwise.");
  }
  std::string at_flag(const std::string& truck, const std::string& place) {
    return remember(machine_word(truck) + "_AT_" + upper(place) + "_FLG",
                    {Predicate::kAt, truck, place},
                    "True when " + truck + " is at " + place + "; False otherwise.");
  }
  std::string loaded_flag(const std::string& truck) {
    return remember(
        "EXCAVATOR_LOADED_" + machine_word(truck) + "_FLG", {Predicate::kLoaded, truck, ""},
        "True when the excavator has loaded " + truck + " on this trip; False once it has dumped.");
  }
  std::string ready_flag(const std::string& truck) {
    const std::string name = "EXCAVATOR_READY_FOR_" + machine_word(truck) + "_FLG";
    const bool known = std::any_of(flags_.begin(), flags_.end(),
                                   [&](const GeneratedFlag& f) { return f.name == name; });
    if (!known) {
      flags_.push_back({name,
                        {},
                        "True when the excavator is done with the truck before " + truck +
                            " and ready to load it; False once " + truck + " is in.",
                        true});
    }
    return name;
  }
  // Set by `other`'s move away from a dumping site it stood at, cleared once `truck`
  // is in: "other has made way for truck there on this visit".
  std::string made_way_flag(const std::string& other, const std::string& truck) {
    const std::string name = machine_word(other) + "_MADE_WAY_FOR_" + machine_word(truck) + "_FLG";
    const bool known = std::any_of(flags_.begin(), flags_.end(),
                                   [&](const GeneratedFlag& f) { return f.name == name; });
    if (!known) {
      flags_.push_back({name,
                        {},
                        "True when " + other + " has moved off the dumping site it stood at for " +
                            truck + "; False once " + truck + " is in.",
                        true});
    }
    return name;
  }
  std::string left_flag(const std::string& truck, const std::string& place) {
    return remember(machine_word(truck) + "_LEFT_" + upper(place) + "_FLG",
                    {Predicate::kLeft, truck, place},
                    "True when " + truck + " has left " + place +
                        " and is not heading back; "
                        "False otherwise.");
  }

  const site::Site& site_;
  std::string excavator_;
  std::map<std::string, std::string> place_;
  std::map<std::string, bool> loaded_;
  std::map<std::string, int> put_, dug_;  // bucket loads the plan put on / dug at each place
  std::map<std::string, int> bed_;        // bucket loads in each truck's bed
  std::string leaving_;  // a truck sent off the loading site the excavator has not waited for
  bool worked_elsewhere_ =
      false;  // the excavator did work away from the loading site since the last visit
  std::vector<TaskStep> remaining_;  // the task's steps after the one being written
  bool in_initial_ = false;
  std::string last_truck_at_loading_;
  std::size_t last_visit_done_ = 0;   // the initial_pose step ending the last loading visit
  std::map<std::string, int> trips_;  // loading visits per truck
  std::map<std::string, std::map<std::string, int>> visits_;  // moves per machine and place
  std::vector<GeneratedFlag> flags_;
  ActionSequence seq_;
  std::string error_;
};

// A truck step must name a dump truck of the site: the protocol's flags are per truck.
bool is_truck(const site::Site& site, const std::string& id) {
  const site::Machine* m = site.find_machine(id);
  return m != nullptr && m->type == MachineType::kDumpTruck;
}

}  // namespace

std::string dig_place(const site::Site& site, const std::string& stand, const std::string& source) {
  if (!source.empty()) return source;
  const site::Place* at = site.find_place(stand);
  if (at != nullptr && !at->record_for("excavate", at->name).empty()) return at->name;
  return first_place_of_kind(site, PlaceKind::kMound).value_or("");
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
