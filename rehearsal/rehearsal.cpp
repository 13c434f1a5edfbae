#include "rehearsal/rehearsal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "executor/btlog.hpp"
#include "executor/flag_writers.hpp"
#include "executor/global_blackboard.hpp"
#include "executor/multi_tree_runner.hpp"
#include "executor/services.hpp"
#include "executor/xml_loader.hpp"
#include "hal/tick_scheduler.hpp"
#include "rehearsal/loaded_trees.hpp"
#include "rehearsal/replay_recorder.hpp"
#include "rehearsal/sensing_loop.hpp"
#include "rehearsal/shared_prefix.hpp"
#include "rehearsal/tree_tape.hpp"
#include "twin/world.hpp"

namespace tandem::rehearsal {
namespace {

std::string file_stem(const std::string& file) {
  const std::size_t slash = file.find_last_of('/');
  std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

// Which trees wait, at which node: the last RUNNING node each still-running tree reached.
std::string waiting(const executor::MultiTreeRunner& runner) {
  std::string out;
  for (std::size_t i = 0; i < runner.size(); ++i) {
    if (runner.result(i) != executor::NodeStatus::kIdle) continue;
    std::string at;
    for (const executor::TraceEvent& e : runner.trace()) {
      if (e.tree == runner.machine(i) && e.to == executor::NodeStatus::kRunning)
        at = std::string(e.path);
    }
    out += (out.empty() ? "" : "; ") + runner.machine(i) + " waits at " +
           (at.empty() ? "its start" : at);
  }
  return out;
}

std::string count_of(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::unique_ptr<site::Site> tree_permissions(const site::Site& site,
                                             const std::vector<TreeSource>& trees) {
  return load_trees(site, trees).permissions;
}

bool is_unsafe(const twin::Event& event) {
  return event.kind == "collision" || event.kind == "self_collision" || event.kind == "left_site";
}

std::string machine_of_tree(const TreeSource& tree, const site::Site& site) {
  const std::string stem = file_stem(tree.file);
  if (site.find_machine(stem) != nullptr) return stem;
  for (std::size_t at = tree.xml.find("model_name=\""); at != std::string::npos;
       at = tree.xml.find("model_name=\"", at + 1)) {
    const std::size_t start = at + 12, end = tree.xml.find('"', start);
    if (end == std::string::npos) break;
    if (const site::Machine* m = site.find_machine_by_model(tree.xml.substr(start, end - start)))
      return m->id;
  }
  return "";
}

RehearsalResult rehearse(const site::Site& site, const std::vector<TreeSource>& trees,
                         const RehearsalOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  twin::TwinOptions twin_options;
  twin_options.seed = o.seed;
  twin_options.speed_scale = o.speed_scale;
  twin::World world(site, twin_options);
  for (const auto& [truck, m3] : o.initial_bed_soil_m3) {
    if (world.load_bed(truck, m3) > 1e-9)
      throw std::runtime_error(truck + ": " + std::to_string(m3) + " m3 do not fit in its bed");
  }
  // The trees first: each machine may write what its own tree writes.
  LoadedTrees loaded = load_trees(site, trees);
  const std::unique_ptr<site::Site>& permissions = loaded.permissions;
  executor::MemoryGlobalBlackboard memory(permissions.get());
  executor::GlobalBlackboard& flags = o.blackboard != nullptr ? *o.blackboard : memory;
  // A shared store may hold earlier runs' writes: this run's are those after them. Its
  // default flags must stand where the site starts them: a SENSING_LOADED_FLG left true
  // by an earlier run would open gates before sensing has looked.
  const std::size_t audit_before = o.blackboard != nullptr ? flags.audit_size() : 0;
  if (o.blackboard != nullptr) {
    for (const site::DefaultFlag& d : site.default_flags) {
      const std::optional<executor::FlagRecord> now = flags.read(d.name);
      if (now && now->value == d.initial) continue;
      throw std::runtime_error(
          "the blackboard holds " + d.name + " = " +
          (now ? common::to_string(now->value) + " (written by " + now->writer + ")" : "nothing") +
          ", not the site's initial " + common::to_string(d.initial) +
          ": rehearse against a fresh one (or one whose default flags were set up by the site)");
    }
  }
  SensingLoop sensing(site, world, flags, o.seed + 1, o.sensing_timing);
  sensing.set_full_scans(o.full_scans);
  sensing.set_scan_mode(o.scan_mode);
  SafetyMonitor monitor(site, world);
  // Checked at 10 Hz: a truck drives a few centimetres between checks.
  const int monitor_every = std::max(1, static_cast<int>(std::lround(0.1 / twin_options.step_s)));
  long steps = 0;
  executor::AutoConfirmGate gate;
  RehearsalResult result;
  std::vector<std::unique_ptr<RecordingMachine>> recorders;
  std::map<std::string, hal::Machine*> by_model;
  for (const site::Machine& m : site.machines) {
    recorders.push_back(std::make_unique<RecordingMachine>(m.id, world.machine(m.id), world.clock(),
                                                           result.actions));
    by_model[m.model_name] = recorders.back().get();
  }
  std::map<std::string, double> soil_start;
  for (const site::Place& p : site.places) soil_start[p.name] = world.ground_soil_in(p.name);
  result.soil_total_start = world.soil().total();

  ReplayRecorder replay(world, site);
  if ((o.branch_tape != nullptr || o.record_tape != nullptr) && o.blackboard != nullptr)
    throw std::invalid_argument(
        "a run recorded for others to branch from keeps its flags in memory");
  if (o.branch_tape != nullptr && o.record_tape != nullptr)
    throw std::invalid_argument("a run that branches records nothing");
  // What the trees reach the run through: the services themselves, or proxies that
  // record or check each call (a run that will be, or is, shared: shared_prefix.hpp).
  std::unique_ptr<TapedServices> taped;
  if (o.record_tape != nullptr) {
    *o.record_tape = {};
    o.record_tape->start = world.time();
    taped = TapedServices::recording(*o.record_tape, memory, by_model, gate);
  } else if (o.branch_tape != nullptr) {
    taped = std::make_unique<TapedServices>(TapedServices::Mode::kCheck, *o.branch_tape, flags,
                                            by_model, gate);
  }
  executor::MultiTreeRunner runner(world.clock(), o.tick_hz);
  for (LoadedTree& t : loaded.trees) {
    executor::ExecutorServices s;
    if (taped) {
      s = taped->services(site);
    } else {
      s.flags = &flags;
      s.site = &site;
      s.gate = &gate;
      s.machines = by_model;
    }
    if (o.record_tape != nullptr) o.record_tape->machines.push_back(t.machine);
    const auto phase = o.tick_phase_s.find(t.machine);
    runner.add(t.machine, std::move(t.tree), s,
               phase == o.tick_phase_s.end() ? 0.0 : phase->second);
  }
  std::unique_ptr<Branch> branch;
  std::size_t ticking_steps = 0;
  // Before a step that ticks trees: a run that branches may go on with other trees.
  const auto before_ticks = [&] {
    if (o.branch && !branch) {
      if (const std::vector<TreeSource>* other = o.branch(ticking_steps)) {
        branch =
            replay_until(*o.branch_tape, ticking_steps, site, *other, o, flags, by_model, gate);
        branch->services->go_live();
        memory.set_permissions(branch->permissions.get());
        runner.take_trees(*branch->runner);
      }
    }
    if (taped && !branch) taped->begin_step(world.time());
  };
  const auto after_ticks = [&] {
    ++ticking_steps;
    if (!taped || branch) return;
    std::vector<executor::NodeStatus> results;
    for (std::size_t i = 0; i < runner.size(); ++i) results.push_back(runner.result(i));
    taped->end_step(results);
  };

  double last_change = 0;
  std::size_t seen_audit = 0, seen_violations = 0, seen_events = 0;
  // Ticks the trees due; true when the run has ended.
  const auto tick_trees = [&] {
    const bool ticks = runner.due();
    if (ticks) before_ticks();
    const bool finished = runner.step();
    if (ticks) after_ticks();
    bool failed = false;
    for (std::size_t i = 0; i < runner.size(); ++i)
      failed = failed || runner.result(i) == executor::NodeStatus::kFailure;
    if (finished || failed) result.outcome = failed ? "a tree failed" : "every tree succeeded";
    return finished || failed;
  };
  // One physics step and what watches it; true when the run has ended.
  const auto step_world = [&] {
    world.step();
    replay.sample();
    if (++steps % monitor_every == 0) monitor.check();
    if (o.interlock && monitor.violations().size() > seen_violations) {
      // The broken rule stops the machines it names, at once, and ends the run.
      std::string stopped;
      for (std::size_t k = seen_violations; k < monitor.violations().size(); ++k) {
        for (const std::string& id : monitor.violations()[k].machines) {
          (void)world.machine(id).send(hal::Command{hal::Stop{}});
          if (stopped.find(id) == std::string::npos) stopped += (stopped.empty() ? "" : ", ") + id;
        }
      }
      result.outcome =
          "interlock: " + monitor.violations()[seen_violations].detail + "; stopped " + stopped;
      return true;
    }
    if (o.end_at_first_unsafe) {
      // The run is unsafe whatever follows; the mutant campaign needs no more of it.
      for (; seen_events < world.events().size(); ++seen_events) {
        const twin::Event& e = world.events()[seen_events];
        if (!is_unsafe(e)) continue;
        result.outcome = "ended at the first unsafe event: " + e.kind + " of " + e.part_a +
                         (e.part_b.empty() ? "" : " and " + e.part_b);
        return true;
      }
      if (!monitor.violations().empty()) {
        const Violation& v = monitor.violations().front();
        result.outcome = std::string("ended at the first ") +
                         (v.kind == "overload" ? "overload: " : "synchronization violation: ") +
                         v.detail;
        return true;
      }
    }
    sensing.update();
    for (auto& r : recorders) r->poll();
    // Progress: a flag changed or a machine runs a command. Trees polling their gates
    // change their nodes' statuses every tick, which is waiting, not progress.
    const std::size_t audit = flags.audit_size();
    bool moving = false;
    for (const auto& r : recorders) moving = moving || r->moving();
    if (audit != seen_audit || moving) last_change = world.time();
    seen_audit = audit;
    if (world.time() - last_change > o.stall_s) {
      result.outcome = "deadlock: nothing moved for " +
                       std::to_string(static_cast<int>(o.stall_s)) + " s; " + waiting(runner);
      return true;
    }
    if (world.time() >= o.time_limit_s) {
      result.outcome = "time limit of " + std::to_string(static_cast<int>(o.time_limit_s)) +
                       " s; " + waiting(runner);
      return true;
    }
    return false;
  };
  if (o.pace == nullptr) {
    while (!tick_trees() && !step_world()) {
    }
  } else {
    // On the wall clock: the twin steps up to each tick the scheduler keeps (physics
    // cannot skip), and the trees tick once there; ticks it skipped are not made up.
    bool ended = false;
    while (!ended) {
      const double t = o.pace->wait();
      while (!ended && world.time() + 1e-9 < t) ended = step_world();
      ended = ended || tick_trees();
    }
    result.overruns = o.pace->overruns();
  }
  result.success = runner.finished();
  for (std::size_t i = 0; i < runner.size(); ++i) {
    const executor::NodeStatus r = runner.result(i);
    result.tree_results[runner.machine(i)] = r == executor::NodeStatus::kSuccess   ? "SUCCESS"
                                             : r == executor::NodeStatus::kFailure ? "FAILURE"
                                                                                   : "RUNNING";
    result.success = result.success && r == executor::NodeStatus::kSuccess;
  }
  if (!result.success && result.outcome == "a tree failed") {
    for (const auto& [m, r] : result.tree_results) {
      if (r == "FAILURE") result.outcome = "the tree of " + m + " failed";
    }
    // Tracks the ground stopped are why: "... failed: dump_truck blocked by a 60% slope".
    for (const twin::Event& e : world.events()) {
      if (e.kind == "blocked") result.outcome += ": " + e.part_a + " " + e.detail;
    }
  }
  result.sim_time_s = world.time();
  result.replay = replay.finish();
  for (const site::Place& p : site.places)
    result.soil_change_m3[p.name] = world.ground_soil_in(p.name) - soil_start[p.name];
  result.soil_total_end = world.soil().total();
  // A load dumped: one truck's vessel commands in a row (a raise cancelled and sent
  // again, the lowering after it: one dump), counted when soil left the bed, with what
  // left it. Counting each raise that began with soil in the bed counted a retried dump
  // twice, and a raise that poured nothing as a load.
  std::map<std::string, std::pair<double, double>> tipping;  // truck: soil before, after
  const auto tipped = [&](const std::string& truck, const std::pair<double, double>& soil) {
    const double after = soil.second >= 0 ? soil.second : world.machine(truck).state().bed_soil_m3;
    if (soil.first - after > 1e-6) result.loads_m3[truck].push_back(soil.first - after);
  };
  for (const ActionRecord& a : result.actions) {
    const auto run = tipping.find(a.machine);
    if (a.command == "set_vessel_angle") {
      if (run == tipping.end()) {
        tipping[a.machine] = {a.bed_soil_m3, a.bed_soil_end_m3};
      } else {
        run->second.second = a.bed_soil_end_m3;
      }
    } else if (run != tipping.end() && !a.plan_only) {
      tipped(run->first, run->second);
      tipping.erase(run);
    }
  }
  for (const auto& [truck, soil] : tipping) tipped(truck, soil);
  for (const site::Machine& m : site.machines) {
    const twin::Base b = world.machine_base(m.id);
    FinalMachine f{b.x, b.y, b.yaw, "", world.machine(m.id).state().bed_soil_m3};
    for (const site::Place& p : site.places) {
      if (site::point_in_polygon(p.zone, {b.x, b.y})) {
        f.place = p.name;
        break;
      }
    }
    result.final_machines[m.id] = f;
  }
  result.events = world.events();
  result.violations = monitor.violations();
  const std::vector<executor::AuditEntry> audit = flags.audit();
  for (std::size_t k = std::min(audit_before, audit.size()); k < audit.size(); ++k) {
    const executor::AuditEntry& e = audit[k];
    result.flags.push_back({e.sim_time, e.flag, common::to_string(e.value), e.writer, e.accepted});
    if (e.accepted && site.is_allowed_reset(e.writer, e.flag, e.value))
      result.resets.push_back(result.flags.back());
    if (!e.accepted) {
      // Why, with what the site would have to say to allow it (a default flag's reset).
      const std::optional<std::string> why = site.default_flag_refusal(e.writer, e.flag, e.value);
      result.violations.push_back({e.sim_time,
                                   "refused_flag_write",
                                   e.writer + " may not write " + e.flag + " = " +
                                       result.flags.back().value + (why ? ": " + *why : ""),
                                   {e.writer}});
    }
  }
  // Trees that all succeeded are not yet a safe run: a collision, a machine off the
  // site or a broken synchronization rule fails the rehearsal too.
  std::size_t unsafe_events = 0;
  for (const twin::Event& e : result.events) unsafe_events += is_unsafe(e);
  if (result.success && (unsafe_events > 0 || !result.violations.empty())) {
    result.success = false;
    std::string what;
    if (unsafe_events > 0)
      what = count_of(unsafe_events, "collision or machine off the site",
                      "collisions or machines off the site");
    const std::size_t overloads = static_cast<std::size_t>(
        std::count_if(result.violations.begin(), result.violations.end(),
                      [](const Violation& v) { return v.kind == "overload"; }));
    if (result.violations.size() > overloads) {
      what += (what.empty() ? "" : " and ") + count_of(result.violations.size() - overloads,
                                                       "synchronization violation",
                                                       "synchronization violations");
    }
    if (overloads > 0)
      what += (what.empty() ? "" : " and ") + count_of(overloads, "overload", "overloads");
    result.outcome = "every tree succeeded, but with " + what + " on the twin";
  }
  result.trace_events = runner.trace().size();
  if (!o.btlog_dir.empty()) {
    executor::BtlogFiles logs = executor::write_btlogs(runner, o.btlog_dir);
    if (logs.error) throw std::runtime_error(*logs.error);
    result.btlogs = std::move(logs.paths);
  }
  result.tick_steps = ticking_steps;
  result.scans = sensing.scans();
  result.rays_aimed = sensing.rays_aimed();
  result.rays_cast = sensing.rays_cast();
  for (const SensingLoop::Entry& e : sensing.log()) {
    result.readings.push_back({e.scan_time, e.reading.flag, e.reading.value, e.reading.updated,
                               e.reading.m3, e.reading.detail});
  }
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

nlohmann::json RehearsalResult::to_json() const {
  nlohmann::json actions_json = nlohmann::json::array();
  for (const ActionRecord& a : actions) {
    nlohmann::json j = {{"machine", a.machine},
                        {"command", a.command},
                        {"start", a.start},
                        {"end", a.end},
                        {"status", a.status}};
    if (a.plan_only) j["plan_only"] = true;
    if (!a.reason.empty()) j["reason"] = a.reason;
    actions_json.push_back(std::move(j));
  }
  nlohmann::json events_json = nlohmann::json::array();
  for (const twin::Event& e : events) {
    events_json.push_back({{"time", e.time},
                           {"kind", e.kind},
                           {"a", e.part_a},
                           {"b", e.part_b},
                           {"detail", e.detail}});
  }
  nlohmann::json flags_json = nlohmann::json::array();
  for (const FlagChange& f : flags) {
    flags_json.push_back({{"time", f.time},
                          {"flag", f.flag},
                          {"value", f.value},
                          {"writer", f.writer},
                          {"accepted", f.accepted}});
  }
  nlohmann::json resets_json = nlohmann::json::array();
  for (const FlagChange& f : resets)
    resets_json.push_back({{"time", f.time}, {"flag", f.flag}, {"writer", f.writer}});
  nlohmann::json violations_json = nlohmann::json::array();
  for (const Violation& v : violations)
    violations_json.push_back({{"time", v.time}, {"kind", v.kind}, {"detail", v.detail}});
  nlohmann::json readings_json = nlohmann::json::array();
  for (const SensingReading& r : readings) {
    nlohmann::json j = {{"time", r.time},
                        {"flag", r.flag},
                        {"value", r.value},
                        {"updated", r.updated},
                        {"detail", r.detail}};
    if (r.m3) j["m3"] = *r.m3;
    readings_json.push_back(std::move(j));
  }
  std::size_t collisions = 0;
  for (const twin::Event& e : events)
    collisions += e.kind == "collision" || e.kind == "self_collision";
  nlohmann::json machines_json = nlohmann::json::object();
  for (const auto& [id, m] : final_machines) {
    machines_json[id] = {
        {"x", m.x}, {"y", m.y}, {"yaw", m.yaw}, {"place", m.place}, {"bed_soil_m3", m.bed_soil_m3}};
  }
  return {{"success", success},
          {"outcome", outcome},
          {"trees", tree_results},
          {"sim_time_s", sim_time_s},
          {"wall_time_s", wall_s},
          {"real_time_factor", real_time_factor()},
          {"soil",
           {{"change_per_place_m3", soil_change_m3},
            {"loads_per_truck_m3", loads_m3},
            {"total_start_m3", soil_total_start},
            {"total_end_m3", soil_total_end}}},
          {"final_machines", machines_json},
          {"collisions", collisions},
          {"sync_violations", violations_json},
          {"events", events_json},
          {"actions", actions_json},
          {"flag_changes", flags_json},
          {"default_flag_resets", resets_json},
          {"sensing_readings", readings_json},
          {"trace_events", trace_events},
          {"sensing_scans", scans},
          {"sensing_rays", {{"aimed", rays_aimed}, {"cast", rays_cast}}}};
}

}  // namespace tandem::rehearsal
