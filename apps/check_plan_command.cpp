// tandem check-plan FILE --site SITE [--json] [--print]

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "common/file_io.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct CheckPlanOptions {
  std::string plan;
  std::string site = "assets/sites/paper_site.json";
  bool json = false;
  bool print = false;
};

int run_check_plan(const CheckPlanOptions& options) {
  std::vector<common::Diagnostic> diagnostics;
  nlohmann::json report = {{"file", options.plan}, {"site", options.site}};
  auto finish = [&](int code) {
    const int errors = common::count(diagnostics, common::Severity::kError);
    const int warnings = common::count(diagnostics, common::Severity::kWarning);
    if (options.json) {
      report["ok"] = errors == 0;
      report["errors"] = errors;
      report["warnings"] = warnings;
      report["diagnostics"] = diagnostics_json(diagnostics);
      std::cout << dump_json(report) << "\n";
    } else {
      print_diagnostics(std::cout, diagnostics);
      std::cout << options.plan << ": " << errors << " error" << (errors == 1 ? "" : "s") << ", "
                << warnings << " warning" << (warnings == 1 ? "" : "s") << "\n";
    }
    return code;
  };

  const auto text = common::read_text_file(options.plan);
  if (!text) {
    diagnostics.push_back(
        {common::Severity::kError, options.plan, 0, 0, "", "cannot read the file"});
    return finish(kUsage);
  }
  site::SiteLoadResult loaded = site::load_site_file(options.site);
  diagnostics = loaded.diagnostics;
  if (!loaded.site) return finish(kFindings);

  planner::ParseResult parsed = planner::parse_action_sequence(*text, options.plan);
  diagnostics.insert(diagnostics.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
  if (!parsed.sequence) return finish(kFindings);

  planner::PlanCheck check = planner::check_plan(*parsed.sequence, *loaded.site, options.plan);
  diagnostics.insert(diagnostics.end(), check.diagnostics.begin(), check.diagnostics.end());
  const std::string canonical = planner::print_action_sequence(check.explicit_sequence);
  report["steps"] = check.explicit_sequence.steps.size();
  report["inferred_effects"] = check.inferred.size();
  report["explicit_sequence"] = canonical;
  const int code = common::has_errors(diagnostics) ? kFindings : kOk;
  const int result = finish(code);
  if (options.print && !options.json) std::cout << "\n" << canonical;
  return result;
}

}  // namespace

Command add_check_plan(CLI::App& app) {
  auto options = std::make_shared<CheckPlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check-plan", "Parse and validate an Action Sequence against a site; infer missing effects");
  cmd->add_option("file", options->plan, "Action Sequence text file (an LLM reply is fine)")
      ->required();
  cmd->add_option("--site", options->site, "Site file")->capture_default_str();
  cmd->add_flag("--json", options->json, "Print the findings as JSON");
  cmd->add_flag("--print", options->print,
                "Also print the canonical sequence with every effect explicit");
  return [options, cmd]() { return cmd->parsed() ? run_check_plan(*options) : -1; };
}

}  // namespace tandem::apps
