// tandem normalize PLAN [--site SITE] [-o OUT]: the plan with the fewest flags that
// keeps every verified property and cross-machine order; prints the diff.

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "common/file_io.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/normalize.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct NormalizeOptions {
  std::string plan;
  std::string site = "assets/sites/paper_site.json";
  std::string out;
};

int run_normalize(const NormalizeOptions& o) {
  const auto text = common::read_text_file(o.plan);
  if (!text) {
    std::cout << o.plan << ": error: cannot read the file\n";
    return kUsage;
  }
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kFindings;
  planner::ParseResult parsed = planner::parse_action_sequence(*text, o.plan);
  print_diagnostics(std::cout, parsed.diagnostics);
  if (!parsed.sequence) return kFindings;
  planner::PlanCheck check = planner::check_plan(*parsed.sequence, *loaded.site, o.plan);
  if (common::has_errors(check.diagnostics)) {
    print_diagnostics(std::cout, check.diagnostics);
    return kFindings;
  }
  const planner::NormalizeResult r =
      planner::normalize_sequence(check.explicit_sequence, *loaded.site);
  if (!r.ok) {
    std::cout << o.plan << ": error: " << r.why_not << "\n";
    return kFindings;
  }
  std::cout << r.diff << "\n";
  for (const std::string& f : r.removed) std::cout << o.plan << ": removed " << f << "\n";
  for (const auto& [f, why] : r.kept)
    std::cout << o.plan << ": kept " << f << ": without it, " << why << "\n";
  std::cout << o.plan << ": " << r.removed.size() << " flag" << (r.removed.size() == 1 ? "" : "s")
            << " removed, " << r.kept.size() << " kept\n";
  if (!o.out.empty() && !write_file_atomically(o.out, planner::print_action_sequence(r.sequence))) {
    std::cout << o.out << ": error: cannot write the file\n";
    return kUsage;
  }
  return kOk;
}

}  // namespace

Command add_normalize(CLI::App& app) {
  auto o = std::make_shared<NormalizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "normalize",
      "Drop every flag the plan does not need (checked by the verifier) and show the diff");
  cmd->add_option("plan", o->plan, "Action Sequence text file")->required();
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("-o,--output", o->out, "Write the normalized sequence here");
  return [o, cmd]() { return cmd->parsed() ? run_normalize(*o) : -1; };
}

}  // namespace tandem::apps
