#include "rehearsal/mutant_campaign.hpp"

#include <algorithm>
#include <map>
#include <optional>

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

// What rehearsing a set of trees found, kept for a later plan with the same trees.
struct Rehearsed {
  std::string description;
  int runs = 0, run_successes = 0;
  bool fine = false;
  std::string unsafe;
  std::uint64_t failing_seed = 0;
  bool failing_varied = false;
};
using RehearsalMemo = std::map<std::string, Rehearsed>;

// `verify`: the plan's work is what a mutant of it must do (a mutant is the same task
// synchronized differently; other work is a wrong plan). `work` receives what the
// verifier found it does. `runs` 0: verified only.
MutantOutcome try_mutant(const Scenario& s, const site::Site& site, const planner::Mutant& m,
                         int runs, const planner::VerifyOptions& verify, RehearsalMemo& memo,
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
  if (runs < 1) return out;
  std::vector<TreeSource> trees;
  std::string key;
  for (const planner::CompiledTree& t : r.compiled->trees) {
    trees.push_back({t.machine + ".xml", t.xml});
    key += t.machine + '\0' + t.xml + '\0';
  }
  Rehearsed& seen = memo[key];
  if (seen.runs > 0) {
    out.same_trees_as = seen.description;
  } else {
    seen.description = m.description;
    seen.fine = true;
    for (int k = 0; k < runs; ++k) {
      JudgedRun j;
      try {
        j = rehearse_judged(s, site, trees, k, true);
      } catch (const std::exception& e) {
        j.run = {s.seed + static_cast<std::uint64_t>(k), k > 0, false, e.what()};
      }
      ++seen.runs;
      seen.run_successes += j.run.success;
      if (!j.run.success) {
        // One failing run decides the cell; the rest of the sweep would only cost time.
        seen.fine = false;
        seen.unsafe = j.run.reason;
        seen.failing_seed = j.run.seed;
        seen.failing_varied = j.run.varied;
        break;
      }
    }
  }
  out.runs = seen.runs;
  out.run_successes = seen.run_successes;
  out.fine = seen.fine;
  out.unsafe = seen.unsafe;
  out.failing_seed = seen.failing_seed;
  out.failing_varied = seen.failing_varied;
  return out;
}

struct PlanAndMutants {
  std::optional<planner::ActionSequence> plan;
  std::vector<planner::Mutant> mutants;
};

PlanAndMutants plan_and_mutants(const Scenario& s, const site::Site& site) {
  PlanAndMutants out;
  const PlanOutcome plan = plan_scenario(s, site);
  if (!plan.planned) return out;
  planner::ParseResult parsed =
      planner::parse_action_sequence(plan.sequence_text, "action_sequence.txt");
  if (!parsed.sequence) return out;
  out.mutants = planner::mutants_of(*parsed.sequence);
  out.plan = std::move(*parsed.sequence);
  return out;
}

}  // namespace

int count_mutants(const Scenario& s, const site::Site& site) {
  return static_cast<int>(plan_and_mutants(s, site).mutants.size());
}

std::vector<MutantOutcome> run_mutants(const Scenario& s, const site::Site& site, int runs,
                                       MutantSlice slice) {
  std::vector<MutantOutcome> out;
  const PlanAndMutants p = plan_and_mutants(s, site);
  if (!p.plan) return out;
  RehearsalMemo memo;
  const bool first = slice.first <= 0;
  planner::VerifyOptions verify;
  MutantOutcome plan = try_mutant(s, site, {"the plan as written", *p.plan}, first ? runs : 0, {},
                                  memo, &verify.expected_work);
  plan.role = "plan";
  if (first) out.push_back(std::move(plan));
  const planner::NormalizeResult normalized = planner::normalize_sequence(*p.plan, site);
  if (first && normalized.ok && !normalized.removed.empty()) {
    std::string drops;
    for (const std::string& f : normalized.removed) drops += (drops.empty() ? "" : ", ") + f;
    out.push_back(try_mutant(s, site, {"normalized (drops " + drops + ")", normalized.sequence},
                             runs, verify, memo));
    out.back().role = "normalized";
  }
  const std::size_t from = static_cast<std::size_t>(std::max(0, slice.first));
  const std::size_t to =
      slice.count > 0 ? std::min(p.mutants.size(), from + static_cast<std::size_t>(slice.count))
                      : p.mutants.size();
  for (std::size_t i = from; i < to; ++i)
    out.push_back(try_mutant(s, site, p.mutants[i], runs, verify, memo));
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
          {"failing_varied", failing_varied},
          {"same_trees_as", same_trees_as}};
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
  m.same_trees_as = j.value("same_trees_as", "");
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
    if (m.same_trees_as.empty()) {
      t.rehearsals += m.runs;
    } else {
      ++t.shared;
    }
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
        std::to_string(rehearsals) + " runs (" + std::to_string(shared) +
        " had an earlier plan's trees and shared its runs); " + std::to_string(not_compiled) +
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
          {"shared", shared},
          {"verified_but_unsafe", bad},
          {"refused_but_fine", costly},
          {"normalize_compared", normalize_compared},
          {"normalize_worse", normalize_worse}};
}

}  // namespace tandem::rehearsal
