#include "planner/llm/llm_planner.hpp"

#include "planner/llm/structured_plan.hpp"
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

std::string joined(const std::vector<std::string>& findings) {
  std::string out;
  for (const std::string& f : findings) out += "- " + f + "\n";
  return out;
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
  const VerifyReport report = verify_model(model, site);
  for (const Finding& f : report.findings) {
    if (!f.error) continue;
    std::string line = std::string(to_string(f.kind)) + ": " + f.message;
    for (const std::string& event : f.counter_example) line += "\n    " + event;
    findings.push_back(line);
  }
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
  std::vector<ChatMessage> conversation = {{"user", prompts.user}};
  for (int round = 0; round <= options.repair_rounds; ++round) {
    LlmRound r;
    ChatCall call;
    try {
      call = client.complete(prompts.system, conversation);
    } catch (const ChatError& e) {
      out.error = std::string("round ") + std::to_string(round + 1) + ": " + e.what();
      out.rounds.push_back(std::move(r));
      return out;
    }
    r.reply = call.reply.text;
    r.prompt_tokens = call.reply.prompt_tokens;
    r.completion_tokens = call.reply.completion_tokens;
    r.seconds = call.seconds;
    r.attempts = call.attempts;
    out.prompt_tokens += r.prompt_tokens;
    out.completion_tokens += r.completion_tokens;
    out.seconds += r.seconds;
    std::optional<ActionSequence> sequence;
    std::string text;
    std::vector<std::string> understood;
    r.findings = judge_reply(r.reply, call.reply.structured || structured, options.flags, site,
                             sequence, text, &understood);
    if (options.review) r.feedback = options.review(text, r.findings);
    const bool accepted = r.findings.empty() && r.feedback.empty();
    out.rounds.push_back(r);
    if (accepted) {
      out.sequence = std::move(sequence);
      out.sequence_text = std::move(text);
      out.restatement = std::move(understood);
      return out;
    }
    std::string why = joined(r.findings);
    if (!r.feedback.empty())
      why += (why.empty() ? "" : "\n") + std::string("A person says: ") + r.feedback;
    conversation.push_back({"assistant", r.reply});
    conversation.push_back(
        {"user", repair_prompt(options.prompts, why, options.flags, structured)});
  }
  const LlmRound& last = out.rounds.back();
  out.error = "no plan passed after " + std::to_string(out.rounds.size()) + " rounds; the last: " +
              (last.findings.empty() ? "a person asked for: " + last.feedback + "\n"
                                     : "\n" + joined(last.findings));
  return out;
}

}  // namespace tandem::planner::llm
