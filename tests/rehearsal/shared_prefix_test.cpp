// Runs that share their beginning (rehearsal/shared_prefix.hpp, branched_runs.hpp): a
// run that goes on with other trees from a recorded run's step, anywhere up to where
// those trees first differ, is the other trees' own run, to the bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/plan_pipeline.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/verify/mutants.hpp"
#include "rehearsal/branched_runs.hpp"
#include "rehearsal/rehearsal.hpp"
#include "rehearsal/scenario.hpp"
#include "rehearsal/scenario_run.hpp"
#include "rehearsal/shared_prefix.hpp"
#include "rehearsal/tree_tape.hpp"

namespace tandem::rehearsal {
namespace {

struct Fixture {
  Scenario scenario;
  site::Site site;
  std::vector<TreeSource> plan;
  std::vector<std::string> descriptions;
  std::vector<std::vector<TreeSource>> mutants;  ///< those that compile
};

std::vector<TreeSource> trees_of(const planner::ActionSequence& sequence, const site::Site& site) {
  const planner::PipelineResult r = planner::check_compile_verify(sequence, site, {}, "plan");
  std::vector<TreeSource> trees;
  if (!r.compiled_ok()) return trees;
  for (const planner::CompiledTree& t : r.compiled->trees)
    trees.push_back({t.machine + ".xml", t.xml});
  return trees;
}

Fixture scenario_six() {
  ScenarioLoadResult loaded =
      load_scenario_file("scenarios/coordinated/06_load_and_transport.json");
  if (!loaded.scenario || !loaded.site) throw std::runtime_error("scenario 6 does not load");
  Fixture f{*loaded.scenario, *loaded.site, {}, {}, {}};
  const PlanOutcome plan = plan_scenario(f.scenario, f.site);
  planner::ParseResult parsed = planner::parse_action_sequence(plan.sequence_text, "plan");
  if (!parsed.sequence) throw std::runtime_error("scenario 6's plan does not parse");
  f.plan = trees_of(*parsed.sequence, f.site);
  for (const planner::Mutant& m : planner::mutants_of(*parsed.sequence)) {
    std::vector<TreeSource> trees = trees_of(m.sequence, f.site);
    if (trees.empty()) continue;
    f.descriptions.push_back(m.description);
    f.mutants.push_back(std::move(trees));
  }
  return f;
}

// A result as JSON without what the wall clock decides.
nlohmann::json comparable(const RehearsalResult& r) {
  nlohmann::json j = r.to_json();
  j.erase("wall_time_s");
  j.erase("real_time_factor");
  return j;
}

// Branching at any step up to where the mutant's trees first differ gives the mutant's
// own run: every field of the result but the wall time. In one process, no fork.
TEST(SharedPrefix, BranchingUpToTheFirstDifferenceIsTheOtherTreesOwnRun) {
  const Fixture f = scenario_six();
  ASSERT_GE(f.mutants.size(), 10u);
  const RehearsalOptions nominal = sweep_run_options(f.scenario, f.site, 0, false);
  RehearsalOptions recording = nominal;
  TreeTape tape;
  recording.record_tape = &tape;
  const RehearsalResult plan = rehearse(f.site, f.plan, recording);
  ASSERT_GT(tape.steps.size(), 100u);
  EXPECT_EQ(comparable(plan), comparable(rehearse(f.site, f.plan, nominal)))
      << "recording a run changes it";
  EXPECT_EQ(first_difference(tape, f.site, f.plan, nominal), tape.steps.size());

  int late = 0;
  for (std::size_t i = 0; i < f.mutants.size(); i += 5) {
    const std::size_t at = first_difference(tape, f.site, f.mutants[i], nominal);
    late += at > 100;
    const RehearsalResult own = rehearse(f.site, f.mutants[i], nominal);
    for (const std::size_t step : {at / 2, std::min(at, tape.steps.size() - 1)}) {
      RehearsalOptions branching = nominal;
      branching.branch_tape = &tape;
      branching.branch = [&, step](std::size_t s) -> const std::vector<TreeSource>* {
        return s == step ? &f.mutants[i] : nullptr;
      };
      EXPECT_EQ(comparable(rehearse(f.site, f.plan, branching)), comparable(own))
          << f.descriptions[i] << ", branched at step " << step << " (first difference " << at
          << ")";
    }
  }
  EXPECT_GT(late, 1) << "hardly any mutant shares a prefix with the plan's run";
}

// Branching after the trees differ is refused: the run cannot be theirs.
TEST(SharedPrefix, BranchingPastTheFirstDifferenceIsRefused) {
  const Fixture f = scenario_six();
  const RehearsalOptions nominal = sweep_run_options(f.scenario, f.site, 0, false);
  RehearsalOptions recording = nominal;
  TreeTape tape;
  recording.record_tape = &tape;
  (void)rehearse(f.site, f.plan, recording);
  const auto m = std::find_if(f.mutants.begin(), f.mutants.end(), [&](const auto& trees) {
    return first_difference(tape, f.site, trees, nominal) + 10 < tape.steps.size();
  });
  ASSERT_NE(m, f.mutants.end());
  const std::size_t at = first_difference(tape, f.site, *m, nominal);
  RehearsalOptions branching = nominal;
  branching.branch_tape = &tape;
  branching.branch = [&](std::size_t s) -> const std::vector<TreeSource>* {
    return s == at + 1 ? &*m : nullptr;
  };
  EXPECT_THROW((void)rehearse(f.site, f.plan, branching), std::logic_error);
}

// A repeat that goes otherwise than its record (other options) is caught, not shared.
TEST(SharedPrefix, ARepeatThatIsNotTheRecordedRunIsCaught) {
  const Fixture f = scenario_six();
  RehearsalOptions recording = sweep_run_options(f.scenario, f.site, 0, false);
  TreeTape tape;
  recording.record_tape = &tape;
  (void)rehearse(f.site, f.plan, recording);
  RehearsalOptions other = sweep_run_options(f.scenario, f.site, 1, false);
  other.branch_tape = &tape;
  EXPECT_THROW((void)rehearse(f.site, f.plan, other), std::logic_error);
}

// The forked campaign runs give each mutant the verdict, reason and length of its own
// run, nominal and varied.
TEST(SharedPrefix, ForkedBranchesReportEachMutantsOwnRun) {
  const Fixture f = scenario_six();
  std::vector<std::vector<TreeSource>> sample;
  for (std::size_t i = 0; i < f.mutants.size(); i += 6) sample.push_back(f.mutants[i]);
  for (const int k : {0, 1}) {
    const BranchedRuns b = rehearse_branched(f.scenario, f.site, f.plan, sample, k, true);
    ASSERT_EQ(b.variants.size(), sample.size());
    EXPECT_EQ(b.rerun, 0);
    std::size_t shared = 0;
    for (std::size_t i = 0; i < sample.size(); ++i) {
      const JudgedRun own = rehearse_judged(f.scenario, f.site, sample[i], k, true);
      EXPECT_EQ(b.variants[i].success, own.run.success) << i;
      EXPECT_EQ(b.variants[i].reason, own.run.reason) << i;
      EXPECT_EQ(b.variants[i].seed, own.run.seed) << i;
      EXPECT_EQ(b.variants[i].varied, own.run.varied) << i;
      EXPECT_EQ(b.steps[i], own.result.tick_steps) << i;
      EXPECT_LE(b.shared_steps[i], b.steps[i]) << i;
      shared += b.shared_steps[i];
    }
    EXPECT_GT(shared, 0u);
  }
}

}  // namespace
}  // namespace tandem::rehearsal
