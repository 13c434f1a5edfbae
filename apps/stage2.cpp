#include "apps/stage2.hpp"

#include <iostream>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "apps/commands.hpp"
#include "apps/model_connection.hpp"
#include "executor/xml_loader.hpp"
#include "planner/compile/bt_compiler.hpp"
#include "planner/llm/tree_stage.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/plan_checker.hpp"

namespace tandem::apps {
namespace {

namespace llm = planner::llm;

planner::TreeDialect tree_dialect(const std::string& dialect) {
  return dialect == "ros2-tms" ? planner::TreeDialect::kRos2Tms : planner::TreeDialect::kBtcpp4;
}

// The prompt's worked example: the site's own small plan and the compiler's trees for it.
void add_example(const site::Site& site, const std::string& dialect,
                 llm::TreePromptInputs& inputs) {
  const std::optional<planner::ActionSequence> example = llm::example_plan(site);
  if (!example) {
    inputs.example_sequence = "(this site has no example)";
    inputs.example_trees = "(none)";
    return;
  }
  const planner::PlanCheck check = planner::check_plan(*example, site, "example");
  planner::CompileOptions options;
  options.dialect = tree_dialect(dialect);
  const planner::CompileResult compiled =
      planner::compile_trees(check.explicit_sequence, site, options, "example");
  inputs.example_sequence = planner::print_action_sequence(check.explicit_sequence);
  for (const planner::CompiledTree& t : compiled.trees)
    inputs.example_trees += "The tree of " + t.machine + ":\n" + t.xml + "\n";
}

}  // namespace

Stage2Result run_llm_trees(const planner::ActionSequence& plan, const site::Site& site,
                           const Stage1Options& o, const std::string& dialect, std::ostream& out) {
  Stage2Result result;
  const std::string api = o.planner == "openai" || o.planner == "anthropic" ? o.planner : o.llm;
  if (o.model.empty()) {
    result.usage_error = "--bt-stage llm needs --model";
    return result;
  }
  llm::TreeStageOptions options;
  options.repair_rounds = o.repair;
  try {
    if (!o.prompts.empty()) options.prompts = llm::prompts_with_overrides(o.prompts);
  } catch (const std::runtime_error& e) {
    result.usage_error = e.what();
    return result;
  }
  if (o.hitl) {
    // A person reads each round's trees and findings (stage 1's --feedback file scripts
    // stage 1 only).
    options.review = [&out](const std::string& reply, const std::vector<std::string>& findings) {
      out << "\n--- the model's trees ---\n" << reply << "\n";
      for (const std::string& f : findings) out << "finding: " << f << "\n";
      return ask_person(out);
    };
  }
  options.inputs.dialect = dialect;
  options.inputs.catalog = node_catalog_text();
  add_example(site, dialect, options.inputs);
  std::unique_ptr<ModelConnection> connection;
  try {
    connection = std::make_unique<ModelConnection>(
        o, api, o.structured ? std::optional(llm::trees_schema()) : std::nullopt, "trees");
  } catch (const std::runtime_error& e) {
    result.usage_error = e.what();
    return result;
  }
  out << "stage 2: the model writes the trees (" << api << ", " << o.model << ")\n";
  llm::LlmTrees trees;
  if (!ask_cancellably(out, result.error, [&] {
        trees = llm::trees_with_llm(plan, site, connection->client(), options);
      })) {
    result.cancelled = true;
    return result;
  }
  print_rounds(out, trees);
  for (const llm::WrittenTree& t : trees.trees) {
    const executor::TreeLoadResult loaded = executor::load_tree_xml(t.xml, t.machine + ".xml");
    result.node_counts.push_back(loaded.tree ? static_cast<int>(loaded.tree->nodes().size()) : 0);
  }
  result.error = trees.error;
  result.trees = std::move(trees.trees);
  result.verified = std::move(trees.verified);
  result.tokens = trees.prompt_tokens + trees.completion_tokens;
  result.llm_seconds = trees.seconds;
  result.llm = conversation_json(*connection, trees, trees.system_prompt);
  result.llm.update({{"dialect", dialect}, {"repair", o.repair}});
  return result;
}

rehearsal::Stage2 scenario_stage2(const Stage1Options& options) {
  if (options.bt_stage != "llm") return {};
  return [options](const planner::ActionSequence& plan, const site::Site& site) {
    Stage2Result r = run_llm_trees(plan, site, options, "btcpp4", std::cout);
    rehearsal::Stage2Trees out;
    for (std::size_t k = 0; k < r.trees.size(); ++k) {
      out.trees.emplace_back(r.trees[k].machine, r.trees[k].xml);
      out.nodes += r.node_counts.at(k);
    }
    out.tokens = r.tokens;
    out.details = std::move(r.llm);
    if (!r.usage_error.empty()) out.errors.push_back(r.usage_error);
    if (!r.error.empty()) out.errors.push_back("stage 2: " + r.error);
    return out;
  };
}

}  // namespace tandem::apps
