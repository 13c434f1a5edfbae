#include "planner/llm/llm_planner.hpp"

#include "planner/llm/structured_plan.hpp"
#include "planner/llm/tree_stage.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/sync/restate.hpp"
#include "planner/sync/task.hpp"
#include "planner/verify/model_checker.hpp"
#include "planner/verify/plan_model.hpp"

namespace tandem::planner::llm {
namespace {

void add_errors(const std::vector<common::Diagnostic>& diagnostics, std::vector<std::string>& out) {
  for (const common::Diagnostic& d : diagnostics) {
    if (d.severity == common::Severity::kError) out.push_back(d.format());
  }
}

}  // namespace

nlohmann::json schema_for(FlagMode mode) {
  return mode == FlagMode::kDerive ? task_schema() : sequence_schema();
}

std::vector<std::string> judge_reply(const std::string& reply, bool structured, FlagMode mode,
                                     const site::Site& site,
                                     std::optional<ActionSequence>& sequence, std::string& text,
                                     std::vector<std::string>* restatement) {
  std::vector<std::string> findings;
  sequence.reset();
  if (restatement != nullptr) restatement->clear();
  if (mode == FlagMode::kDerive) {
    const Converted<Task> task = task_from_json(reply);
    if (!task.value) return {"the reply is not a task: " + task.error};
    const CoordinatedPlan plan = coordinate(*task.value, site);
    if (!plan.sequence) return {"the task cannot be coordinated: " + plan.error};
    text = print_action_sequence(*plan.sequence);
    if (restatement != nullptr) *restatement = restate(*task.value, *plan.sequence, site).lines;
  } else if (structured ||
             (json_object_in(reply) && reply.find("\"steps\"") != std::string::npos)) {
    const Converted<std::string> converted = sequence_text_from_json(reply);
    if (!converted.value)
      return {"the reply is not a plan in the JSON structure: " + converted.error};
    text = *converted.value;
  } else {
    text = reply;
  }
  ParseResult parsed = parse_action_sequence(text, "reply");
  add_errors(parsed.diagnostics, findings);
  if (!parsed.sequence) {
    if (findings.empty()) findings.push_back("the reply holds no Action Sequence");
    return findings;
  }
  const PlanCheck check = check_plan(*parsed.sequence, site, "reply");
  add_errors(check.diagnostics, findings);
  if (!findings.empty()) return findings;
  std::vector<common::Diagnostic> model_diagnostics;
  const PlanModel model = model_of_plan(check.explicit_sequence, site, "reply", model_diagnostics);
  add_errors(model_diagnostics, findings);
  if (!findings.empty()) return findings;
  findings = verifier_findings(verify_model(model, site));
  if (findings.empty()) sequence = check.explicit_sequence;
  return findings;
}

LlmPlan plan_with_llm(const std::string& instruction, const site::Site& site, ChatClient& client,
                      const LlmOptions& options) {
  LlmPlan out;
  const bool structured = client.settings().schema.has_value();
  Prompts prompts;
  try {
    prompts = plan_prompts(options.prompts, site, instruction, options.flags, structured);
  } catch (const std::runtime_error& e) {
    out.error = e.what();
    return out;
  }
  out.system_prompt = prompts.system;
  // The latest round's reading; the rounds end at the first one accepted.
  std::optional<ActionSequence> sequence;
  std::string text;
  std::vector<std::string> understood;
  RoundHooks hooks;
  hooks.judge = [&](const std::string& reply, bool as_json) {
    return judge_reply(reply, as_json, options.flags, site, sequence, text, &understood);
  };
  if (options.review) {
    // The person sees the plan as read and, in derive mode, what it was understood to do.
    hooks.review = [&](const std::string&, const std::vector<std::string>& findings) {
      std::string shown = text;
      if (!understood.empty()) shown += "understood:\n";
      for (const std::string& line : understood) shown += "  " + line + "\n";
      return options.review(shown, findings);
    };
  }
  hooks.repair = [&](const std::string& why) {
    return repair_prompt(options.prompts, why, options.flags, structured);
  };
  static_cast<Rounds&>(out) =
      run_rounds(client, prompts.system, prompts.user, options.repair_rounds, hooks, "plan");
  if (out.passed) {
    out.sequence = std::move(sequence);
    out.sequence_text = std::move(text);
    out.restatement = std::move(understood);
  }
  return out;
}

}  // namespace tandem::planner::llm
