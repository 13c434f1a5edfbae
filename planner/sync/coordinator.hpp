#pragma once
// The coordinator, internal to planner/sync: it writes a task's steps one piece of
// work at a time and adds the flags that order the machines. coordinator.cpp holds
// the actions (load, transport, move, level); flags.cpp the generated flags and the
// moves gated on them.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/sequence/effect_inference.hpp"
#include "planner/sync/task.hpp"
#include "site/site.hpp"

namespace tandem::planner::detail {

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
  std::string place_of_kind(PlaceKind kind);

  // --- actions ---------------------------------------------------------------------

  void excavate_to_place(int times, const std::string& dest, const std::string& source);

  void load(const std::string& truck, int loads, const std::string& source = "");

  // A truck whose turn at the loading site comes after another's waits at its parking
  // place, not where it dumped: the other truck comes to the dumping site next, and the
  // way back from the parking place does not cross the loaded truck's way out.
  void queue(const std::string& truck, const std::string& loading);

  // Sends a dump truck from where it stands to its parking place (where it started, a
  // parking); false when it cannot go there.
  bool park(const std::string& truck, std::string why);

  void transport(const std::string& truck, std::string dest);

  void dump_at(const std::string& truck, const std::string& at);

  void move_machine(const std::string& machine, const std::string& to);

  void initial_pose();

  void level(const std::optional<std::string>& truck, const std::string& place);

  void gather(const std::string& place);

  // Whether the excavator, where it stands, has a record for `role` at `place` (the
  // pose to dig or release there); fails with the reason when not.
  bool reachable(const std::string& role, const std::string& place);

  // Whether there is soil for `buckets` more digs at `place`: the ground of an
  // excavation point, the buckets of a pile of the site's terrain, or soil the plan put
  // there before, less what it dug there. A bucket dug elsewhere scrapes bare ground: on
  // the twin it carries too little for sensing to see a truck loaded, and the truck
  // waits for ever. The verifier counts the same way (site::Site::pile_buckets).
  bool has_soil(const std::string& place, int buckets);

  // The gate of the excavator's first work away from the loading site after a truck was
  // sent off from it: the truck leaves only while the excavator is in its initial pose,
  // so the excavator waits until it has left. Nullopt when no truck is leaving.
  std::optional<FlagExpr> until_loading_clear();

  /// The task's steps still to come, so that a gate can tell a truck's last trip.
  void set_remaining(std::vector<TaskStep> steps) { remaining_ = std::move(steps); }
  bool loads_after(const std::string& truck) const;
  /// Whether a later step of the task drives `truck` somewhere.
  bool leaves_later(const std::string& truck) const;

  [[nodiscard]] const std::string& excavator();

  void fail(const std::string& message);

  /// The sequence, with effects from each generated flag's meaning.
  ActionSequence finish();

 private:
  // Removes a generated flag and every comparison on it.
  void drop_flag(const std::string& name);

  void add(const std::string& machine, const std::string& skill, std::vector<std::string> args,
           std::optional<FlagExpr> gate, std::string reasoning);

  void ensure_initial_pose();

  void move(const std::string& truck, const std::string& to, FlagExpr gate, std::string why);

  // A loaded truck leaves the loading site once sensing sees the load and the
  // excavator is back in its initial pose.
  void leave(const std::string& truck, const std::string& to);

  void dump_soil(const std::string& truck);

  std::string dig_place(const std::string& source);

  static FlagExpr compare(const std::string& flag, bool value);
  static FlagExpr conj(FlagExpr a, FlagExpr b);

  std::string machine_word(const std::string& id) const;
  static std::string upper(std::string s);
  std::string remember(std::string name, FlagMeaning meaning, std::string description);
  std::string initial_flag();
  std::string at_flag(const std::string& truck, const std::string& place);
  std::string loaded_flag(const std::string& truck);
  std::string ready_flag(const std::string& truck);
  // Set by `other`'s move away from a dumping site it stood at, cleared once `truck`
  // is in: "other has made way for truck there on this visit".
  std::string made_way_flag(const std::string& other, const std::string& truck);
  std::string left_flag(const std::string& truck, const std::string& place);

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

}  // namespace tandem::planner::detail
