// tandem rehearse DIR|TREE.xml... [--site SITE] [-o result.json] [--seed N] [--time-limit S]
// Runs behavior trees (ours or ROS2-TMS XML, one per machine) closed-loop on the twin.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>

#include "apps/blackboard_options.hpp"
#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "apps/report_output.hpp"
#include "common/file_io.hpp"
#include "executor/open_global_blackboard.hpp"
#include "hal/steady_clock.hpp"
#include "hal/tick_scheduler.hpp"
#include "rehearsal/rehearsal.hpp"
#include "rehearsal/sweep.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct RehearseOptions {
  std::vector<std::string> inputs;
  std::string site = "assets/sites/paper_site.json";
  std::string out;
  std::uint64_t seed = 1;
  double time_limit = 1800;
  bool vary = false;
  int sweep = 0;  ///< runs; 0: one plain rehearsal
  int jobs = 2;
  bool no_report = false;
  bool btlog = false;
  std::string blackboard;
};

void print_summary(std::ostream& out, const rehearsal::RehearsalResult& r) {
  out << (r.success ? "SUCCESS" : "FAILED") << ": " << r.outcome << "\n";
  for (const auto& [m, s] : r.tree_results) out << "  tree " << m << ": " << s << "\n";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "  %.1f s simulated in %.2f s (%.0fx real time), %zu sensing scans\n", r.sim_time_s,
                r.wall_s, r.real_time_factor(), r.scans);
  out << buf;
  for (const auto& [truck, loads] : r.loads_m3) {
    double sum = 0;
    for (double v : loads) sum += v;
    std::snprintf(buf, sizeof buf, "  %s dumped %zu load%s, %.3f m3\n", truck.c_str(), loads.size(),
                  loads.size() == 1 ? "" : "s", sum);
    out << buf;
  }
  for (const auto& [place, dv] : r.soil_change_m3) {
    if (std::abs(dv) < 1e-3) continue;
    std::snprintf(buf, sizeof buf, "  soil at %s: %+.3f m3\n", place.c_str(), dv);
    out << buf;
  }
  std::size_t collisions = 0;
  for (const auto& e : r.events) collisions += e.kind == "collision" || e.kind == "self_collision";
  out << "  " << collisions << " collision" << (collisions == 1 ? "" : "s") << ", "
      << r.events.size() << " event" << (r.events.size() == 1 ? "" : "s") << ", "
      << r.violations.size() << " synchronization violation"
      << (r.violations.size() == 1 ? "" : "s") << "\n";
  for (const auto& e : r.events) {
    std::snprintf(buf, sizeof buf, "    %.2f s %s %s %s %s\n", e.time, e.kind.c_str(),
                  e.part_a.c_str(), e.part_b.c_str(), e.detail.c_str());
    out << buf;
  }
  for (const auto& v : r.violations) {
    std::snprintf(buf, sizeof buf, "    %.2f s violation %s: %s\n", v.time, v.kind.c_str(),
                  v.detail.c_str());
    out << buf;
  }
  if (!r.resets.empty()) {
    out << "  " << r.resets.size() << " reset" << (r.resets.size() == 1 ? "" : "s")
        << " of default flags by trees, as the site allows (default_flag_resets: allow_false; "
           "sensing writes them too, so what a tree reads depends on which came last):\n";
    for (const auto& f : r.resets) {
      std::snprintf(buf, sizeof buf, "    %.2f s %s = %s by %s\n", f.time, f.flag.c_str(),
                    f.value.c_str(), f.writer.c_str());
      out << buf;
    }
  }
}

// How well the wall clock's ticks were kept: lateness percentiles in wall milliseconds,
// and every overrun.
std::vector<double> lateness_ms(const hal::TickScheduler& ticks, double speed) {
  std::vector<double> ms;
  for (double late : ticks.lateness()) ms.push_back(1000 * late / speed);
  std::sort(ms.begin(), ms.end());
  return ms;
}

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(k, sorted.size() - 1)];
}

nlohmann::json ticks_json(const hal::TickScheduler& ticks, double speed) {
  const std::vector<double> ms = lateness_ms(ticks, speed);
  nlohmann::json overruns = nlohmann::json::array();
  for (const hal::Overrun& o : ticks.overruns())
    overruns.push_back({{"due_s", o.due_s}, {"late_s", o.late_s}, {"skipped", o.skipped}});
  return {{"speed", speed},
          {"ticks", ms.size()},
          {"lateness_ms",
           {{"median", percentile(ms, 0.5)},
            {"p99", percentile(ms, 0.99)},
            {"max", ms.empty() ? 0.0 : ms.back()}}},
          {"overruns", overruns}};
}

void print_ticks(std::ostream& out, const hal::TickScheduler& ticks, double speed) {
  const std::vector<double> ms = lateness_ms(ticks, speed);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "  wall clock at %gx: %zu ticks, late by %.2f ms median, %.2f ms p99, %.2f ms at "
                "most; %zu overrun%s\n",
                speed, ms.size(), percentile(ms, 0.5), percentile(ms, 0.99),
                ms.empty() ? 0.0 : ms.back(), ticks.overruns().size(),
                ticks.overruns().size() == 1 ? "" : "s");
  out << buf;
  for (const hal::Overrun& o : ticks.overruns()) {
    std::snprintf(buf, sizeof buf, "    tick at %.2f s: %.1f ms late, %ld skipped\n", o.due_s,
                  1000 * o.late_s / speed, o.skipped);
    out << buf;
  }
}

}  // namespace

int collect_trees(const std::vector<std::string>& inputs,
                  std::vector<rehearsal::TreeSource>& trees) {
  for (const std::string& in : inputs) {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(in)) {
      const std::filesystem::path bt = std::filesystem::path(in) / "bt";
      const std::filesystem::path dir =
          std::filesystem::is_directory(bt) ? bt : std::filesystem::path(in);
      for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".xml") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
    } else {
      files.push_back(in);
    }
    for (const auto& f : files) {
      const auto text = common::read_text_file(f);
      if (!text) {
        std::cout << f.string() << ": error: cannot read the file\n";
        return kUsage;
      }
      trees.push_back({f.string(), *text});
    }
  }
  if (trees.empty()) {
    std::cout << "error: no tree files (.xml) to run\n";
    return kUsage;
  }
  return kOk;
}

namespace {

// What a plan directory among the inputs says of itself (plan.json, action_sequence.txt)
// for the report, with the trees and the verdict.
render::ReportInputs report_inputs(const std::vector<std::string>& inputs,
                                   const std::vector<rehearsal::TreeSource>& trees,
                                   const rehearsal::RehearsalResult& r) {
  render::ReportInputs in;
  in.title = "Rehearsal of " +
             (inputs.size() == 1 ? inputs.front() : std::to_string(inputs.size()) + " inputs");
  in.trees = trees;
  in.verdict = r.success ? "SUCCESS: " + r.outcome : "FAILED: " + r.outcome;
  for (const std::string& i : inputs) {
    const std::filesystem::path dir(i);
    if (!std::filesystem::is_directory(dir)) continue;
    if (const auto text = common::read_text_file(dir / "action_sequence.txt"))
      in.action_sequence = *text;
    const auto plan = common::read_text_file(dir / "plan.json");
    const nlohmann::json j = plan ? nlohmann::json::parse(*plan, nullptr, false) : nlohmann::json();
    if (!j.is_object()) continue;
    in.instruction = j.value("instruction", "");
    if (j.contains("understood") && j["understood"].is_array()) {
      for (const nlohmann::json& u : j["understood"])
        if (u.is_string()) in.understood.push_back(u.get<std::string>());
    }
    if (j.contains("verification") && j["verification"].is_object()) {
      const nlohmann::json& v = j["verification"];
      in.findings.push_back({std::string(v.value("ok", false) ? "verified" : "not verified") +
                                 ": " + std::to_string(v.value("states", 0)) + " states explored",
                             {}});
      if (v.contains("findings") && v["findings"].is_array()) {
        for (const nlohmann::json& f : v["findings"]) {
          if (!f.is_object()) continue;
          render::ReportFinding finding{
              f.value("severity", "") + " [" + f.value("kind", "") + "] " + f.value("message", ""),
              {}};
          if (f.contains("counter_example") && f["counter_example"].is_array()) {
            for (const nlohmann::json& step : f["counter_example"])
              if (step.is_string()) finding.counter_example.push_back(step.get<std::string>());
          }
          in.findings.push_back(std::move(finding));
        }
      }
    }
  }
  return in;
}

}  // namespace

int rehearse_trees(const TreeRehearsal& run) {
  const std::vector<std::string>& inputs = run.inputs;
  const std::string& site_file = run.site_file;
  const std::string& out = run.out;
  const WallClockRun* wall = run.wall;
  site::SiteLoadResult loaded = site::load_site_file(site_file);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kFindings;
  std::vector<rehearsal::TreeSource> trees;
  if (const int code = collect_trees(inputs, trees); code != kOk) return code;
  rehearsal::RehearsalOptions options;
  options.seed = run.seed;
  options.time_limit_s = run.time_limit;
  if (run.vary) options = rehearsal::vary(*loaded.site, options, run.seed);
  if (run.btlog) {
    if (out.empty()) {
      std::cout << "error: --btlog writes beside result.json: give -o too\n";
      return kUsage;
    }
    options.btlog_dir = (std::filesystem::path(out).parent_path() / "btlog").string();
  }
  try {
    // The trees' own writes decide the memory and SQLite stores' permissions, as in a
    // rehearsal without one; a PostgreSQL server holds what `tandem blackboard setup`
    // installed there.
    std::unique_ptr<site::Site> permissions;
    std::unique_ptr<executor::GlobalBlackboard> store;
    if (!run.blackboard.empty() && run.blackboard != "memory") {
      permissions = rehearsal::tree_permissions(*loaded.site, trees);
      store = executor::open_global_blackboard(run.blackboard, *permissions);
      options.blackboard = store.get();
    }
    std::optional<hal::SteadyClock> clock;
    std::optional<hal::TickScheduler> ticks;
    if (wall != nullptr) {
      clock.emplace(wall->speed);
      ticks.emplace(
          *clock, [&](double t) { clock->sleep_until(t); }, 1.0 / options.tick_hz);
      options.pace = &*ticks;
      options.interlock = true;
    }
    const rehearsal::RehearsalResult r = rehearsal::rehearse(*loaded.site, trees, options);
    print_summary(std::cout, r);
    for (const std::string& f : r.btlogs) std::cout << "wrote " << f << "\n";
    if (wall != nullptr) print_ticks(std::cout, *ticks, wall->speed);
    if (!out.empty()) {
      nlohmann::json j = r.to_json();
      j["site"] = site_file;
      j["seed"] = run.seed;
      if (!run.blackboard.empty()) j["blackboard"] = describe_blackboard(run.blackboard);
      if (run.vary) j["variation"] = rehearsal::variation_json(options);
      j["failure_kind"] = rehearsal::failure_kind(r);
      if (wall != nullptr) j["wall_clock"] = ticks_json(*ticks, wall->speed);
      std::error_code ec;
      if (const std::filesystem::path parent = std::filesystem::path(out).parent_path();
          !parent.empty())
        std::filesystem::create_directories(parent, ec);
      if (!write_file_atomically(out, dump_json(j) + "\n")) {
        std::cout << out << ": error: cannot write the file\n";
        return kUsage;
      }
      std::cout << "wrote " << out << "\n";
      if (run.report && !write_report(std::filesystem::path(out).parent_path(),
                                      report_inputs(inputs, trees, r), r, *loaded.site, site_file))
        return kUsage;
    }
    return r.success ? kOk : kFindings;
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return kFindings;
  }
}

Command add_rehearse(CLI::App& app) {
  auto o = std::make_shared<RehearseOptions>();
  CLI::App* cmd =
      app.add_subcommand("rehearse", "Run behavior trees closed-loop on the digital twin");
  cmd->add_option("trees", o->inputs,
                  "A plan directory (its bt/), a directory of XML trees, or tree files")
      ->required();
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("-o,--output", o->out, "Write result.json here");
  cmd->add_option("--seed", o->seed, "Seed of the twin and sensing")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit, "Simulated seconds before giving up")
      ->capture_default_str();
  cmd->add_flag("--vary", o->vary,
                "Vary sensing latencies and phases, tick phases and machine speeds from the "
                "seed, as a sweep's run with that seed does (replays it)");
  CLI::Option* sweep =
      cmd->add_option("--sweep", o->sweep,
                      "Run N varied rehearsals (seeds --seed .. --seed+N-1); -o is then a "
                      "directory for sweep.json and runs/");
  cmd->add_option("-j,--jobs", o->jobs, "Rehearsals at once in a sweep")->capture_default_str();
  add_blackboard_option(*cmd, o->blackboard);
  cmd->add_flag("--no-report", o->no_report,
                "With -o: write result.json only (no replay.json, frames/ or report.html)");
  cmd->add_flag("--btlog", o->btlog,
                "With -o: also btlog/<machine>.btlog beside result.json (BehaviorTree.CPP's "
                "FileLogger2 format: Groot2 replays each tree)");
  return [o, cmd, sweep]() {
    if (!cmd->parsed()) return -1;
    if (sweep->count() > 0) {
      if (o->sweep < 1 || o->jobs < 1) {
        std::cout << "error: --sweep and --jobs need at least 1\n";
        return static_cast<int>(kUsage);
      }
      return sweep_trees(o->inputs, o->site, o->out.empty() ? "out/sweep" : o->out, o->seed,
                         o->time_limit, o->sweep, o->jobs);
    }
    TreeRehearsal run;
    run.inputs = o->inputs;
    run.site_file = o->site;
    run.out = o->out;
    run.seed = o->seed;
    run.time_limit = o->time_limit;
    run.vary = o->vary;
    run.report = !o->no_report;
    run.blackboard = o->blackboard;
    run.btlog = o->btlog;
    return rehearse_trees(run);
  };
}

}  // namespace tandem::apps
