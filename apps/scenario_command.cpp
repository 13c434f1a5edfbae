// tandem scenario FILE.json [-o DIR] [--json]
// Runs one benchmark scenario: plan, verify, rehearse, judge its criteria on the twin.

#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "rehearsal/scenario_run.hpp"

namespace tandem::apps {
namespace {

struct ScenarioOptions {
  std::string file;
  std::string out;
  bool json = false;
};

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
  if (o.failed_as_expected) out << "  failed as this broken scenario expects\n";
}

int run(const ScenarioOptions& o) {
  rehearsal::ScenarioLoadResult loaded = rehearsal::load_scenario_file(o.file);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.scenario) return kUsage;
  try {
    const rehearsal::ScenarioOutcome outcome =
        rehearsal::run_scenario(*loaded.scenario, *loaded.site, o.out);
    if (o.json) {
      std::cout << dump_json(outcome.to_json()) << "\n";
    } else {
      print_outcome(std::cout, outcome);
      if (!o.out.empty()) std::cout << "  wrote " << o.out << "/outcome.json\n";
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
  cmd->add_flag("--json", o->json, "Print the outcome as JSON");
  return [o, cmd]() { return cmd->parsed() ? run(*o) : -1; };
}

}  // namespace tandem::apps
