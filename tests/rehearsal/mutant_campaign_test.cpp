// The campaign's table: four cells, and the normalized plan judged against the plan.

#include "rehearsal/mutant_campaign.hpp"

#include <algorithm>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/plan_pipeline.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/verify/mutants.hpp"
#include "rehearsal/scenario.hpp"

namespace tandem::rehearsal {
namespace {

using ::testing::HasSubstr;

MutantOutcome outcome(const std::string& role, bool verified, int successes, int runs = 3) {
  MutantOutcome m;
  m.scenario = "s6";
  m.role = role;
  m.description = role;
  m.compiled = true;
  m.verified = verified;
  m.runs = runs;
  m.run_successes = successes;
  m.fine = successes == runs;
  if (!verified) m.refusal = "deadlock: ...";
  return m;
}

TEST(MutantCampaign, CountsTheFourCellsAndListsWrongVerdicts) {
  std::vector<MutantOutcome> all = {outcome("plan", true, 3), outcome("mutant", true, 2),
                                    outcome("mutant", false, 0), outcome("mutant", false, 3)};
  all.push_back(outcome("mutant", false, 0));
  all.back().compiled = false;
  all.back().runs = 0;
  const CampaignTable t = tabulate(all);
  EXPECT_EQ(t.verified_fine, 1);
  EXPECT_EQ(t.verified_unsafe, 1);
  EXPECT_EQ(t.refused_unsafe, 1);
  EXPECT_EQ(t.refused_fine, 1);
  EXPECT_EQ(t.not_compiled, 1);
  EXPECT_EQ(t.rehearsals, 12);
  ASSERT_EQ(t.verified_but_unsafe.size(), 1u);
  EXPECT_EQ(t.normalize_compared, 0);
}

TEST(MutantCampaign, ANormalizedPlanThatRehearsesWorseThanItsInputIsListed) {
  CampaignTable t = tabulate({outcome("plan", true, 3), outcome("normalized", true, 3)});
  EXPECT_EQ(t.normalize_compared, 1);
  EXPECT_TRUE(t.normalize_worse.empty());
  t = tabulate({outcome("plan", true, 3), outcome("normalized", true, 2)});
  ASSERT_EQ(t.normalize_worse.size(), 1u);
  EXPECT_THAT(t.normalize_worse[0], HasSubstr("met the criteria in 2 of 3 runs, the plan in 3"));
  t = tabulate({outcome("plan", true, 3), outcome("normalized", false, 3)});
  ASSERT_EQ(t.normalize_worse.size(), 1u);
  EXPECT_THAT(t.normalize_worse[0], HasSubstr("it does not verify"));
  EXPECT_THAT(t.to_markdown(), HasSubstr("Normalized plans rehearsed worse than their input"));
}

TEST(MutantCampaign, OutcomesSurviveTheirJsonWithTheirRole) {
  MutantOutcome in = outcome("normalized", true, 2);
  in.same_trees_as = "the plan as written";
  const MutantOutcome m = mutant_from_json(in.to_json());
  EXPECT_EQ(m.role, "normalized");
  EXPECT_EQ(m.run_successes, 2);
  EXPECT_EQ(m.same_trees_as, "the plan as written");
}

// A plan whose trees are an earlier one's shares its runs: it is counted in its cell,
// and its runs are not counted as rehearsals again.
TEST(MutantCampaign, APlanWithAnEarlierPlansTreesSharesItsRuns) {
  std::vector<MutantOutcome> all = {outcome("plan", true, 2, 2), outcome("mutant", true, 2, 2)};
  all.back().same_trees_as = "the plan as written";
  const CampaignTable t = tabulate(all);
  EXPECT_EQ(t.verified_fine, 2);
  EXPECT_EQ(t.rehearsals, 2);
  EXPECT_EQ(t.shared, 1);
  EXPECT_THAT(t.to_markdown(), HasSubstr("1 had an earlier plan's trees and shared its runs"));
}

struct Scenario6 {
  Scenario scenario;
  site::Site site;
  planner::ActionSequence plan;
};

Scenario6 scenario_six() {
  ScenarioLoadResult loaded =
      load_scenario_file("scenarios/coordinated/06_load_and_transport.json");
  if (!loaded.scenario || !loaded.site) throw std::runtime_error("scenario 6 does not load");
  const PlanOutcome plan = plan_scenario(*loaded.scenario, *loaded.site);
  planner::ParseResult parsed = planner::parse_action_sequence(plan.sequence_text, "plan");
  if (!parsed.sequence) throw std::runtime_error("scenario 6's plan does not parse");
  return {*loaded.scenario, *loaded.site, *parsed.sequence};
}

// A slice of the mutants is exactly those mutants, in order, without the plan's rows.
TEST(MutantCampaign, ASliceRunsOnlyItsMutants) {
  const Scenario6 s = scenario_six();
  const std::vector<planner::Mutant> mutants = planner::mutants_of(s.plan);
  ASSERT_GT(mutants.size(), 3u);
  EXPECT_EQ(count_mutants(s.scenario, s.site), static_cast<int>(mutants.size()));
  const std::vector<MutantOutcome> slice = run_mutants(s.scenario, s.site, 1, {2, 1});
  ASSERT_EQ(slice.size(), 1u);
  EXPECT_EQ(slice[0].role, "mutant");
  EXPECT_EQ(slice[0].description, mutants[2].description);
  EXPECT_EQ(slice[0].runs, slice[0].compiled ? 1 : 0);
}

// Scenario 6 with the truck's wait for its own arrival flag dropped drives the truck
// into the loading zone while the excavator is out of its initial pose (10.8 s on the
// twin). A campaign run ends there; a judged run of the whole scenario goes on, and
// both fail for the broken rule.
TEST(MutantCampaign, ACampaignRunEndsAtItsFirstBrokenSafetyRule) {
  const Scenario6 s = scenario_six();
  const std::string wanted = "drop the gate conjunct DUMPTRUCK_AT_LOADING_SITE_FLG==true";
  const std::vector<planner::Mutant> mutants = planner::mutants_of(s.plan);
  const auto m = std::find_if(mutants.begin(), mutants.end(), [&](const planner::Mutant& x) {
    return x.description.find(wanted) != std::string::npos;
  });
  ASSERT_NE(m, mutants.end());
  const planner::PipelineResult r = planner::check_compile_verify(m->sequence, s.site, {}, "m");
  ASSERT_TRUE(r.compiled_ok());
  std::vector<TreeSource> trees;
  for (const planner::CompiledTree& t : r.compiled->trees) trees.push_back({t.machine, t.xml});
  const JudgedRun early = rehearse_judged(s.scenario, s.site, trees, 0, true);
  EXPECT_FALSE(early.run.success);
  EXPECT_THAT(early.result.outcome, HasSubstr("ended at the first synchronization violation"));
  EXPECT_THAT(early.run.reason, HasSubstr("no sync violation"));
  ASSERT_FALSE(early.result.violations.empty());
  EXPECT_LT(early.result.sim_time_s, early.result.violations.front().time + 0.5);
  const JudgedRun whole = rehearse_judged(s.scenario, s.site, trees, 0, false);
  EXPECT_FALSE(whole.run.success);
  EXPECT_THAT(whole.run.reason, HasSubstr("no sync violation"));
  EXPECT_GT(whole.result.sim_time_s, early.result.sim_time_s + 10);
  EXPECT_DOUBLE_EQ(whole.result.violations.front().time, early.result.violations.front().time);
}

}  // namespace
}  // namespace tandem::rehearsal
