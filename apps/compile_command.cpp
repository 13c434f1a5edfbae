// tandem compile PLAN [--site SITE] [--dialect btcpp4|ros2-tms] [-o DIR] [--human-gates]

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "common/file_io.hpp"
#include "planner/compile/bt_compiler.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct CompileOptions {
  std::string plan;
  std::string site = "assets/sites/paper_site.json";
  std::string dialect = "btcpp4";
  std::string out_dir;
  bool human_gates = false;
};

int run_compile(const CompileOptions& o) {
  const auto text = common::read_text_file(o.plan);
  if (!text) {
    std::cout << o.plan << ": error: cannot read the file\n";
    return kUsage;
  }
  site::SiteLoadResult site = site::load_site_file(o.site);
  print_diagnostics(std::cout, site.diagnostics);
  if (!site.site) return kFindings;
  planner::ParseResult parsed = planner::parse_action_sequence(*text, o.plan);
  print_diagnostics(std::cout, parsed.diagnostics);
  if (!parsed.sequence) return kFindings;
  planner::PlanCheck check = planner::check_plan(*parsed.sequence, *site.site, o.plan);
  print_diagnostics(std::cout, check.diagnostics);
  if (common::has_errors(check.diagnostics)) return kFindings;

  planner::CompileOptions options;
  options.dialect =
      o.dialect == "ros2-tms" ? planner::TreeDialect::kRos2Tms : planner::TreeDialect::kBtcpp4;
  options.human_gates = o.human_gates;
  planner::CompileResult compiled =
      planner::compile_trees(check.explicit_sequence, *site.site, options, o.plan);
  print_diagnostics(std::cout, compiled.diagnostics);
  if (common::has_errors(compiled.diagnostics)) return kFindings;
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) {
      std::cout << o.out_dir << ": error: cannot create the directory: " << ec.message() << "\n";
      return kUsage;
    }
  }
  int total = 0;
  for (const planner::CompiledTree& t : compiled.trees) {
    total += t.node_count;
    if (o.out_dir.empty()) {
      std::cout << t.xml;
      continue;
    }
    const auto path = std::filesystem::path(o.out_dir) / (t.machine + ".xml");
    if (!write_file_atomically(path, t.xml)) {
      std::cout << path.string() << ": error: cannot write the file\n";
      return kUsage;
    }
    std::cout << "wrote " << path.string() << " (" << t.machine << ", " << t.model_name
              << ", NN=" << t.node_count << ")\n";
  }
  std::cout << compiled.trees.size() << " trees, " << total << " nodes in all (" << o.dialect
            << ")\n";
  return kOk;
}

}  // namespace

Command add_compile(CLI::App& app) {
  auto o = std::make_shared<CompileOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compile", "Compile an Action Sequence into one behavior tree per machine");
  cmd->add_option("plan", o->plan, "Action Sequence file")->required();
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("--dialect", o->dialect, "Tree dialect")
      ->check(CLI::IsMember({"btcpp4", "ros2-tms"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", o->out_dir, "Directory for <machine>.xml (else print them)");
  cmd->add_flag("--human-gates", o->human_gates,
                "A WaitForClick before every primitive, as the authors' trees have");
  return [o, cmd]() { return cmd->parsed() ? run_compile(*o) : -1; };
}

}  // namespace tandem::apps
