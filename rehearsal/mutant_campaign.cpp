#include "rehearsal/mutant_campaign.hpp"

#include <map>

#include "planner/plan_pipeline.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/verify/mutants.hpp"
#include "planner/verify/normalize.hpp"

namespace tandem::rehearsal {
namespace {

std::string first_error(const std::vector<common::Diagnostic>& d) {
  for (const common::Diagnostic& x : d) {
    if (x.severity == common::Severity::kError) return x.format();
  }
  return "";
}

// `verify`: the plan's work is what a mutant of it must do (a mutant is the same task
// synchronized differently; other work is a wrong plan). `work` receives what the
// verifier found it does.
MutantOutcome try_mutant(const Scenario& s, const site::Site& site, const planner::Mutant& m,
                         int runs, const planner::VerifyOptions& verify,
                         std::optional<planner::WorkSummary>* work = nullptr) {
  MutantOutcome out;
  out.scenario = s.id;
  out.description = m.description;
  const planner::PipelineResult r =
      planner::check_compile_verify(m.sequence, site, {}, "mutant", true, verify);
  if (work != nullptr && r.verified) *work = r.verified->work;
  out.refusal = first_error(r.check.diagnostics);
  if (out.refusal.empty() && r.compiled) out.refusal = first_error(r.compiled->diagnostics);
  if (!r.compiled_ok()) return out;
  out.compiled = true;
  out.refusal = first_error(r.model_diagnostics);
  out.verified = out.refusal.empty() && r.verified && r.verified->ok();
  if (r.verified) {
    for (const planner::Finding& f : r.verified->findings) {
      if (!f.error || !out.refusal.empty()) continue;
      out.refusal = std::string(planner::to_string(f.kind)) + ": " + f.message;
      out.counter_example = f.counter_example;
    }
  }
  std::vector<TreeSource> trees;
  for (const planner::CompiledTree& t : r.compiled->trees)
    trees.push_back({t.machine + ".xml", t.xml});
  out.fine = true;
  for (int k = 0; k < runs; ++k) {
    JudgedRun j;
    try {
      j = rehearse_judged(s, site, trees, k);
    } catch (const std::exception& e) {
      j.run = {s.seed + static_cast<std::uint64_t>(k), k > 0, false, e.what()};
    }
    ++out.runs;
    out.run_successes += j.run.success;
    if (!j.run.success) {
      // One failing run decides the cell; the rest of the sweep would only cost time.
      out.fine = false;
      out.unsafe = j.run.reason;
      out.failing_seed = j.run.seed;
      out.failing_varied = j.run.varied;
      break;
    }
  }
  return out;
}

}  // namespace

std::vector<MutantOutcome> run_mutants(const Scenario& s, const site::Site& site, int runs,
                                       int limit) {
  std::vector<MutantOutcome> out;
  const PlanOutcome plan = plan_scenario(s, site);
  if (!plan.planned) return out;
  const planner::ParseResult parsed =
      planner::parse_action_sequence(plan.sequence_text, "action_sequence.txt");
  if (!parsed.sequence) return out;
  planner::VerifyOptions verify;
  out.push_back(try_mutant(s, site, {"the plan as written", *parsed.sequence}, runs, {},
                           &verify.expected_work));
  out.back().role = "plan";
  const planner::NormalizeResult normalized = planner::normalize_sequence(*parsed.sequence, site);
  if (normalized.ok && !normalized.removed.empty()) {
    std::string drops;
    for (const std::string& f : normalized.removed) drops += (drops.empty() ? "" : ", ") + f;
    out.push_back(try_mutant(s, site, {"normalized (drops " + drops + ")", normalized.sequence},
                             runs, verify));
    out.back().role = "normalized";
  }
  const std::vector<planner::Mutant> mutants = planner::mutants_of(*parsed.sequence);
  for (std::size_t i = 0; i < mutants.size(); ++i) {
    if (limit > 0 && static_cast<int>(i) >= limit) break;
    out.push_back(try_mutant(s, site, mutants[i], runs, verify));
  }
  return out;
}

nlohmann::json MutantOutcome::to_json() const {
  return {{"scenario", scenario},
          {"role", role},
          {"mutant", description},
          {"compiled", compiled},
          {"verified", verified},
          {"refusal", refusal},
          {"counter_example", counter_example},
          {"runs", runs},
          {"run_successes", run_successes},
          {"fine", fine},
          {"unsafe", unsafe},
          {"failing_seed", failing_seed},
          {"failing_varied", failing_varied}};
}

MutantOutcome mutant_from_json(const nlohmann::json& j) {
  MutantOutcome m;
  m.scenario = j.value("scenario", "");
  m.description = j.value("mutant", "");
  m.role = j.value("role", "mutant");
  m.compiled = j.value("compiled", false);
  m.verified = j.value("verified", false);
  m.refusal = j.value("refusal", "");
  m.counter_example = j.value("counter_example", std::vector<std::string>{});
  m.runs = j.value("runs", 0);
  m.run_successes = j.value("run_successes", 0);
  m.fine = j.value("fine", false);
  m.unsafe = j.value("unsafe", "");
  m.failing_seed = j.value("failing_seed", std::uint64_t{0});
  m.failing_varied = j.value("failing_varied", false);
  return m;
}

CampaignTable tabulate(const std::vector<MutantOutcome>& outcomes) {
  CampaignTable t;
  std::map<std::string, const MutantOutcome*> plans;
  for (const MutantOutcome& m : outcomes) {
    if (m.role == "plan") plans[m.scenario] = &m;
  }
  for (const MutantOutcome& m : outcomes) {
    if (m.role == "normalized" && plans.count(m.scenario)) {
      const MutantOutcome& plan = *plans[m.scenario];
      ++t.normalize_compared;
      if (m.run_successes < plan.run_successes || (plan.verified && !m.verified)) {
        t.normalize_worse.push_back(
            m.scenario + ": " + m.description + " met the criteria in " +
            std::to_string(m.run_successes) + " of " + std::to_string(m.runs) +
            " runs, the plan in " + std::to_string(plan.run_successes) + " of " +
            std::to_string(plan.runs) + (m.verified ? "" : "; it does not verify: " + m.refusal));
      }
    }
    t.rehearsals += m.runs;
    if (!m.compiled) {
      ++t.not_compiled;
    } else if (m.verified && m.fine) {
      ++t.verified_fine;
    } else if (m.verified) {
      ++t.verified_unsafe;
      t.verified_but_unsafe.push_back(m);
    } else if (!m.fine) {
      ++t.refused_unsafe;
    } else {
      ++t.refused_fine;
      t.refused_but_fine.push_back(m);
    }
  }
  return t;
}

std::string CampaignTable::to_markdown() const {
  const int mutants = verified_fine + verified_unsafe + refused_unsafe + refused_fine;
  std::string md = "| | fine on the twin | unsafe on the twin |\n|---|---|---|\n";
  md += "| verified | " + std::to_string(verified_fine) + " | " + std::to_string(verified_unsafe) +
        " |\n";
  md += "| refused | " + std::to_string(refused_fine) + " | " + std::to_string(refused_unsafe) +
        " |\n";
  md += "\n" + std::to_string(mutants) +
        " plans (each scenario's own, its normalized form, its mutants) rehearsed in " +
        std::to_string(rehearsals) + " runs; " + std::to_string(not_compiled) +
        " more refused before any tree was compiled.\n";
  md += "\nNormalized plans rehearsed worse than their input (must be none; " +
        std::to_string(normalize_compared) + " compared):\n\n";
  if (normalize_worse.empty()) md += "- none\n";
  for (const std::string& w : normalize_worse) md += "- " + w + "\n";
  md += "\nVerified but unsafe on the twin (must be none):\n\n";
  if (verified_but_unsafe.empty()) md += "- none\n";
  for (const MutantOutcome& m : verified_but_unsafe) {
    md += "- " + m.scenario + ", " + m.description + ": " + m.unsafe + " (seed " +
          std::to_string(m.failing_seed) + (m.failing_varied ? " --vary" : "") + ")\n";
  }
  md += "\nRefused but fine on the twin (what conservatism costs):\n\n";
  if (refused_but_fine.empty()) md += "- none\n";
  for (const MutantOutcome& m : refused_but_fine)
    md += "- " + m.scenario + ", " + m.description + ": " + m.refusal + "\n";
  return md;
}

nlohmann::json CampaignTable::to_json() const {
  nlohmann::json bad = nlohmann::json::array(), costly = nlohmann::json::array();
  for (const MutantOutcome& m : verified_but_unsafe) bad.push_back(m.to_json());
  for (const MutantOutcome& m : refused_but_fine) costly.push_back(m.to_json());
  return {{"verified_fine", verified_fine},
          {"verified_unsafe", verified_unsafe},
          {"refused_unsafe", refused_unsafe},
          {"refused_fine", refused_fine},
          {"not_compiled", not_compiled},
          {"rehearsals", rehearsals},
          {"verified_but_unsafe", bad},
          {"refused_but_fine", costly},
          {"normalize_compared", normalize_compared},
          {"normalize_worse", normalize_worse}};
}

}  // namespace tandem::rehearsal
