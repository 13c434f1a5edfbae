#include "rehearsal/scenario_run.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "common/file_io.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/plan_pipeline.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "rehearsal/sweep.hpp"

namespace tandem::rehearsal {
namespace {

std::vector<std::string> errors_of(const std::vector<common::Diagnostic>& d) {
  std::vector<std::string> out;
  for (const common::Diagnostic& x : d) {
    if (x.severity == common::Severity::kError) out.push_back(x.format());
  }
  return out;
}

}  // namespace

PlanOutcome plan_scenario(const Scenario& s, const site::Site& site, const Stage1& stage1,
                          const Stage2& stage2) {
  PlanOutcome out;
  const auto start = std::chrono::steady_clock::now();
  std::optional<planner::ActionSequence> sequence;
  std::string source = "action_sequence.txt";
  if (!s.plan_file.empty()) {
    source = s.plan_file.string();
    const auto text = common::read_text_file(s.plan_file);
    if (!text) {
      out.errors.push_back(source + ": cannot read the file");
      return out;
    }
    planner::ParseResult parsed = planner::parse_action_sequence(*text, source);
    out.errors = errors_of(parsed.diagnostics);
    sequence = std::move(parsed.sequence);
  } else if (stage1) {
    Stage1Plan plan = stage1(s.instruction, site);
    out.errors = std::move(plan.errors);
    out.tokens = plan.tokens;
    out.stage1 = std::move(plan.details);
    out.understood = std::move(plan.understood);
    sequence = std::move(plan.sequence);
  } else {
    planner::OfflinePlan plan = planner::plan_offline(s.instruction, site);
    out.errors = errors_of(plan.diagnostics);
    out.understood = std::move(plan.restatement);
    sequence = std::move(plan.sequence);
  }
  if (!sequence) return out;
  const double planned_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const planner::PipelineResult r = planner::check_compile_verify(*sequence, site, {}, source);
  if (!r.compiled_ok()) {
    out.errors = errors_of(r.check.diagnostics);
    if (r.compiled) {
      for (std::string& e : errors_of(r.compiled->diagnostics)) out.errors.push_back(std::move(e));
    }
    return out;
  }
  out.seconds = planned_s + r.compile_seconds;
  out.planned = true;
  out.sequence_text = planner::print_action_sequence(r.check.explicit_sequence);
  for (const planner::CompiledTree& t : r.compiled->trees) {
    out.trees.emplace_back(t.machine, t.xml);
    out.nodes += t.node_count;
  }
  out.redundant_flags = static_cast<int>(r.verified->redundant_flags.size());
  out.verified = r.verified->ok();
  out.work = r.verified->work;
  out.findings = r.verified->findings;
  for (const planner::Finding& f : r.verified->findings) {
    if (f.error) out.errors.push_back("verifier: " + f.message);
  }
  if (stage2 && out.verified) {
    const auto stage2_start = std::chrono::steady_clock::now();
    Stage2Trees trees = stage2(r.check.explicit_sequence, site);
    out.seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - stage2_start).count();
    out.tokens += trees.tokens;
    out.stage2 = std::move(trees.details);
    if (trees.trees.empty()) {
      out.planned = false;
      out.errors = trees.errors.empty() ? std::vector<std::string>{"stage 2 wrote no trees"}
                                        : std::move(trees.errors);
      return out;
    }
    out.trees = std::move(trees.trees);
    out.nodes = trees.nodes;
  }
  return out;
}

namespace {

void write(const std::filesystem::path& file, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec || !common::write_file_atomically(file, text))
    throw std::runtime_error(file.string() + ": cannot write the file");
}

// The first thing that went wrong, in one line.
std::string reason_of(const ScenarioOutcome& o) {
  if (!o.plan.planned) {
    return "planning failed: " + (o.plan.errors.empty() ? "no plan" : o.plan.errors.front());
  }
  std::string failed;
  for (const CriterionResult& c : o.criteria) {
    if (!c.passed) {
      failed += (failed.empty() ? "" : "; ") + c.name + ": expected " + c.expected + ", measured " +
                c.measured;
    }
  }
  if (!o.plan.verified) {
    return o.plan.errors.front() + (failed.empty() ? "" : "; on the twin: " + failed);
  }
  if (!failed.empty()) return failed;
  for (const SweepRun& r : o.runs) {
    if (!r.success)
      return "varied run with seed " + std::to_string(r.seed) + " (--vary): " + r.reason;
  }
  return "";
}

}  // namespace

RehearsalOptions sweep_run_options(const Scenario& s, const site::Site& site, int k,
                                   bool until_unsafe) {
  RehearsalOptions options;
  options.end_at_first_unsafe =
      until_unsafe && s.criteria.no_collision && s.criteria.no_sync_violation;
  options.seed = s.seed;
  options.time_limit_s = s.time_limit_s;
  options.initial_bed_soil_m3 = s.initial_bed_soil_m3;
  return k > 0 ? vary(site, options, s.seed + static_cast<std::uint64_t>(k)) : options;
}

JudgedRun judge_run(const Scenario& s, int k, const RehearsalOptions& options,
                    RehearsalResult result) {
  JudgedRun out;
  out.options = options;
  out.run.varied = k > 0;
  out.run.seed = options.seed;
  out.result = std::move(result);
  out.criteria = judge(s, out.result);
  out.run.success = true;
  for (const CriterionResult& c : out.criteria) {
    if (c.passed) continue;
    out.run.success = false;
    out.run.reason += (out.run.reason.empty() ? "" : "; ") + c.name + ": expected " + c.expected +
                      ", measured " + c.measured;
  }
  return out;
}

JudgedRun rehearse_judged(const Scenario& s, const site::Site& site,
                          const std::vector<TreeSource>& trees, int k, bool until_unsafe) {
  const RehearsalOptions options = sweep_run_options(s, site, k, until_unsafe);
  return judge_run(s, k, options, rehearse(site, trees, options));
}

ScenarioOutcome run_scenario(const Scenario& s, const site::Site& site,
                             const std::filesystem::path& out_dir, int runs, const Stage1& stage1,
                             const Stage2& stage2) {
  ScenarioOutcome o;
  o.id = s.id;
  o.category = s.category;
  o.instruction = s.instruction;
  o.runs_asked = std::max(1, runs);
  o.plan = plan_scenario(s, site, stage1, stage2);
  if (o.plan.planned) {
    std::vector<TreeSource> trees;
    for (const auto& [machine, xml] : o.plan.trees) trees.push_back({machine + ".xml", xml});
    try {
      for (int k = 0; k < std::max(1, runs); ++k) {
        JudgedRun r = rehearse_judged(s, site, trees, k);
        o.runs.push_back(r.run);
        if (!r.run.varied) {
          o.rehearsal = std::move(r.result);
          o.criteria = std::move(r.criteria);
          o.rehearsed = true;
        } else if (!r.run.success && !out_dir.empty()) {
          nlohmann::json j = r.result.to_json();
          j["variation"] = variation_json(r.options);
          j["scenario"] = {{"id", s.id}, {"reason", r.run.reason}};
          write(out_dir / "runs" / ("seed_" + std::to_string(r.run.seed) + ".json"),
                j.dump(1) + "\n");
        }
      }
    } catch (const std::exception& e) {
      o.plan.errors.push_back(std::string("rehearsal: ") + e.what());
      o.plan.verified = false;
    }
  }
  bool all = o.rehearsed;
  for (const SweepRun& r : o.runs) all = all && r.success;
  o.success = all && o.plan.verified;
  o.reason = o.success ? "" : reason_of(o);
  if (s.expect_failure && !o.success) {
    bool as_expected = o.reason.find(s.expect_failure->reason_contains) != std::string::npos;
    for (const std::string& name : s.expect_failure->failed_criteria) {
      bool failed = false;
      for (const CriterionResult& c : o.criteria) failed = failed || (c.name == name && !c.passed);
      as_expected = as_expected && failed;
    }
    o.failed_as_expected = as_expected;
  }
  if (!out_dir.empty()) {
    if (o.plan.planned) {
      write(out_dir / "action_sequence.txt", o.plan.sequence_text);
      for (const auto& [machine, xml] : o.plan.trees)
        write(out_dir / "bt" / (machine + ".xml"), xml);
    }
    if (o.rehearsed) {
      // The rehearsal's record, with the scenario's verdict and each criterion measured.
      nlohmann::json result = o.rehearsal.to_json();
      result["scenario"] = {{"id", o.id},
                            {"success", o.success},
                            {"reason", o.reason},
                            {"criteria", o.to_json()["criteria"]}};
      write(out_dir / "result.json", result.dump(1) + "\n");
    }
    write(out_dir / "outcome.json", o.to_json().dump(1) + "\n");
  }
  return o;
}

nlohmann::json ScenarioOutcome::to_json() const {
  nlohmann::json criteria_json = nlohmann::json::array();
  for (const CriterionResult& c : criteria) {
    criteria_json.push_back({{"name", c.name},
                             {"expected", c.expected},
                             {"measured", c.measured},
                             {"passed", c.passed}});
  }
  nlohmann::json j = {{"id", id},
                      {"category", category},
                      {"instruction", instruction},
                      {"success", success},
                      {"reason", reason},
                      {"plan",
                       {{"planned", plan.planned},
                        {"verified", plan.verified},
                        {"errors", plan.errors},
                        {"nodes", plan.nodes},
                        {"redundant_flags", plan.redundant_flags},
                        {"tokens", plan.tokens},
                        {"seconds", plan.seconds},
                        {"stage1", plan.stage1},
                        {"stage2", plan.stage2},
                        {"understood", plan.understood}}},
                      {"criteria", criteria_json},
                      {"rehearsed", rehearsed}};
  if (category == "broken") j["failed_as_expected"] = failed_as_expected;
  nlohmann::json runs_json = nlohmann::json::array();
  int passed = 0;
  for (const SweepRun& r : runs) {
    passed += r.success && plan.verified;
    runs_json.push_back(
        {{"seed", r.seed}, {"varied", r.varied}, {"success", r.success}, {"reason", r.reason}});
  }
  j["runs"] = runs_json;
  // A plan that does not verify fails every run it would have had.
  j["run_count"] = runs_asked;
  j["run_successes"] = passed;
  if (rehearsed) {
    j["sim_time_s"] = rehearsal.sim_time_s;
    j["wall_time_s"] = rehearsal.wall_s;
    j["real_time_factor"] = rehearsal.real_time_factor();
    j["outcome"] = rehearsal.outcome;
  }
  return j;
}

}  // namespace tandem::rehearsal
