#include "apps/stage1.hpp"

#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/diagnostics_output.hpp"
#include "apps/model_connection.hpp"
#include "common/file_io.hpp"
#include "planner/llm/llm_planner.hpp"
#include "planner/offline/offline_planner.hpp"

namespace tandem::apps {
namespace {

namespace llm = planner::llm;
using nlohmann::json;

Stage1Result run_llm(const std::string& instruction, const site::Site& site, const Stage1Options& o,
                     const std::string& api, std::ostream& out) {
  Stage1Result result;
  llm::LlmOptions options;
  options.flags = o.flags == "derive" ? llm::FlagMode::kDerive : llm::FlagMode::kLlm;
  options.repair_rounds = o.repair;
  try {
    if (!o.prompts.empty()) options.prompts = llm::prompts_with_overrides(o.prompts);
  } catch (const std::runtime_error& e) {
    result.usage_error = e.what();
    return result;
  }
  std::vector<std::string> scripted;
  if (!o.feedback.empty()) {
    const std::optional<std::string> text = common::read_text_file(o.feedback);
    if (!text) {
      result.usage_error = o.feedback + ": cannot read the feedback file";
      return result;
    }
    std::istringstream lines(*text);
    for (std::string line; std::getline(lines, line);) scripted.push_back(line);
  }
  std::size_t next_feedback = 0;
  if (o.hitl || !o.feedback.empty()) {
    options.review = [&](const std::string& plan, const std::vector<std::string>& findings) {
      out << "\n--- round " << next_feedback + 1 << ": the plan as read ---\n" << plan;
      for (const std::string& f : findings) out << "finding: " << f << "\n";
      std::string answer;
      if (!o.feedback.empty()) {
        answer = next_feedback < scripted.size() ? scripted[next_feedback] : "";
        out << "feedback (from " << o.feedback << "): " << (answer.empty() ? "(accept)" : answer)
            << "\n";
      } else {
        answer = ask_person(out);
      }
      ++next_feedback;
      return answer;
    };
  }
  std::unique_ptr<ModelConnection> connection;
  try {
    connection = std::make_unique<ModelConnection>(
        o, api, o.structured ? std::optional(llm::schema_for(options.flags)) : std::nullopt);
  } catch (const std::runtime_error& e) {
    result.usage_error = e.what();
    return result;
  }
  llm::LlmPlan plan;
  if (!ask_cancellably(out, result.error, [&] {
        plan = llm::plan_with_llm(instruction, site, connection->client(), options);
      })) {
    result.cancelled = true;
    return result;
  }
  print_rounds(out, plan);
  result.error = plan.error;
  result.sequence = plan.sequence;
  result.restatement = plan.restatement;
  result.tokens = plan.prompt_tokens + plan.completion_tokens;
  result.llm_seconds = plan.seconds;
  result.llm = conversation_json(*connection, plan, plan.system_prompt);
  result.llm.update({{"flags", o.flags}, {"repair", o.repair}});
  return result;
}

}  // namespace

void add_stage1_options(CLI::App& cmd, Stage1Options& o) {
  cmd.add_option("--planner", o.planner,
                 "Stage 1: offline (built in), openai (any OpenAI-compatible server), "
                 "anthropic, or auto (offline, then the model when it refuses)")
      ->check(CLI::IsMember({"offline", "openai", "anthropic", "auto"}))
      ->capture_default_str();
  cmd.add_option("--llm", o.llm, "The model's API under --planner auto")
      ->check(CLI::IsMember({"openai", "anthropic"}))
      ->capture_default_str();
  cmd.add_option("--base-url", o.base_url,
                 "API base URL up to the version (default the API's own; a local server: "
                 "http://127.0.0.1:8080/v1)");
  cmd.add_option("--model", o.model, "Model name");
  cmd.add_option("--temperature", o.temperature)->capture_default_str();
  cmd.add_option("--max-tokens", o.max_tokens)->check(CLI::PositiveNumber)->capture_default_str();
  cmd.add_option("--timeout", o.timeout_s, "Seconds a request may take")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--repair", o.repair, "Rounds of feedback to the model after the first")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  cmd.add_option("--flags", o.flags,
                 "llm: the model writes the flags; derive: it writes the work, tandem the flags")
      ->check(CLI::IsMember({"llm", "derive"}))
      ->capture_default_str();
  cmd.add_flag("!--no-structured", o.structured,
               "Ask for plain text instead of JSON in a schema (servers without structured "
               "output)");
  cmd.add_option("--prompts", o.prompts, "Directory of prompt files overriding the built-in ones")
      ->check(CLI::ExistingDirectory);
  cmd.add_option("--record", o.record, "Write every request's reply to this cassette directory");
  cmd.add_option("--replay", o.replay, "Answer from this cassette directory, with no network")
      ->check(CLI::ExistingDirectory);
  cmd.add_flag("--hitl", o.hitl, "Show each round's plan and findings and ask for feedback");
  cmd.add_option("--feedback", o.feedback, "A file of feedback, one line per round (empty: accept)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--bt-stage", o.bt_stage,
                 "Stage 2: compiler (deterministic), or llm (the model writes the trees, as in "
                 "the paper; taken only when they load, verify and do the plan's work)")
      ->check(CLI::IsMember({"compiler", "llm"}))
      ->capture_default_str();
}

std::vector<std::string> stage1_args(const Stage1Options& o) {
  std::vector<std::string> a = {"--planner",     o.planner,
                                "--llm",         o.llm,
                                "--temperature", std::to_string(o.temperature),
                                "--max-tokens",  std::to_string(o.max_tokens),
                                "--timeout",     std::to_string(o.timeout_s),
                                "--repair",      std::to_string(o.repair),
                                "--flags",       o.flags,
                                "--bt-stage",    o.bt_stage};
  const auto add = [&](const char* name, const std::string& value) {
    if (!value.empty()) {
      a.push_back(name);
      a.push_back(value);
    }
  };
  add("--base-url", o.base_url);
  add("--model", o.model);
  add("--prompts", o.prompts);
  add("--record", o.record);
  add("--replay", o.replay);
  add("--feedback", o.feedback);
  if (!o.structured) a.push_back("--no-structured");
  return a;
}

Stage1Result run_stage1(const std::string& instruction, const site::Site& site,
                        const Stage1Options& o, std::ostream& out) {
  if (!o.record.empty() && !o.replay.empty()) {
    Stage1Result r;
    r.usage_error = "--record and --replay exclude each other";
    return r;
  }
  const bool offline_first = o.planner == "offline" || o.planner == "auto";
  if (offline_first) {
    planner::OfflinePlan plan = planner::plan_offline(instruction, site);
    print_diagnostics(out, plan.diagnostics);
    if (plan.sequence || o.planner == "offline") {
      Stage1Result r;
      r.sequence = std::move(plan.sequence);
      r.planner = "offline";
      r.restatement = std::move(plan.restatement);
      for (const common::Diagnostic& d : plan.diagnostics) {
        if (!r.sequence && r.error.empty() && d.severity == common::Severity::kError)
          r.error = d.format();
      }
      return r;
    }
    out << "the offline planner refused; asking the model (" << o.llm << ")\n";
  }
  const std::string api = o.planner == "auto" ? o.llm : o.planner;
  if (o.model.empty()) {
    Stage1Result r;
    r.usage_error = "--planner " + o.planner + " needs --model";
    return r;
  }
  Stage1Result r = run_llm(instruction, site, o, api, out);
  r.planner = api;
  return r;
}

rehearsal::Stage1 scenario_stage1(const Stage1Options& options) {
  if (options.planner == "offline") return {};
  return [options](const std::string& instruction, const site::Site& site) {
    Stage1Result r = run_stage1(instruction, site, options, std::cout);
    rehearsal::Stage1Plan plan;
    plan.sequence = std::move(r.sequence);
    plan.tokens = r.tokens;
    plan.details = std::move(r.llm);
    plan.understood = std::move(r.restatement);
    if (!r.usage_error.empty()) plan.errors.push_back(r.usage_error);
    if (!r.error.empty()) plan.errors.push_back(r.error);
    if (!plan.sequence && plan.errors.empty()) plan.errors.push_back("stage 1 wrote no plan");
    return plan;
  };
}

}  // namespace tandem::apps
