#pragma once
// A plan rehearsed closed-loop on the twin: physics, sensing (each rule at its rate,
// writing SENSING_* flags) and one behavior tree per machine, all on the twin's
// simulated clock. Same trees, site and seed give the same trace.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/tick_scheduler.hpp"
#include "rehearsal/recording_machine.hpp"
#include "rehearsal/replay.hpp"
#include "rehearsal/safety_monitor.hpp"
#include "rehearsal/sensing_loop.hpp"
#include "site/site.hpp"
#include "twin/world_state.hpp"

namespace tandem::executor {
class GlobalBlackboard;
}

namespace tandem::rehearsal {

struct TreeSource;
struct TreeTape;

struct RehearsalOptions {
  double tick_hz = 10;         ///< tree tick rate
  double time_limit_s = 1800;  ///< simulated
  double stall_s = 120;        ///< nothing moving and no flag changing this long: deadlock
  std::uint64_t seed = 1;
  std::map<std::string, double> initial_bed_soil_m3;  ///< trucks that start loaded
  // What a sweep varies (empty: the site's nominal values); see sweep.hpp.
  std::map<std::string, RuleTiming> sensing_timing;  ///< per sensing flag
  std::map<std::string, double> tick_phase_s;        ///< per machine, in [0, 1 / tick_hz)
  std::map<std::string, double> speed_scale;         ///< per machine, about 1
  /// Scans cast every ray rather than only those over what the rules read (slower; the
  /// readings are the same, which a test checks).
  bool full_scans = false;
  SensingLoop::ScanMode scan_mode = SensingLoop::ScanMode::kIncremental;
  /// Paces the run to a clock of its own (`tandem execute --hal twin`, the wall clock):
  /// the trees tick when the scheduler says, the twin steps up to each tick's time, and
  /// a tick the scheduler skipped after an overrun is not made up. Its period must be
  /// the trees' (1 / tick_hz). Null: as fast as the computer goes.
  hal::TickScheduler* pace = nullptr;
  /// A broken safety rule stops the machines it names at once and ends the run, as on a
  /// real site; otherwise it is recorded and the run goes on (rehearsal).
  bool interlock = false;
  /// Ends the run at the first collision, machine off the site or broken safety rule
  /// (the run is unsafe whatever follows): for the mutant campaign, where one unsafe
  /// run decides a plan's cell. A refused flag write is found after the run, as always.
  bool end_at_first_unsafe = false;
  /// The Global Blackboard the trees and sensing share (a SQLite file, a PostgreSQL
  /// server: executor/open_global_blackboard.hpp); null: one in memory, checked against
  /// the site's permissions and the trees' own writes. The result's flag changes are the
  /// audit entries written during the run. Must outlive the call.
  executor::GlobalBlackboard* blackboard = nullptr;
  /// Records into this what the trees exchange with the run (rehearsal/tree_tape.hpp).
  TreeTape* record_tape = nullptr;
  /// A repeat of the run this tape recorded, with the same trees and options; its calls
  /// are checked against the tape as they run (std::logic_error: not repeatable). Before
  /// each step that ticks trees (counted from 0), `branch(step)` may name other trees:
  /// the run then goes on with those, replayed on the tape up to that step, in place of
  /// its own (rehearsal/shared_prefix.hpp). With the in-memory blackboard only.
  const TreeTape* branch_tape = nullptr;
  std::function<const std::vector<TreeSource>*(std::size_t step)> branch;
  /// Writes each tree's run to `<btlog_dir>/<machine>.btlog` (BehaviorTree.CPP's
  /// FileLogger2 format, for Groot2; times from the run's start); empty: none. A file
  /// that cannot be written throws std::runtime_error.
  std::string btlog_dir;
};

struct TreeSource {
  std::string file;  ///< for messages
  std::string xml;
};

struct FlagChange {
  double time = 0;
  std::string flag, value, writer;
  bool accepted = true;
};

/// Where a machine ended: its base pose and the place whose zone holds it.
struct FinalMachine {
  double x = 0, y = 0, yaw = 0;
  std::string place;       ///< empty when no zone holds it
  double bed_soil_m3 = 0;  ///< dump trucks: soil still in the bed
};

/// One evaluation of a sensing rule: what it measured and concluded.
struct SensingReading {
  double time = 0;
  std::string flag;
  bool value = false, updated = false;
  std::optional<double> m3;
  std::string detail;
};

struct RehearsalResult {
  /// Every tree SUCCESS, no unsafe event (is_unsafe) and no synchronization violation.
  bool success = false;
  std::string outcome;  ///< "every tree succeeded", "tree excavator failed: ...", "time limit",
                        ///< "deadlock: ..."
  double sim_time_s = 0, wall_s = 0;
  std::map<std::string, std::string> tree_results;      ///< machine -> SUCCESS/FAILURE/RUNNING
  std::map<std::string, double> soil_change_m3;         ///< ground soil per place, end minus start
  std::map<std::string, std::vector<double>> loads_m3;  ///< per truck, each load it dumped
  double soil_total_start = 0, soil_total_end = 0;
  std::map<std::string, FinalMachine> final_machines;
  std::vector<twin::Event> events;    ///< collisions, machines off the site, spills
  std::vector<Violation> violations;  ///< synchronization rules broken on the twin
  std::vector<ActionRecord> actions;
  std::vector<FlagChange> flags;
  /// Default flags a machine's tree reset to false, as the site's default_flag_resets
  /// allows (a race with sensing): each also in `flags`.
  std::vector<FlagChange> resets;
  std::vector<SensingReading> readings;
  std::size_t trace_events = 0;
  std::size_t tick_steps = 0;  ///< steps of the run that ticked a tree
  std::size_t scans = 0;
  /// Rays of those scans over what the rules read, and of them those cast (the rest
  /// were reused: nothing had changed along their path).
  std::size_t rays_aimed = 0, rays_cast = 0;
  /// Ticks the wall clock could not keep (paced runs only).
  std::vector<hal::Overrun> overruns;
  /// The machines' poses and the ground over time, for the renderer (replay.json).
  Replay replay;
  std::vector<std::string> btlogs;  ///< the .btlog files written (RehearsalOptions::btlog_dir)

  [[nodiscard]] double real_time_factor() const { return wall_s > 0 ? sim_time_s / wall_s : 0; }
  [[nodiscard]] nlohmann::json to_json() const;
};

/// A collision (with another machine or itself) or a machine off the site: an event
/// that fails a rehearsal whatever the trees returned. A spill over a bed's walls is
/// reported, and judged by the soil it leaves where.
[[nodiscard]] bool is_unsafe(const twin::Event& event);

/// The site's permissions with each machine writing what its tree writes
/// (executor::with_tree_writers): what a rehearsal checks writes against, and what
/// `tandem blackboard setup` installs in a shared store. Throws std::runtime_error
/// naming a tree that does not load or whose machine cannot be told.
[[nodiscard]] std::unique_ptr<site::Site> tree_permissions(const site::Site& site,
                                                           const std::vector<TreeSource>& trees);

/// Which site machine a tree drives: the file's name if it is a machine id, else the
/// model_name its machine actions name. Empty when neither tells.
[[nodiscard]] std::string machine_of_tree(const TreeSource& tree, const site::Site& site);

/// Rehearses the trees (one per machine). Throws std::runtime_error for a tree that
/// does not load or whose machine cannot be told, naming the file.
[[nodiscard]] RehearsalResult rehearse(const site::Site& site, const std::vector<TreeSource>& trees,
                                       const RehearsalOptions& options = {});

}  // namespace tandem::rehearsal
