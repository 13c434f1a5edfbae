#pragma once
// The abstract site's semantics, apart from the search that explores it: what a state
// is, which events can happen in it and what each does. Internal to the verifier
// (model_checker.cpp).
//
// Every step of every machine starts, acts on the site and ends, after any delay. A
// move is finer: the machine drives off inside the zone it starts in, leaves it,
// enters its destination's zone still moving (sensing sees it there before it stops)
// and stops. Sensing is late: a sensing flag takes the value sensing would report only
// at a later event of its own, so trees may read it stale for a while. A reactive gate
// that turns false under a running step halts it (4.x: the machine stops where it is
// and the step starts over once the gate holds) or holds back its end (3.8: the
// machine goes on and the tree waits). A machine's command can fail while it runs: the
// machine stops where it is and its tree, which has no failure handling the model
// follows, ends; what the other trees then do to it is explored like anything else.
// Work is checked too: soil goes only where the site takes it, an excavator works
// only on places within its reach of where it stands, and a pile gives out: it holds
// its volume in buckets, and a pile-volume flag reads what is left of it; a truck's bed
// takes no more buckets than its payload carries.

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/flag_value.hpp"
#include "planner/verify/plan_model.hpp"
#include "planner/verify/work_summary.hpp"
#include "site/site.hpp"

namespace tandem::planner::internal {

inline constexpr int kNowhere = -1;

struct MachineState {
  int place = kNowhere;       ///< where it stands, or where a move under way started
  int dest = kNowhere;        ///< destination of a move under way or halted, else kNowhere
  int leg = 0;                ///< a move: 0 still in the start's zone, 1 between, 2 in dest's
  bool initial_pose = false;  ///< unknown at the start: a plan must put it there
  int loads = -1;             ///< bucket loads in a truck's bed; -1 unknown (not known empty)
  int pc = 0;                 ///< index into the machine's own steps
  int phase = 0;              ///< 0 idle (or halted), 1 running, 2 had its effect
  bool failed = false;        ///< its command failed: it stands where it stopped, its tree ended
  int received = 0;           ///< a truck: bucket loads released into its bed so far
  int dumps = 0;              ///< a truck: times it has dumped
};

struct State {
  std::vector<MachineState> machines;
  std::vector<int> soil;                 ///< loads delivered per place
  std::vector<int> dug;                  ///< bucket loads dug per place
  std::vector<common::FlagValue> flags;  ///< as the trees read them (sensing's possibly late)

  /// Bytes that identify the state, for hashing visited states.
  [[nodiscard]] std::string key() const;
};

enum class EventKind {
  kStart,  ///< a step starts (or starts over after a halt)
  kLeave,  ///< a moving machine leaves the zone it started in
  kEnter,  ///< a moving machine enters its destination's zone
  kAct,    ///< the step has its effect (a move stops at its destination)
  kEnd,    ///< the tree sees the step done and writes its on_done flags
  kHalt,   ///< a reactive gate turned false: the step is halted (4.x)
  kSense,  ///< sensing reports a flag's new value
  kFail,   ///< the running step's command fails: the machine stops, its tree fails
};

/// What an event or a state breaks: a safety rule of the site, or the plan's work
/// (soil left where the site takes none, a place beyond the excavator's reach).
struct Violation {
  bool work = false;
  std::string message;
};

struct Event {
  EventKind kind = EventKind::kStart;
  int index = 0;  ///< the machine; for kSense the flag
};

class AbstractSite {
 public:
  /// Loads in a bed or delivered to a place are counted up to `max_loads`; `failures`:
  /// a running command may fail (kFail events).
  AbstractSite(const PlanModel& model, const site::Site& site, int max_loads, bool failures);

  /// Sensing has settled at the start: its flags read what it sees.
  [[nodiscard]] State initial_state() const;
  /// Every event that can happen next in `s`.
  [[nodiscard]] std::vector<Event> enabled(const State& s) const;
  /// Applies `e`; violations found on the way go to `found`.
  [[nodiscard]] State apply(const State& from, const Event& e, std::vector<Violation>& found) const;
  void check_state(const State& s, std::vector<Violation>& found) const;
  /// Every tree has finished and none failed.
  [[nodiscard]] bool finished(const State& s) const;
  /// The work done by `s`.
  [[nodiscard]] WorkSummary work_of(const State& s) const;

  /// What flag `f` reads in `s`.
  [[nodiscard]] common::FlagValue value(const State& s, std::size_t f) const { return s.flags[f]; }
  /// The gate on the flags as the trees read them.
  [[nodiscard]] bool gate_holds(const State& s, const ModelStep& step) const;
  /// The gate once sensing has caught up with the site.
  [[nodiscard]] bool gate_holds_settled(const State& s, const ModelStep& step) const;
  /// Machine `m`'s current step, or nullptr when it has run them all.
  [[nodiscard]] const ModelStep* current(const State& s, std::size_t m) const;
  /// "dump_truck ends step 2 move(...) | F=true".
  [[nodiscard]] std::string describe(const State& before, const State& after, const Event& e) const;
  /// What each machine that cannot go on waits for, "; "-separated.
  [[nodiscard]] std::string waiting(const State& s) const;

  [[nodiscard]] const PlanModel& model() const { return model_; }
  [[nodiscard]] const site::Site& site() const { return site_; }
  [[nodiscard]] const std::vector<std::string>& machine_ids() const { return machine_ids_; }
  [[nodiscard]] const std::vector<std::string>& flag_names() const { return flag_names_; }
  /// Per machine, indices into the model's steps, in order.
  [[nodiscard]] const std::vector<std::vector<std::size_t>>& steps_of() const { return steps_of_; }
  /// Per flag, the machines whose gates read it and whose steps write it.
  [[nodiscard]] const std::map<std::string, std::set<std::string>>& readers() const {
    return readers_;
  }
  [[nodiscard]] const std::map<std::string, std::set<std::string>>& writers() const {
    return writers_;
  }

 private:
  std::size_t machine_index(const std::string& id) const;
  int place_index(const std::string& name) const;
  std::size_t add_flag(const std::string& name);
  std::size_t flag_index(const std::string& name) const;
  const site::Place* place(int i) const;
  bool is_loading(int i) const;
  bool is_truck(std::size_t m) const;
  /// The zone a machine is in now (kNowhere between zones).
  int zone_of(const MachineState& ms) const;
  /// What sensing would report for flag `f` now; nullopt when it keeps its value (not
  /// a sensing flag, or nothing in view to read a bed from).
  std::optional<common::FlagValue> sensed(const State& s, std::size_t f) const;
  bool evaluate_gate(const ModelStep& step, const std::vector<common::FlagValue>& flags) const;
  void write(State& s, const std::vector<Effect>& effects) const;
  void release(State& s, std::size_t m, const ModelStep& step, std::vector<Violation>& found) const;
  /// Reach of excavator `m` from where it stands to `target` for `role`.
  void check_reach(const State& s, std::size_t m, const site::Place* target, std::string_view role,
                   int step, std::vector<Violation>& found) const;
  /// The place a step names: a place, or the place a truck it names stands at.
  const site::Place* target_place(const State& s, const std::string& name) const;
  std::string gate_text(const State& s, const ModelStep& step) const;
  /// Bucket loads left to dig at place `p`: its pile's (whole buckets of the largest
  /// stated bucket) plus loads put there minus loads dug; nullopt where they are not
  /// counted (the ground of an excavation point, or a pile when no bucket is stated).
  std::optional<int> loads_left(const State& s, int p) const;
  /// Soil at place `p` above its reference, m3 (its pile, plus loads put there minus
  /// loads dug); nullopt when no bucket is stated.
  std::optional<double> pile_volume(const State& s, int p) const;
  /// A dig at `source`: counted, and an error when nothing is left there.
  void dig(State& s, std::size_t m, int source, const ModelStep& step,
           std::vector<Violation>& found) const;

  const PlanModel& model_;
  const site::Site& site_;
  int max_loads_;
  bool failures_;
  std::vector<std::string> machine_ids_, place_names_, flag_names_;
  std::vector<std::optional<int>> pile_buckets_;  ///< per place: site::Site::pile_buckets
  std::vector<double> pile_m3_;                   ///< per place: site::Site::pile_m3
  double bucket_m3_ = 0;                          ///< site::Site::bucket_m3
  std::vector<std::optional<int>> bed_buckets_;   ///< per machine: site::Site::bed_buckets
  std::vector<common::FlagValue> initial_flags_;
  std::vector<const site::DefaultFlag*> rules_;  ///< per flag: its sensing rule's flag, or null
  std::vector<std::vector<std::size_t>> steps_of_;
  std::map<std::string, std::set<std::string>> readers_, writers_;
};

}  // namespace tandem::planner::internal
