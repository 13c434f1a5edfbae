// tandem scenario FILE.json [-o DIR] [--sweep N] [--json] [--mutants [--from I] [--limit K]]
// Runs one benchmark scenario: plan, verify, rehearse, judge its criteria on the twin;
// or, with --mutants, the verifier's differential test on the scenario's plan.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "apps/report_output.hpp"
#include "apps/stage1.hpp"
#include "apps/stage2.hpp"
#include "planner/verify/model_checker.hpp"
#include "rehearsal/mutant_campaign.hpp"
#include "rehearsal/scenario_run.hpp"

namespace tandem::apps {
namespace {

struct ScenarioOptions {
  std::string file;
  std::string out;
  bool json = false;
  int sweep = 1;
  bool mutants = false;
  int from = 0;
  int limit = 0;
  bool no_report = false;
  Stage1Options stage1;
};

// `--mutants`: the differential test of the verifier on this scenario's plan.
int run_mutant_campaign(const ScenarioOptions& o, const rehearsal::Scenario& scenario,
                        const site::Site& site) {
  const std::vector<rehearsal::MutantOutcome> outcomes =
      rehearsal::run_mutants(scenario, site, o.sweep, {o.from, o.limit});
  const rehearsal::CampaignTable table = rehearsal::tabulate(outcomes);
  std::cout << scenario.id << ": " << outcomes.size() << " plans\n\n" << table.to_markdown();
  if (!o.out.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const rehearsal::MutantOutcome& m : outcomes) list.push_back(m.to_json());
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    const std::filesystem::path file = std::filesystem::path(o.out) / "mutants.json";
    if (ec ||
        !write_file_atomically(
            file,
            dump_json({{"scenario", scenario.id}, {"mutants", list}, {"table", table.to_json()}}) +
                "\n")) {
      std::cout << file.string() << ": error: cannot write the file\n";
      return kUsage;
    }
    std::cout << "wrote " << file.string() << "\n";
  }
  return table.verified_unsafe == 0 && table.normalize_worse.empty() ? kOk : kFindings;
}

render::ReportInputs scenario_report(const rehearsal::Scenario& s,
                                     const rehearsal::ScenarioOutcome& o) {
  render::ReportInputs in;
  in.title = "Scenario " + s.id + " (" + s.category + ")";
  in.instruction = s.instruction;
  in.understood = o.plan.understood;
  in.action_sequence = o.plan.sequence_text;
  if (o.plan.verified) in.findings.push_back({"verified: the verifier found no error", {}});
  for (const planner::Finding& f : o.plan.findings) {
    in.findings.push_back({std::string(f.error ? "error" : "warning") + " [" +
                               std::string(planner::to_string(f.kind)) + "] " + f.message,
                           f.counter_example});
  }
  // What stopped the plan before the verifier (the checker, the compiler, a planner).
  if (o.plan.findings.empty()) {
    for (const std::string& e : o.plan.errors) in.findings.push_back({e, {}});
  }
  for (const auto& [machine, xml] : o.plan.trees) in.trees.push_back({machine + ".xml", xml});
  in.criteria = o.criteria;
  if (o.runs.size() > 1) in.sweep = o.runs;
  in.verdict = o.success ? "SUCCESS" : "FAILED: " + o.reason;
  return in;
}

void print_outcome(std::ostream& out, const rehearsal::ScenarioOutcome& o) {
  out << o.id << " (" << o.category << "): " << (o.success ? "SUCCESS" : "FAILED") << "\n  \""
      << o.instruction << "\"\n";
  char buf[200];
  std::snprintf(buf, sizeof buf, "  plan: %s, %d nodes, %d redundant flags, %.2f ms\n",
                o.plan.planned ? (o.plan.verified ? "verified" : "NOT verified") : "none",
                o.plan.nodes, o.plan.redundant_flags, o.plan.seconds * 1000);
  out << buf;
  for (const std::string& e : o.plan.errors) out << "    " << e << "\n";
  if (o.rehearsed) {
    std::snprintf(buf, sizeof buf, "  rehearsal: %.1f s simulated in %.2f s (%.0fx), %s\n",
                  o.rehearsal.sim_time_s, o.rehearsal.wall_s, o.rehearsal.real_time_factor(),
                  o.rehearsal.outcome.c_str());
    out << buf;
  }
  for (const rehearsal::CriterionResult& c : o.criteria) {
    out << "  [" << (c.passed ? "ok" : "FAIL") << "] " << c.name << ": " << c.measured
        << " (expected " << c.expected << ")\n";
  }
  if (o.runs.size() > 1) {
    int passed = 0;
    for (const rehearsal::SweepRun& r : o.runs) passed += r.success;
    out << "  sweep: " << passed << " of " << o.runs.size() << " runs succeeded\n";
    for (const rehearsal::SweepRun& r : o.runs) {
      if (!r.success)
        out << "    seed " << r.seed << (r.varied ? " --vary" : "") << ": " << r.reason << "\n";
    }
  }
  if (o.failed_as_expected) out << "  failed as this broken scenario expects\n";
}

int run(const ScenarioOptions& o) {
  if (o.sweep < 1) {
    std::cout << "error: --sweep needs at least 1\n";
    return kUsage;
  }
  rehearsal::ScenarioLoadResult loaded = rehearsal::load_scenario_file(o.file);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.scenario) return kUsage;
  try {
    if (o.mutants) return run_mutant_campaign(o, *loaded.scenario, *loaded.site);
    const rehearsal::ScenarioOutcome outcome =
        rehearsal::run_scenario(*loaded.scenario, *loaded.site, o.out, o.sweep,
                                scenario_stage1(o.stage1), scenario_stage2(o.stage1));
    if (o.json) {
      std::cout << dump_json(outcome.to_json()) << "\n";
    } else {
      print_outcome(std::cout, outcome);
      if (!o.out.empty()) std::cout << "  wrote " << o.out << "/outcome.json\n";
    }
    if (!o.out.empty() && outcome.rehearsed && !o.no_report) {
      std::ostringstream said;  // with --json, stdout holds the outcome alone
      std::streambuf* saved = o.json ? std::cout.rdbuf(said.rdbuf()) : nullptr;
      const bool written =
          write_report(o.out, scenario_report(*loaded.scenario, outcome), outcome.rehearsal,
                       *loaded.site, loaded.scenario->site.string());
      if (saved != nullptr) std::cout.rdbuf(saved);
      if (!written) return kUsage;
    }
    if (loaded.scenario->expect_failure) return outcome.failed_as_expected ? kOk : kFindings;
    return outcome.success ? kOk : kFindings;
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return kUsage;
  }
}

}  // namespace

Command add_scenario(CLI::App& app) {
  auto o = std::make_shared<ScenarioOptions>();
  CLI::App* cmd = app.add_subcommand(
      "scenario", "Run one benchmark scenario: plan, verify, rehearse and judge it on the twin");
  cmd->add_option("file", o->file, "Scenario file (scenarios/*/NN_name.json)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->out, "Directory for the plan, result.json and outcome.json");
  cmd->add_option("--sweep", o->sweep,
                  "Rehearsals: the nominal one, then varied ones (rehearse --vary)")
      ->capture_default_str();
  cmd->add_flag("--mutants", o->mutants,
                "Verify and rehearse every mutant of the plan instead (exit 1 on any verified "
                "mutant that is unsafe on the twin); writes mutants.json under -o");
  cmd->add_option("--from", o->from,
                  "With --mutants: start at mutant I (0 is the first; the plan itself and its "
                  "normalized form are rehearsed only from 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--limit", o->limit, "With --mutants: only N mutants")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", o->json, "Print the outcome as JSON");
  cmd->add_flag("--no-report", o->no_report,
                "With -o: no replay.json, frames/ or report.html beside outcome.json");
  add_stage1_options(*cmd, o->stage1);
  return [o, cmd]() { return cmd->parsed() ? run(*o) : -1; };
}

}  // namespace tandem::apps
