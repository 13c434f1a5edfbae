#include "planner/llm/repair_loop.hpp"

namespace tandem::planner::llm {
namespace {

std::string joined(const std::vector<std::string>& findings) {
  std::string out;
  for (const std::string& f : findings) out += "- " + f + "\n";
  return out;
}

}  // namespace

Rounds run_rounds(ChatClient& client, const std::string& system, const std::string& user,
                  int repair_rounds, const RoundHooks& hooks, const std::string& what) {
  Rounds out;
  const bool structured = client.settings().schema.has_value();
  std::vector<ChatMessage> conversation = {{"user", user}};
  for (int round = 0; round <= repair_rounds; ++round) {
    LlmRound r;
    ChatCall call;
    try {
      call = client.complete(system, conversation);
    } catch (const ChatError& e) {
      out.error = "round " + std::to_string(round + 1) + ": " + e.what();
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
    r.findings = hooks.judge(r.reply, call.reply.structured || structured);
    if (hooks.review) r.feedback = hooks.review(r.reply, r.findings);
    const bool accepted = r.findings.empty() && r.feedback.empty();
    out.rounds.push_back(r);
    if (accepted) {
      out.passed = true;
      return out;
    }
    std::string why = joined(r.findings);
    if (!r.feedback.empty())
      why += (why.empty() ? "" : "\n") + std::string("A person says: ") + r.feedback;
    conversation.push_back({"assistant", r.reply});
    conversation.push_back({"user", hooks.repair(why)});
  }
  const LlmRound& last = out.rounds.back();
  out.error = "no " + what + " passed after " + std::to_string(out.rounds.size()) +
              " rounds; the last: " +
              (last.findings.empty() ? "a person asked for: " + last.feedback + "\n"
                                     : "\n" + joined(last.findings));
  return out;
}

}  // namespace tandem::planner::llm
