// normalize drops exactly the flags the verifier shows are not needed.

#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/file_io.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/model_checker.hpp"
#include "planner/verify/normalize.hpp"
#include "planner/verify/plan_model.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

ActionSequence explicit_plan(const std::string& text) {
  ParseResult parsed = parse_action_sequence(text, "plan.txt");
  EXPECT_TRUE(parsed.sequence);
  return check_plan(*parsed.sequence, paper_site()).explicit_sequence;
}

// Sensing sees the truck in the zone while it still drives in, so the truck's own
// arrival flag is what keeps the bucket off its cab: both flags stay, each with why.
TEST(Normalize, KeepsTheArrivalFlagSensingSeesTooEarlyAndTheSafetyFlag) {
  const ActionSequence plan =
      explicit_plan(*common::read_text_file("assets/plans/paper_fig3.plan"));
  const NormalizeResult r = normalize_sequence(plan, paper_site());
  ASSERT_TRUE(r.ok) << r.why_not;
  EXPECT_TRUE(r.removed.empty());
  std::map<std::string, std::string> kept(r.kept.begin(), r.kept.end());
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_THAT(kept["EXCAVATOR_INITIAL_POSE_FLG"],
              HasSubstr("enters loading_site while excavator is out of its initial pose"));
  // Without it the excavator starts work while the truck still drives in.
  EXPECT_THAT(
      kept["DUMPTRUCK_AT_LOADING_SITE_FLG"],
      ::testing::AnyOf(HasSubstr("releases soil toward dump_truck, which has not stopped at its "
                                 "loading pose"),
                       HasSubstr("dump_truck enters loading_site while excavator is out of its "
                                 "initial pose")));
  EXPECT_EQ(r.sequence.flags.size(), 2u);
}

// A flag that only orders one machine's own steps goes; the result verifies with the
// same cross-machine orders.
TEST(Normalize, DropsAFlagThatOrdersOnlyOneMachinesOwnSteps) {
  const ActionSequence plan = explicit_plan(
      "1. level(excavator, leveling_area) on_done EXCAVATOR_LEVELED_FLG=true\n"
      "2. initial_pose(excavator) depends_on EXCAVATOR_LEVELED_FLG==true\n"
      "3. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "4. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n"
      "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site.\n"
      "EXCAVATOR_LEVELED_FLG: True when the excavator has finished leveling.\n");
  const NormalizeResult r = normalize_sequence(plan, paper_site());
  ASSERT_TRUE(r.ok) << r.why_not;
  EXPECT_THAT(r.removed, ::testing::ElementsAre("EXCAVATOR_LEVELED_FLG"));
  EXPECT_THAT(r.diff, HasSubstr("- EXCAVATOR_LEVELED_FLG: True when"));
  std::vector<common::Diagnostic> d;
  const VerifyReport before = verify_model(model_of_plan(plan, paper_site(), "", d), paper_site());
  const VerifyReport after =
      verify_model(model_of_plan(r.sequence, paper_site(), "", d), paper_site());
  EXPECT_TRUE(after.ok());
  EXPECT_EQ(after.orders, before.orders);
}

TEST(Normalize, RefusesAPlanThatDoesNotVerify) {
  const ActionSequence plan = explicit_plan(
      "1. initial_pose(excavator) depends_on DUMPTRUCK_AT_LOADING_SITE_FLG==true\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n"
      "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site.\n");
  const NormalizeResult r = normalize_sequence(plan, paper_site());
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.why_not, HasSubstr("does not verify"));
  EXPECT_EQ(r.sequence, plan);
}

TEST(Normalize, LineDiffMarksRemovalsBeforeAdditions) {
  EXPECT_EQ(line_diff("a\nb\nc\n", "a\nx\nc\n"), "  a\n- b\n+ x\n  c\n");
}

}  // namespace
}  // namespace tandem::planner
