// tandem verify PLAN.txt | TREE.xml... --site SITE [--json]: every interleaving of the
// plan's steps, or of the trees' gated blocks.

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/verify_output.hpp"
#include "common/file_io.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/tree_lifter.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct VerifyOptions {
  std::vector<std::string> files;
  std::string site = "assets/sites/paper_site.json";
  std::string dialect = "btcpp4";  ///< the trees a plan will be compiled to
  std::string expect_work;         ///< plan.json (or verify --json output) whose work to keep
  bool json = false;
};

bool is_xml(const std::string& f) {
  return f.size() > 4 && f.compare(f.size() - 4, 4, ".xml") == 0;
}

// The work a plan.json's verification states (or a `verify --json` report's).
std::optional<planner::WorkSummary> read_expected_work(const std::string& file,
                                                       std::string& error) {
  const auto text = common::read_text_file(file);
  if (!text) {
    error = "cannot read the file";
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  const nlohmann::json* work = nullptr;
  if (j.is_object() && j.contains("verification") && j["verification"].is_object() &&
      j["verification"].contains("work")) {
    work = &j["verification"]["work"];
  } else if (j.is_object() && j.contains("work")) {
    work = &j["work"];
  }
  if (work == nullptr) {
    error = j.is_discarded() ? "not JSON"
                             : "states no work (expected plan.json's verification.work, or work)";
    return std::nullopt;
  }
  return work_from_json(*work, error);
}

int run_verify(const VerifyOptions& o) {
  std::vector<common::Diagnostic> diagnostics;
  const std::string label =
      o.files.size() == 1 ? o.files[0] : std::to_string(o.files.size()) + " trees";
  auto fail = [&](int code) {
    if (o.json) {
      std::cout << dump_json({{"file", label},
                              {"ok", false},
                              {"diagnostics", diagnostics_json(diagnostics)}})
                << "\n";
    } else {
      print_diagnostics(std::cout, diagnostics);
    }
    return code;
  };
  std::vector<planner::TreeSource> sources;
  for (const std::string& f : o.files) {
    const auto text = common::read_text_file(f);
    if (!text) {
      diagnostics.push_back({common::Severity::kError, f, 0, 0, "", "cannot read the file"});
      return fail(kUsage);
    }
    sources.push_back({f, *text});
  }
  const bool trees = is_xml(o.files[0]);
  if (!trees && o.files.size() > 1) {
    diagnostics.push_back({common::Severity::kError, o.files[1], 0, 0, "",
                           "verify takes one plan, or tree files (.xml)"});
    return fail(kUsage);
  }
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  diagnostics = loaded.diagnostics;
  if (!loaded.site) return fail(kFindings);
  planner::PlanModel model;
  if (trees) {
    model = planner::lift_trees(sources, *loaded.site, diagnostics);
  } else {
    planner::ParseResult parsed = planner::parse_action_sequence(sources[0].xml, sources[0].file);
    diagnostics.insert(diagnostics.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
    if (!parsed.sequence) return fail(kFindings);
    planner::PlanCheck check = planner::check_plan(*parsed.sequence, *loaded.site, sources[0].file);
    diagnostics.insert(diagnostics.end(), check.diagnostics.begin(), check.diagnostics.end());
    if (common::has_errors(diagnostics)) return fail(kFindings);
    model = planner::model_of_plan(
        check.explicit_sequence, *loaded.site, sources[0].file, diagnostics,
        o.dialect == "ros2-tms" ? planner::GateSemantics::kBlock : planner::GateSemantics::kHalt);
  }
  if (common::has_errors(diagnostics)) return fail(kFindings);
  planner::VerifyOptions options;
  if (!o.expect_work.empty()) {
    std::string error;
    options.expected_work = read_expected_work(o.expect_work, error);
    if (!options.expected_work) {
      diagnostics.push_back({common::Severity::kError, o.expect_work, 0, 0, "", error});
      return fail(kUsage);
    }
  }
  const planner::VerifyReport report = planner::verify_model(model, *loaded.site, options);
  if (o.json) {
    nlohmann::json j = verify_json(report);
    j["file"] = label;
    j["diagnostics"] = diagnostics_json(diagnostics);
    std::cout << dump_json(j) << "\n";
  } else {
    print_diagnostics(std::cout, diagnostics);
    print_verify(std::cout, label, report);
  }
  return report.ok() ? kOk : kFindings;
}

}  // namespace

Command add_verify(CLI::App& app) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Explore every interleaving of a plan: deadlocks, unsafe states, races, redundant flags");
  cmd->add_option("files", options->files,
                  "An Action Sequence file, or behavior-tree XML files (one per machine)")
      ->required();
  cmd->add_option("--site", options->site, "Site file")->capture_default_str();
  cmd->add_option("--dialect", options->dialect,
                  "For a plan: the trees it will run as (their gates halt, or block)")
      ->check(CLI::IsMember({"btcpp4", "ros2-tms"}))
      ->capture_default_str();
  cmd->add_option("--expect-work", options->expect_work,
                  "plan.json (or a verify --json report) whose work the plan must do: other "
                  "loads, places or final positions are an error");
  cmd->add_flag("--json", options->json, "Print the report as JSON");
  return [options, cmd]() { return cmd->parsed() ? run_verify(*options) : -1; };
}

}  // namespace tandem::apps
