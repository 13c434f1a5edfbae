#include "rehearsal/mutant_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "planner/plan_pipeline.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/verify/mutants.hpp"
#include "planner/verify/normalize.hpp"
#include "rehearsal/branched_runs.hpp"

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
  std::size_t steps = 0, steps_from_plan = 0;
};
using RehearsalMemo = std::map<std::string, Rehearsed>;

// A plan or mutant verified, with the trees compiled for it (none when it did not
// compile): what its runs need.
struct Candidate {
  MutantOutcome outcome;
  std::vector<TreeSource> trees;
  std::string key;  ///< the trees, byte for byte: equal keys share their runs
};

// `verify`: the plan's work is what a mutant of it must do (a mutant is the same task
// synchronized differently; other work is a wrong plan). `work` receives what the
// verifier found it does.
Candidate assess(const Scenario& s, const site::Site& site, const planner::Mutant& m,
                 const planner::VerifyOptions& verify,
                 std::optional<planner::WorkSummary>* work = nullptr) {
  Candidate c;
  MutantOutcome& out = c.outcome;
  out.scenario = s.id;
  out.description = m.description;
  const planner::PipelineResult r =
      planner::check_compile_verify(m.sequence, site, {}, "mutant", true, verify);
  if (work != nullptr && r.verified) *work = r.verified->work;
  out.refusal = first_error(r.check.diagnostics);
  if (out.refusal.empty() && r.compiled) out.refusal = first_error(r.compiled->diagnostics);
  if (!r.compiled_ok()) return c;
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
  for (const planner::CompiledTree& t : r.compiled->trees) {
    c.trees.push_back({t.machine + ".xml", t.xml});
    c.key += t.machine + '\0' + t.xml + '\0';
  }
  return c;
}

void add_run(Rehearsed& r, const SweepRun& run, std::size_t steps = 0, std::size_t from_plan = 0) {
  ++r.runs;
  r.steps += steps;
  r.steps_from_plan += from_plan;
  r.run_successes += run.success;
  if (run.success) return;
  // One failing run decides the cell; the rest of the sweep would only cost time.
  r.fine = false;
  r.unsafe = run.reason;
  r.failing_seed = run.seed;
  r.failing_varied = run.varied;
}

// Up to `runs` runs of every distinct set of trees among `candidates`, each set's sweep
// stopping at its first failing run. Each round is one run of the plan's trees that the
// others branch from (branched_runs.hpp); without plan trees, each runs alone.
RehearsalMemo rehearse_candidates(const Scenario& s, const site::Site& site,
                                  const std::vector<TreeSource>& plan_trees,
                                  const std::vector<Candidate>& candidates, int runs) {
  RehearsalMemo memo;
  std::vector<const Candidate*> distinct;
  for (const Candidate& c : candidates) {
    if (c.trees.empty()) continue;
    Rehearsed& r = memo[c.key];
    if (!r.description.empty()) continue;
    r.description = c.outcome.description;
    r.fine = true;
    distinct.push_back(&c);
  }
  const std::string plan_key = [&] {
    for (const Candidate& c : candidates) {
      if (c.outcome.role == "plan") return c.key;
    }
    return std::string();
  }();
  for (int k = 0; k < runs; ++k) {
    std::vector<const Candidate*> due;
    for (const Candidate* c : distinct) {
      if (memo[c->key].fine) due.push_back(c);
    }
    if (due.empty()) break;
    std::vector<std::vector<TreeSource>> variants;
    for (const Candidate* c : due) {
      if (c->key != plan_key) variants.push_back(c->trees);
    }
    std::optional<BranchedRuns> branched;
    if (!plan_trees.empty()) {
      try {
        branched = rehearse_branched(s, site, plan_trees, variants, k, true);
      } catch (const std::exception&) {
        // The plan's own run failed to start: nothing to branch from.
      }
    }
    std::size_t v = 0;
    for (const Candidate* c : due) {
      Rehearsed& r = memo[c->key];
      if (c->key == plan_key && branched) {
        add_run(r, branched->plan.run, branched->plan.result.tick_steps);
      } else if (branched) {
        add_run(r, branched->variants[v], branched->steps[v], branched->shared_steps[v]);
        ++v;
      } else {
        if (c->key != plan_key) ++v;
        SweepRun run;
        std::size_t steps = 0;
        try {
          const JudgedRun judged = rehearse_judged(s, site, c->trees, k, true);
          run = judged.run;
          steps = judged.result.tick_steps;
        } catch (const std::exception& e) {
          run = {s.seed + static_cast<std::uint64_t>(k), k > 0, false, e.what()};
        }
        add_run(r, run, steps);
      }
    }
  }
  return memo;
}

void take_runs(MutantOutcome& out, const Candidate& c, const RehearsalMemo& memo) {
  const auto it = memo.find(c.key);
  if (c.trees.empty() || it == memo.end()) return;
  const Rehearsed& seen = it->second;
  if (seen.description != c.outcome.description) out.same_trees_as = seen.description;
  out.runs = seen.runs;
  out.run_successes = seen.run_successes;
  out.fine = seen.fine;
  out.unsafe = seen.unsafe;
  out.failing_seed = seen.failing_seed;
  out.failing_varied = seen.failing_varied;
  out.steps = seen.steps;
  out.steps_from_plan = seen.steps_from_plan;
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
  const bool first = slice.first <= 0;
  planner::VerifyOptions verify;
  std::vector<Candidate> candidates;
  Candidate plan = assess(s, site, {"the plan as written", *p.plan}, {}, &verify.expected_work);
  plan.outcome.role = "plan";
  const std::vector<TreeSource> plan_trees = plan.trees;
  if (first) candidates.push_back(std::move(plan));
  const planner::NormalizeResult normalized = planner::normalize_sequence(*p.plan, site);
  if (first && normalized.ok && !normalized.removed.empty()) {
    std::string drops;
    for (const std::string& f : normalized.removed) drops += (drops.empty() ? "" : ", ") + f;
    candidates.push_back(
        assess(s, site, {"normalized (drops " + drops + ")", normalized.sequence}, verify));
    candidates.back().outcome.role = "normalized";
  }
  const std::size_t from = static_cast<std::size_t>(std::max(0, slice.first));
  const std::size_t to =
      slice.count > 0 ? std::min(p.mutants.size(), from + static_cast<std::size_t>(slice.count))
                      : p.mutants.size();
  for (std::size_t i = from; i < to; ++i)
    candidates.push_back(assess(s, site, p.mutants[i], verify));
  const RehearsalMemo memo = rehearse_candidates(s, site, plan_trees, candidates, runs);
  for (Candidate& c : candidates) {
    take_runs(c.outcome, c, memo);
    out.push_back(std::move(c.outcome));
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
          {"failing_varied", failing_varied},
          {"same_trees_as", same_trees_as},
          {"steps", steps},
          {"steps_from_plan", steps_from_plan}};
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
  m.steps = j.value("steps", std::size_t{0});
  m.steps_from_plan = j.value("steps_from_plan", std::size_t{0});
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
      t.steps += m.steps;
      t.steps_from_plan += m.steps_from_plan;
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
  if (steps > 0) {
    md += "\nOf the runs' " + std::to_string(steps) + " steps that ticked trees, " +
          std::to_string(steps_from_plan) + " (" +
          std::to_string(static_cast<int>(std::lround(100.0 * steps_from_plan / steps))) +
          "%) were taken from the plan's run with the same options, up to where a mutant's "
          "trees first did otherwise, instead of run again.\n";
  }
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
          {"steps", steps},
          {"steps_from_plan", steps_from_plan},
          {"verified_but_unsafe", bad},
          {"refused_but_fine", costly},
          {"normalize_compared", normalize_compared},
          {"normalize_worse", normalize_worse}};
}

}  // namespace tandem::rehearsal
