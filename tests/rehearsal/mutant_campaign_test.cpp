// The campaign's table: four cells, and the normalized plan judged against the plan.

#include "rehearsal/mutant_campaign.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  const MutantOutcome m = mutant_from_json(outcome("normalized", true, 2).to_json());
  EXPECT_EQ(m.role, "normalized");
  EXPECT_EQ(m.run_successes, 2);
}

}  // namespace
}  // namespace tandem::rehearsal
