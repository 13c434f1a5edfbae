#pragma once
// The abstract site's semantics, apart from the search that explores it: what a state
// is (each machine's place, move, pose, load and position in its steps; soil delivered
// per place; flag values), how one event (a step starts, acts, ends) changes it, what
// sensing would report in it, and which of the site's safety rules it breaks. Internal
// to the verifier (model_checker.cpp).

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/flag_value.hpp"
#include "planner/verify/plan_model.hpp"
#include "site/site.hpp"

namespace tandem::planner::internal {

inline constexpr int kNowhere = -1;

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
  std::vector<int> soil;                 ///< loads delivered per place
  std::vector<common::FlagValue> flags;  ///< generated flags (and default flags without a rule)

  /// Bytes that identify the state, for hashing visited states.
  [[nodiscard]] std::string key() const;
};

/// One machine's next transition: 0 start its current step, 1 act, 2 end.
struct Event {
  int machine = 0;
  int what = 0;
};

class AbstractSite {
 public:
  /// Loads in a bed or delivered to a place are counted up to `max_loads`.
  AbstractSite(const PlanModel& model, const site::Site& site, int max_loads);

  [[nodiscard]] State initial_state() const;
  /// What flag `f` reads in `s` (sensing flags as refresh_sensing left them).
  [[nodiscard]] common::FlagValue value(const State& s, std::size_t f) const { return s.flags[f]; }
  [[nodiscard]] bool gate_holds(const State& s, const ModelStep& step) const;
  /// Machine `m`'s current step, or nullptr when it has run them all.
  [[nodiscard]] const ModelStep* current(const State& s, std::size_t m) const;
  /// Applies `e`; violations found on the way go to `found` (message only).
  [[nodiscard]] State apply(const State& from, const Event& e,
                            std::vector<std::string>& found) const;
  void check_state(const State& s, std::vector<std::string>& found) const;
  /// "dump_truck ends step 2 move(...) | F=true".
  [[nodiscard]] std::string describe(const State& before, const State& after, const Event& e) const;
  /// The step's gate with the values its flags have in `s`.
  [[nodiscard]] std::string gate_text(const State& s, const ModelStep& step) const;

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
  bool is_exclusive(int i) const;
  void refresh_sensing(State& s) const;
  void write(State& s, const std::vector<Effect>& effects) const;
  void release(State& s, const ModelStep& step, const std::string& who,
               std::vector<std::string>& found) const;

  const PlanModel& model_;
  const site::Site& site_;
  int max_loads_;
  std::vector<std::string> machine_ids_, place_names_, flag_names_;
  std::vector<common::FlagValue> initial_flags_;
  std::vector<std::vector<std::size_t>> steps_of_;
  std::map<std::string, std::set<std::string>> readers_, writers_;
};

}  // namespace tandem::planner::internal
