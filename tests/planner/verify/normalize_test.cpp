// normalize drops exactly the flags the verifier shows are not needed.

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

TEST(Normalize, DropsTheArrivalFlagSensingAlreadyGivesAndKeepsTheSafetyFlag) {
  const ActionSequence plan =
      explicit_plan(*common::read_text_file("assets/plans/paper_fig3.plan"));
  const NormalizeResult r = normalize_sequence(plan, paper_site());
  ASSERT_TRUE(r.ok) << r.why_not;
  EXPECT_THAT(r.removed, ::testing::ElementsAre("DUMPTRUCK_AT_LOADING_SITE_FLG"));
  ASSERT_EQ(r.kept.size(), 1u);
  EXPECT_EQ(r.kept[0].first, "EXCAVATOR_INITIAL_POSE_FLG");
  EXPECT_THAT(r.kept[0].second,
              HasSubstr("enters loading_site while the excavator is not in its initial pose"));
  EXPECT_EQ(r.sequence.flags.size(), 1u);
  EXPECT_THAT(r.diff, HasSubstr("- DUMPTRUCK_AT_LOADING_SITE_FLG: True when"));
  EXPECT_THAT(r.diff,
              HasSubstr("+ 3. excavate_and_release(excavator, mound, dump_truck) depends_on "
                        "SENSING_ARRIVAL_FLG==true"));
  // The result still verifies, with the same cross-machine orders.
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
