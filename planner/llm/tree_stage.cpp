#include "planner/llm/tree_stage.hpp"

#include <map>
#include <set>

#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/verify/plan_model.hpp"
#include "planner/verify/tree_lifter.hpp"

namespace tandem::planner::llm {
namespace {

GateSemantics semantics_of(const std::string& dialect) {
  return dialect == "ros2-tms" ? GateSemantics::kBlock : GateSemantics::kHalt;
}

void add_errors(const std::vector<common::Diagnostic>& diagnostics, std::vector<std::string>& out) {
  for (const common::Diagnostic& d : diagnostics) {
    if (d.severity == common::Severity::kError) out.push_back(d.format());
  }
}

}  // namespace

std::vector<std::string> verifier_findings(const VerifyReport& report) {
  std::vector<std::string> out;
  for (const Finding& f : report.findings) {
    if (!f.error) continue;
    std::string line = std::string(to_string(f.kind)) + ": " + f.message;
    for (const std::string& event : f.counter_example) line += "\n    " + event;
    out.push_back(line);
  }
  return out;
}

std::optional<WorkSummary> plan_work(const ActionSequence& plan, const site::Site& site,
                                     const std::string& dialect) {
  std::vector<common::Diagnostic> diagnostics;
  const PlanModel model = model_of_plan(plan, site, "plan", diagnostics, semantics_of(dialect));
  if (common::has_errors(diagnostics)) return std::nullopt;
  return verify_model(model, site).work;
}

std::vector<std::string> judge_trees(const std::string& reply, bool structured,
                                     const ActionSequence& plan, const site::Site& site,
                                     const std::string& dialect,
                                     const std::optional<WorkSummary>& expected,
                                     std::vector<WrittenTree>& trees,
                                     std::optional<VerifyReport>& report) {
  trees.clear();
  report.reset();
  std::vector<WrittenTree> written;
  if (structured || (json_object_in(reply) && reply.find("\"trees\"") != std::string::npos)) {
    Converted<std::vector<WrittenTree>> converted = trees_from_json(reply);
    if (!converted.value)
      return {"the reply is not trees in the JSON structure: " + converted.error};
    written = std::move(*converted.value);
  } else {
    written = trees_from_text(reply);
  }
  if (written.empty()) return {"the reply holds no tree (an XML document <root>...</root>)"};

  // Each tree alone first: whose it is, and in which dialect it runs.
  std::vector<std::string> findings;
  std::map<std::string, std::string> file_of;  // machine -> the tree that drives it
  std::vector<TreeSource> sources;
  for (std::size_t k = 0; k < written.size(); ++k) {
    const WrittenTree& w = written[k];
    const std::string file =
        (w.machine.empty() ? "tree " + std::to_string(k + 1) : w.machine) + ".xml";
    std::vector<common::Diagnostic> diagnostics;
    const PlanModel alone = lift_trees({{file, w.xml}}, site, diagnostics);
    add_errors(diagnostics, findings);
    if (common::has_errors(diagnostics) || alone.steps.empty()) continue;
    const std::string& machine = alone.steps.front().machine;
    if (!w.machine.empty() && w.machine != machine) {
      findings.push_back(file + ": the tree is named for " + w.machine + " but drives " + machine);
      continue;
    }
    if (alone.steps.front().semantics != semantics_of(dialect)) {
      findings.push_back(file + ": the tree is not written in the " + dialect + " dialect");
      continue;
    }
    if (const auto [it, fresh] = file_of.emplace(machine, file); !fresh) {
      findings.push_back(file + ": a second tree for " + machine + " (the first is " + it->second +
                         ")");
      continue;
    }
    sources.push_back({file, w.xml});
    trees.push_back({machine, w.xml});
  }
  std::set<std::string> needed;
  for (const Step& s : plan.steps) needed.insert(s.machine());
  for (const std::string& m : needed) {
    if (!file_of.count(m)) findings.push_back("no tree for " + m + ", which has steps in the plan");
  }
  if (!findings.empty()) {
    trees.clear();
    return findings;
  }

  std::vector<common::Diagnostic> diagnostics;
  const PlanModel model = lift_trees(sources, site, diagnostics);
  add_errors(diagnostics, findings);
  if (!findings.empty()) {
    trees.clear();
    return findings;
  }
  VerifyOptions options;
  options.expected_work = expected;
  report = verify_model(model, site, options);
  findings = verifier_findings(*report);
  if (!findings.empty()) trees.clear();
  return findings;
}

LlmTrees trees_with_llm(const ActionSequence& plan, const site::Site& site, ChatClient& client,
                        const TreeStageOptions& options) {
  LlmTrees out;
  const bool structured = client.settings().schema.has_value();
  const std::string& dialect = options.inputs.dialect;
  Prompts prompts;
  try {
    prompts = tree_prompts(options.prompts, site, print_action_sequence(plan), options.inputs,
                           structured);
  } catch (const std::runtime_error& e) {
    out.error = e.what();
    return out;
  }
  out.system_prompt = prompts.system;
  const std::optional<WorkSummary> expected = plan_work(plan, site, dialect);
  if (!expected) {
    out.error = "the plan finishes in no interleaving: there is no work to hold the trees to";
    return out;
  }
  std::vector<WrittenTree> trees;
  std::optional<VerifyReport> report;
  RoundHooks hooks;
  hooks.judge = [&](const std::string& reply, bool as_json) {
    return judge_trees(reply, as_json, plan, site, dialect, expected, trees, report);
  };
  if (options.review) {
    hooks.review = [&](const std::string& reply, const std::vector<std::string>& findings) {
      return options.review(reply, findings);
    };
  }
  hooks.repair = [&](const std::string& why) {
    return tree_repair_prompt(options.prompts, why, structured);
  };
  static_cast<Rounds&>(out) =
      run_rounds(client, prompts.system, prompts.user, options.repair_rounds, hooks, "trees");
  if (out.passed) {
    out.trees = std::move(trees);
    out.verified = std::move(report);
  }
  return out;
}

}  // namespace tandem::planner::llm
