// tandem verify PLAN.txt --site SITE [--json]: every interleaving of the plan's steps.

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/verify_output.hpp"
#include "planner/action_sequence_parser.hpp"
#include "planner/plan_checker.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct VerifyOptions {
  std::string plan;
  std::string site = "assets/sites/paper_site.json";
  bool json = false;
};

int run_verify(const VerifyOptions& o) {
  std::vector<site::Diagnostic> diagnostics;
  auto fail = [&](int code) {
    if (o.json) {
      std::cout << dump_json({{"file", o.plan},
                              {"ok", false},
                              {"diagnostics", diagnostics_json(diagnostics)}})
                << "\n";
    } else {
      print_diagnostics(std::cout, diagnostics);
    }
    return code;
  };
  const auto text = site::read_text_file(o.plan);
  if (!text) {
    diagnostics.push_back({site::Severity::kError, o.plan, 0, 0, "", "cannot read the file"});
    return fail(kUsage);
  }
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  diagnostics = loaded.diagnostics;
  if (!loaded.site) return fail(kFindings);
  planner::ParseResult parsed = planner::parse_action_sequence(*text, o.plan);
  diagnostics.insert(diagnostics.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
  if (!parsed.sequence) return fail(kFindings);
  planner::PlanCheck check = planner::check_plan(*parsed.sequence, *loaded.site, o.plan);
  diagnostics.insert(diagnostics.end(), check.diagnostics.begin(), check.diagnostics.end());
  if (site::has_errors(diagnostics)) return fail(kFindings);
  const planner::PlanModel model =
      planner::model_of_plan(check.explicit_sequence, *loaded.site, o.plan, diagnostics);
  if (site::has_errors(diagnostics)) return fail(kFindings);
  const planner::VerifyReport report = planner::verify_model(model, *loaded.site);
  if (o.json) {
    nlohmann::json j = verify_json(report);
    j["file"] = o.plan;
    j["diagnostics"] = diagnostics_json(diagnostics);
    std::cout << dump_json(j) << "\n";
  } else {
    print_diagnostics(std::cout, diagnostics);
    print_verify(std::cout, o.plan, report);
  }
  return report.ok() ? kOk : kFindings;
}

}  // namespace

Command add_verify(CLI::App& app) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Explore every interleaving of a plan: deadlocks, unsafe states, races, redundant flags");
  cmd->add_option("plan", options->plan, "Action Sequence text file")->required();
  cmd->add_option("--site", options->site, "Site file")->capture_default_str();
  cmd->add_flag("--json", options->json, "Print the report as JSON");
  return [options, cmd]() { return cmd->parsed() ? run_verify(*options) : -1; };
}

}  // namespace tandem::apps
