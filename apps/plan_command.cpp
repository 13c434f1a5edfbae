// tandem plan "INSTRUCTION" [--site SITE] -o DIR [--planner offline|openai|anthropic|auto]
// [--dialect ...] [--bt-stage compiler|llm]: stage 1 (apps/stage1.hpp) + check + stage 2
// (the compiler, or the model: apps/stage2.hpp); writes action_sequence.txt,
// bt/<machine>.xml and plan.json.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "apps/stage1.hpp"
#include "apps/stage2.hpp"
#include "apps/verify_output.hpp"
#include "common/file_io.hpp"
#include "planner/plan_pipeline.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct PlanOptions {
  std::string instruction;
  std::string site = "assets/sites/paper_site.json";
  std::string out_dir;
  Stage1Options stage1;
  std::string dialect = "btcpp4";
  bool verify = true;
};

// The trees a plan directory gets: the compiler's, or the model's in their place.
struct TreeFile {
  std::string machine;
  std::string model_name;
  std::string xml;
  int nodes = 0;
};

int run_plan(const PlanOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  site::SiteLoadResult site = site::load_site_file(o.site);
  print_diagnostics(std::cout, site.diagnostics);
  if (!site.site) return kFindings;
  Stage1Result plan = run_stage1(o.instruction, *site.site, o.stage1, std::cout);
  if (!plan.usage_error.empty()) {
    std::cout << "error: " << plan.usage_error << "\n";
    return kUsage;
  }
  if (plan.cancelled) return 130;  // as a shell reports Ctrl-C
  if (!plan.sequence) return kFindings;
  if (!plan.restatement.empty()) {
    std::cout << "understood:\n";
    for (const std::string& line : plan.restatement) std::cout << "  " << line << "\n";
  }
  planner::CompileOptions options;
  options.dialect =
      o.dialect == "ros2-tms" ? planner::TreeDialect::kRos2Tms : planner::TreeDialect::kBtcpp4;
  const planner::PipelineResult r = planner::check_compile_verify(
      *plan.sequence, *site.site, options, "action_sequence.txt", o.verify);
  print_diagnostics(std::cout, r.check.diagnostics);
  if (r.compiled) print_diagnostics(std::cout, r.compiled->diagnostics);
  if (!r.compiled_ok()) return kFindings;
  const planner::PlanCheck& check = r.check;
  const planner::CompileResult& compiled = *r.compiled;
  const std::optional<planner::VerifyReport>& verified = r.verified;
  print_diagnostics(std::cout, r.model_diagnostics);
  if (verified) print_verify(std::cout, "action_sequence.txt", *verified);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<TreeFile> tree_files;
  for (const planner::CompiledTree& t : compiled.trees)
    tree_files.push_back({t.machine, t.model_name, t.xml, t.node_count});
  long tokens = plan.tokens;
  double llm_seconds = plan.llm_seconds;
  std::optional<Stage2Result> stage2;
  if (o.stage1.bt_stage == "llm") {
    if (verified && !verified->ok()) {
      std::cout << "error: stage 2 by the model needs a verified plan; the plan above is not\n";
      return kFindings;
    }
    stage2 = run_llm_trees(check.explicit_sequence, *site.site, o.stage1, o.dialect, std::cout);
    if (!stage2->usage_error.empty()) {
      std::cout << "error: " << stage2->usage_error << "\n";
      return kUsage;
    }
    if (stage2->cancelled) return 130;
    // Nothing is written: a directory with the compiler's trees would pass for the model's.
    if (stage2->trees.empty()) return kFindings;
    print_verify(std::cout, "the model's trees", *stage2->verified);
    tree_files.clear();
    for (std::size_t k = 0; k < stage2->trees.size(); ++k) {
      const planner::llm::WrittenTree& t = stage2->trees[k];
      const site::Machine* m = site.site->find_machine(t.machine);
      tree_files.push_back({t.machine, m ? m->model_name : "", t.xml, stage2->node_counts.at(k)});
    }
    tokens += stage2->tokens;
    llm_seconds += stage2->llm_seconds;
  }
  const std::string text = planner::print_action_sequence(check.explicit_sequence);
  std::cout << text;
  std::set<std::string> generated;
  for (const planner::FlagDescription& d : check.explicit_sequence.flags) generated.insert(d.flag);
  std::set<std::string> all_flags = generated;
  for (const planner::Step& s : check.explicit_sequence.steps) {
    if (s.depends_on) planner::collect_flags(*s.depends_on, all_flags);
  }
  nlohmann::json report = {{"instruction", o.instruction},
                           {"site", o.site},
                           {"planner", plan.planner},
                           {"dialect", o.dialect},
                           {"steps", check.explicit_sequence.steps.size()},
                           {"flags", all_flags},
                           {"generated_flags", generated},
                           {"seconds", seconds},
                           {"bt_stage", o.stage1.bt_stage},
                           {"tokens", tokens},
                           {"llm_seconds", llm_seconds}};
  if (!plan.llm.is_null()) report["llm"] = plan.llm;
  if (stage2) {
    report["bt_llm"] = stage2->llm;
    report["tree_verification"] = verify_json(*stage2->verified);
  }
  if (!plan.restatement.empty()) report["understood"] = plan.restatement;
  nlohmann::json trees = nlohmann::json::array();
  int nodes = 0;
  for (const TreeFile& t : tree_files) {
    trees.push_back({{"machine", t.machine},
                     {"model_name", t.model_name},
                     {"file", "bt/" + t.machine + ".xml"},
                     {"nodes", t.nodes}});
    nodes += t.nodes;
  }
  report["trees"] = trees;
  report["nodes"] = nodes;
  if (verified) report["verification"] = verify_json(*verified);
  const int code = !verified || verified->ok() ? kOk : kFindings;
  if (o.out_dir.empty()) {
    std::cout << dump_json(report) << "\n";
    return code;
  }
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(o.out_dir) / "bt", ec);
  if (ec) {
    std::cout << o.out_dir << ": error: cannot create the directory: " << ec.message() << "\n";
    return kUsage;
  }
  const std::filesystem::path dir(o.out_dir);
  bool ok = write_file_atomically(dir / "action_sequence.txt", text);
  for (const TreeFile& t : tree_files) {
    ok = ok && write_file_atomically(dir / "bt" / (t.machine + ".xml"), t.xml);
  }
  ok = ok && write_file_atomically(dir / "plan.json", dump_json(report) + "\n");
  if (!ok) {
    std::cout << o.out_dir << ": error: cannot write the plan files\n";
    return kUsage;
  }
  std::cout << "\nwrote " << (dir / "action_sequence.txt").string() << ", " << tree_files.size()
            << (stage2 ? " trees by the model" : " trees") << " under " << (dir / "bt").string()
            << " (" << nodes << " nodes), " << (dir / "plan.json").string() << " in "
            << seconds * 1000 << " ms\n";
  return code;
}

}  // namespace

Command add_run(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  auto seed = std::make_shared<std::uint64_t>(1);
  CLI::App* cmd = app.add_subcommand("run",
                                     "Plan, verify, compile and rehearse an instruction on the "
                                     "twin; writes the plan and result.json");
  cmd->add_option("instruction", o->instruction, "The instruction, in English")->required();
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("-o,--output", o->out_dir, "Directory for the plan files and result.json")
      ->capture_default_str();
  cmd->add_option("--seed", *seed, "Seed of the twin and sensing")->capture_default_str();
  auto confirm = std::make_shared<bool>(false);
  cmd->add_flag("--confirm", *confirm,
                "Ask before rehearsing, once the plan and what was understood are printed");
  auto no_report = std::make_shared<bool>(false);
  cmd->add_flag("--no-report", *no_report,
                "Write result.json only (no replay.json, frames/ or report.html)");
  add_stage1_options(*cmd, o->stage1);
  o->out_dir = "out/run";
  return [o, seed, confirm, no_report, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    const int planned = run_plan(*o);
    if (planned != kOk) return planned;
    if (*confirm) {
      // The person who gave the instruction reads what was understood, then decides.
      std::cout << "\nrehearse this plan on the twin? [y/N] " << std::flush;
      std::string answer;
      std::getline(std::cin, answer);
      if (answer != "y" && answer != "Y" && answer != "yes" && answer != "Yes") {
        std::cout << "\nnot rehearsed: the plan is in " << o->out_dir << "\n";
        return kOk;
      }
    }
    std::cout << "\nrehearsing on the twin...\n";
    TreeRehearsal run;
    run.inputs = {o->out_dir};
    run.site_file = o->site;
    run.out = (std::filesystem::path(o->out_dir) / "result.json").string();
    run.seed = *seed;
    run.report = !*no_report;
    return rehearse_trees(run);
  };
}

Command add_plan(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan an English instruction into an Action Sequence and behavior trees");
  cmd->add_option("instruction", o->instruction, "The instruction, in English")->required();
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("-o,--output", o->out_dir, "Directory for the plan files (else print)");
  add_stage1_options(*cmd, o->stage1);
  cmd->add_option("--dialect", o->dialect, "Tree dialect")
      ->check(CLI::IsMember({"btcpp4", "ros2-tms"}))
      ->capture_default_str();
  cmd->add_flag("!--no-verify", o->verify,
                "Skip the verifier (it runs by default; findings go to plan.json)");
  return [o, cmd]() { return cmd->parsed() ? run_plan(*o) : -1; };
}

}  // namespace tandem::apps
