// The coordinator's generated flags (where a truck is, whether it is loaded, ready,
// has made way or has left) and the moves gated on them.

#include <algorithm>

#include "planner/sync/coordinator.hpp"

namespace tandem::planner::detail {

void Coordinator::drop_flag(const std::string& name) {
  for (Step& s : seq_.steps) {
    if (s.depends_on) s.depends_on = without_flag(*s.depends_on, name);
  }
  flags_.erase(std::remove_if(flags_.begin(), flags_.end(),
                              [&](const GeneratedFlag& f) { return f.name == name; }),
               flags_.end());
}

void Coordinator::add(const std::string& machine, const std::string& skill,
                      std::vector<std::string> args, std::optional<FlagExpr> gate,
                      std::string reasoning) {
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

void Coordinator::ensure_initial_pose() {
  if (!in_initial_) initial_pose();
}

void Coordinator::move(const std::string& truck, const std::string& to, FlagExpr gate,
                       std::string why) {
  add(truck, "move", {to}, std::move(gate), std::move(why));
  place_[truck] = to;
}

void Coordinator::leave(const std::string& truck, const std::string& to) {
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
  // One that went there once and was sent on by the instruction itself ("... and comes
  // back to its parking"): this one waits until it has left.
  for (const auto& [other, at] : place_) {
    if (other == truck || at == to || dest == nullptr || dest->kind != PlaceKind::kDumpingSite)
      continue;
    const auto seen = visits_.find(other);
    if (seen == visits_.end() || seen->second.count(to) == 0 || seen->second.at(to) != 1) continue;
    FlagExpr left = compare(left_flag(other, to), true);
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

void Coordinator::dump_soil(const std::string& truck) {
  put_[place_[truck]] += bed_[truck];
  bed_[truck] = 0;
  add(truck, "dump_soil", {}, std::nullopt, "Dump the soil here.");
  loaded_[truck] = false;
}

std::string Coordinator::dig_place(const std::string& source) {
  std::string place = planner::dig_place(site_, place_[excavator_], source);
  if (place.empty()) fail("the site has no mound");
  return place;
}

FlagExpr Coordinator::compare(const std::string& flag, bool value) {
  FlagExpr e;
  e.kind = FlagExpr::Kind::kCompare;
  e.flag = flag;
  e.value = value;
  return e;
}

FlagExpr Coordinator::conj(FlagExpr a, FlagExpr b) {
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

std::string Coordinator::machine_word(const std::string& id) const {
  const site::Machine* m = site_.find_machine(id);
  if (m->type == MachineType::kExcavator) return "EXCAVATOR";
  const auto trucks = site_.machines_of_type(MachineType::kDumpTruck);
  if (trucks.size() == 1) return "DUMPTRUCK";
  for (std::size_t k = 0; k < trucks.size(); ++k) {
    if (trucks[k]->id == id) return "DUMPTRUCK_" + std::to_string(k + 1);
  }
  return "DUMPTRUCK";
}

std::string Coordinator::upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

std::string Coordinator::remember(std::string name, FlagMeaning meaning, std::string description) {
  const bool known = std::any_of(flags_.begin(), flags_.end(),
                                 [&](const GeneratedFlag& f) { return f.name == name; });
  if (!known) flags_.push_back({name, std::move(meaning), std::move(description)});
  return name;
}

std::string Coordinator::initial_flag() {
  return remember("EXCAVATOR_INITIAL_POSE_FLG", {Predicate::kInitialPose, excavator_, ""},
                  "True when the excavator is in its initial pose; False otherwise.");
}

std::string Coordinator::at_flag(const std::string& truck, const std::string& place) {
  return remember(machine_word(truck) + "_AT_" + upper(place) + "_FLG",
                  {Predicate::kAt, truck, place},
                  "True when " + truck + " is at " + place + "; False otherwise.");
}

std::string Coordinator::loaded_flag(const std::string& truck) {
  return remember(
      "EXCAVATOR_LOADED_" + machine_word(truck) + "_FLG", {Predicate::kLoaded, truck, ""},
      "True when the excavator has loaded " + truck + " on this trip; False once it has dumped.");
}

std::string Coordinator::ready_flag(const std::string& truck) {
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

std::string Coordinator::made_way_flag(const std::string& other, const std::string& truck) {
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

std::string Coordinator::left_flag(const std::string& truck, const std::string& place) {
  return remember(machine_word(truck) + "_LEFT_" + upper(place) + "_FLG",
                  {Predicate::kLeft, truck, place},
                  "True when " + truck + " has left " + place +
                      " and is not heading back; "
                      "False otherwise.");
}
}  // namespace tandem::planner::detail
