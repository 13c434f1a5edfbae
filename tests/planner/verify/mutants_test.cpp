// The mutants of a plan: each operator applied once per place it applies, in order.

#include "planner/verify/mutants.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;

ActionSequence parse(const std::string& text) {
  ParseResult r = parse_action_sequence(text, "plan.txt");
  EXPECT_TRUE(r.sequence);
  return *r.sequence;
}

TEST(Mutants, EachOperatorAppliesOncePerPlaceItApplies) {
  const ActionSequence plan = parse(
      "1. initial_pose(excavator) on_done A_FLG=true\n"
      "2. move(dump_truck, loading_site) depends_on A_FLG==true on_done B_FLG=true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on B_FLG==true and "
      "SENSING_ARRIVAL_FLG==true on_start A_FLG=false\n\n"
      "A_FLG: True when the excavator is in its initial pose.\n"
      "B_FLG: True when the dump truck is at the loading site.\n");
  const std::vector<Mutant> mutants = mutants_of(plan);
  std::vector<std::string> names;
  for (const Mutant& m : mutants) names.push_back(m.description);
  // 3 gate conjuncts, 3 effects dropped and 3 moved, 1 swap (excavator's 1 and 3),
  // 3 flags removed.
  EXPECT_EQ(mutants.size(), 13u) << ::testing::PrintToString(names);
  EXPECT_THAT(names, Contains("step 3: drop the gate conjunct SENSING_ARRIVAL_FLG==true"));
  EXPECT_THAT(names, Contains("step 3: drop on_start A_FLG=false"));
  EXPECT_THAT(names, Contains("step 2: B_FLG=true on_done -> on_start"));
  EXPECT_THAT(names, Contains("swap steps 1 and 3 of excavator"));
  EXPECT_THAT(names, Contains("remove the flag B_FLG"));
  for (const Mutant& m : mutants) {
    EXPECT_FALSE(m.sequence == plan) << m.description;
    const std::string text = print_action_sequence(m.sequence);
    if (m.description == "step 3: drop the gate conjunct B_FLG==true") {
      EXPECT_THAT(text, HasSubstr("depends_on SENSING_ARRIVAL_FLG==true on_start"));
    }
    if (m.description == "remove the flag B_FLG") {
      EXPECT_THAT(text, ::testing::Not(HasSubstr("B_FLG")));
    }
    if (m.description == "swap steps 1 and 3 of excavator") {
      EXPECT_EQ(m.sequence.steps[0].skill, "excavate_and_release");
      EXPECT_EQ(m.sequence.steps[0].number, 1);
      EXPECT_EQ(m.sequence.steps[2].skill, "initial_pose");
    }
  }
  // The same plan gives the same mutants in the same order.
  const std::vector<Mutant> again = mutants_of(plan);
  ASSERT_EQ(again.size(), mutants.size());
  for (std::size_t i = 0; i < again.size(); ++i)
    EXPECT_EQ(again[i].description, mutants[i].description);
}

}  // namespace
}  // namespace tandem::planner
