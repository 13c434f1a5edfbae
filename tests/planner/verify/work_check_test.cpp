// The work a plan does, as the verifier counts it: where soil is dug and delivered,
// what is left in beds, where machines end; soil only where the site takes it, places
// within the excavator's reach, the same work in every interleaving and the work
// expected when that is given.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/planner/verify/verify_text.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;

constexpr const char* kLoadAndHaul =
    "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
    "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true on_done "
    "DUMPTRUCK_AT_LOADING_SITE_FLG=true\n"
    "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
    "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true on_start "
    "EXCAVATOR_INITIAL_POSE_FLG=false on_done EXCAVATOR_LOADED_FLG=true\n"
    "4. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
    "5. move(dump_truck, dumping_site) depends_on SENSING_LOADED_FLG==true and "
    "EXCAVATOR_LOADED_FLG==true and EXCAVATOR_INITIAL_POSE_FLG==true\n"
    "6. dump_soil(dump_truck)\n";

std::vector<std::string> messages(const VerifyReport& r, Finding::Kind kind) {
  std::vector<std::string> out;
  for (const Finding* f : of_kind(r, kind)) out.push_back(f->message);
  return out;
}

TEST(WorkCheck, ALoadAndHaulPlanStatesItsWork) {
  const VerifyReport r = verify_text(kLoadAndHaul);
  ASSERT_TRUE(r.ok()) << ::testing::PrintToString(messages(r, Finding::Kind::kSafety));
  ASSERT_TRUE(r.work);
  EXPECT_EQ(r.work->dug, (std::map<std::string, int>{{"mound", 1}}));
  EXPECT_EQ(r.work->soil, (std::map<std::string, int>{{"dumping_site", 1}}));
  EXPECT_TRUE(r.work->beds.empty());
  EXPECT_EQ(r.work->loaded, (std::map<std::string, int>{{"dump_truck", 1}}));
  EXPECT_EQ(r.work->dumps, (std::map<std::string, int>{{"dump_truck", 1}}));
  EXPECT_EQ(r.work->places.at("dump_truck"), "dumping_site");
  EXPECT_EQ(r.work->places.at("excavator"), "excavation_point_1");
  EXPECT_EQ(r.work->text(),
            "1 load dug at mound; 1 load to dumping_site; dump_truck loaded with 1 load; "
            "dump_truck dumps once; dump_truck ends at dumping_site; excavator ends at "
            "excavation_point_1");
}

TEST(WorkCheck, DiggingAPlaceBeyondReachIsAnError) {
  // The second excavation point's soil lies 15.4 m from the first: the swap of the move
  // and the dig (a mutant the twin refuses with "beyond the arm's reach").
  const VerifyReport r = verify_text(
      "1. excavate_and_release(excavator, excavation_point_2, temporary_site)\n"
      "2. move(excavator, excavation_point_2)\n");
  EXPECT_FALSE(r.ok());
  const std::vector<std::string> work = messages(r, Finding::Kind::kWork);
  ASSERT_EQ(work.size(), 1u);
  EXPECT_EQ(work[0],
            "excavator cannot excavate at excavation_point_2 from excavation_point_1: the point "
            "of target_excavate_pose_point_2 is 15.4 m from excavation_point_1, beyond its "
            "reach of 8.9 m (step 1)");
  const VerifyReport moved = verify_text(
      "1. move(excavator, excavation_point_2)\n"
      "2. excavate_and_release(excavator, excavation_point_2, temporary_site)\n");
  EXPECT_TRUE(moved.ok()) << ::testing::PrintToString(messages(moved, Finding::Kind::kWork));
}

TEST(WorkCheck, ReleasingOutOfReachOrWhereNoSoilBelongsIsAnError) {
  // From excavation_point_1 the second point's zone is 11.5 m away, and an excavation
  // point takes no soil.
  const VerifyReport r =
      verify_text("1. excavate_and_release(excavator, mound, excavation_point_2)\n");
  EXPECT_THAT(messages(r, Finding::Kind::kWork),
              ::testing::UnorderedElementsAre(
                  HasSubstr("cannot release at excavation_point_2 from excavation_point_1: the "
                            "nearest point of its zone is 11.5 m"),
                  "excavator releases soil onto excavation_point_2, where the site takes no soil "
                  "(step 1)"));
}

TEST(WorkCheck, DumpingWhereTheSiteTakesNoSoilIsAnError) {
  // On the two-truck site a parking place takes no soil (the default for its kind).
  const VerifyReport r = verify_text(
      "1. dump_soil(dump_truck_1)\n"
      "2. move(dump_truck_1, dumping_site)\n",
      two_truck_site());
  EXPECT_THAT(
      messages(r, Finding::Kind::kWork),
      ::testing::ElementsAre(
          "dump_truck_1 dumps its load at parking_1, where the site takes no soil (step 1)"));
}

TEST(WorkCheck, WorkThatDependsOnTimingIsAnError) {
  // Without the safety rules that would refuse it first: the release goes into the
  // truck when it has already stopped at the loading site, onto the ground otherwise.
  site::Site lax = paper_site();
  lax.safety.truck_moves_need_initial_pose = false;
  lax.safety.release_needs_truck = false;
  for (site::Place& p : lax.places) p.accepts_soil = true;
  const VerifyReport r = verify_text(
      "1. move(dump_truck, loading_site)\n"
      "2. excavate_and_release(excavator, mound, loading_site)\n",
      lax);
  const std::vector<const Finding*> work = of_kind(r, Finding::Kind::kWork);
  ASSERT_EQ(work.size(), 1u);
  EXPECT_TRUE(work[0]->error);
  EXPECT_THAT(work[0]->message,
              HasSubstr("the work depends on timing: one interleaving ends with"));
  EXPECT_THAT(work[0]->message, HasSubstr("1 load to loading_site"));
  EXPECT_THAT(work[0]->message, HasSubstr("dump_truck holds 1 load"));
  EXPECT_FALSE(work[0]->counter_example.empty());
}

TEST(WorkCheck, OtherWorkThanExpectedIsAnError) {
  const VerifyReport plan = verify_text(kLoadAndHaul);
  ASSERT_TRUE(plan.work);
  VerifyOptions options;
  options.expected_work = plan.work;
  EXPECT_TRUE(verify_text(kLoadAndHaul, paper_site(), GateSemantics::kHalt, options).ok());
  // The truck dumps before it drives off: the soil lands where it was loaded (or,
  // should it dump before the excavator has loaded it, the bed keeps the load).
  std::string early = kLoadAndHaul;
  const std::size_t five = early.find("5. move");
  const std::size_t six = early.find("6. dump_soil");
  early = early.substr(0, five) + "5. dump_soil(dump_truck)\n6." +
          early.substr(five + 2, six - five - 2);
  const VerifyReport r = verify_text(early, paper_site(), GateSemantics::kHalt, options);
  EXPECT_FALSE(r.ok());
  EXPECT_THAT(messages(r, Finding::Kind::kWork),
              ::testing::Contains(HasSubstr("dump_truck dumps its load at loading_site, where the "
                                            "site takes no soil")));
  EXPECT_THAT(messages(r, Finding::Kind::kWork),
              ::testing::Contains(HasSubstr("the work depends on timing")));
  EXPECT_THAT(messages(r, Finding::Kind::kWork),
              ::testing::Contains(HasSubstr(
                  "the plan does other work than expected: 0 loads to dumping_site (expected 1 "
                  "load); 1 load to loading_site (expected 0 loads)")));
}

std::string digs_to_temporary_site(int n) {
  std::string text;
  for (int i = 1; i <= n; ++i)
    text += std::to_string(i) + ". excavate_and_release(excavator, mound, temporary_site)\n";
  return text;
}

TEST(WorkCheck, APileGivesOutAtItsVolumeInBuckets) {
  // The paper's mound: a cone 2.0 m high over a radius of 3.0 m, pi 3^2 2 / 3 = 18.85 m3,
  // holds 23 whole buckets of 0.8 m3.
  const VerifyReport all = verify_text(digs_to_temporary_site(23));
  EXPECT_TRUE(all.ok()) << ::testing::PrintToString(messages(all, Finding::Kind::kWork));
  const VerifyReport more = verify_text(digs_to_temporary_site(24));
  EXPECT_FALSE(more.ok());
  EXPECT_THAT(messages(more, Finding::Kind::kWork),
              ::testing::ElementsAre("excavator digs at mound (step 24), where no soil is left: "
                                     "its pile of 18.8 m3 holds 23 buckets of 0.8 m3, and 23 "
                                     "have been dug"));
}

TEST(WorkCheck, SoilPutOnAPileCanBeDugAgain) {
  std::string text = digs_to_temporary_site(23);
  text += "24. excavate_and_release(excavator, temporary_site, mound)\n";
  text += "25. excavate_and_release(excavator, mound, temporary_site)\n";
  const VerifyReport r = verify_text(text);
  EXPECT_TRUE(r.ok()) << ::testing::PrintToString(messages(r, Finding::Kind::kWork));
}

TEST(WorkCheck, DiggingBareGroundIsAnError) {
  // The temporary site has no pile: a bucket dug there scrapes the ground, until a step
  // puts soil there.
  const VerifyReport bare =
      verify_text("1. excavate_and_release(excavator, temporary_site, mound)\n");
  EXPECT_THAT(messages(bare, Finding::Kind::kWork),
              ::testing::ElementsAre(
                  "excavator digs at temporary_site (step 1), where no soil is left: the site's "
                  "terrain has no pile there and no earlier step puts soil there, and 0 have been "
                  "dug"));
  const VerifyReport put = verify_text(
      "1. excavate_and_release(excavator, mound, temporary_site)\n"
      "2. excavate_and_release(excavator, temporary_site, mound)\n");
  EXPECT_TRUE(put.ok()) << ::testing::PrintToString(messages(put, Finding::Kind::kWork));
}

TEST(WorkCheck, AnExcavationPointsGroundDoesNotRunOut) {
  std::string text = "1. move(excavator, excavation_point_2)\n";
  for (int i = 2; i <= 30; ++i)
    text += std::to_string(i) +
            ". excavate_and_release(excavator, excavation_point_2, temporary_site)\n";
  const VerifyReport r = verify_text(text);
  EXPECT_TRUE(r.ok()) << ::testing::PrintToString(messages(r, Finding::Kind::kWork));
}

TEST(WorkCheck, APileFlagTurnsFalseWhenThePileIsDugOut) {
  // The excavator waits for the mound flag before each dig: the 23rd bucket leaves
  // 18.85 - 23 x 0.8 = 0.45 m3, under the flag's 0.8 - 0.1 m3, so a 24th waits for ever.
  std::string text;
  for (int i = 1; i <= 24; ++i)
    text += std::to_string(i) +
            ". excavate_and_release(excavator, mound, temporary_site) depends_on "
            "SENSING_CHECK_MOUND_FLG==true\n";
  const VerifyReport r = verify_text(text);
  EXPECT_FALSE(r.ok());
  bool waits = false;
  for (const Finding& f : r.findings)
    waits = waits || (f.error && f.message.find("SENSING_CHECK_MOUND_FLG") != std::string::npos);
  EXPECT_TRUE(waits) << ::testing::PrintToString(messages(r, Finding::Kind::kDeadlock));
}

TEST(WorkCheck, ABedTakesNoMoreThanItsPayload) {
  // 11 t of soil at 1.8 t/m3 is 7 buckets of 0.8 m3.
  const auto loads = [](int n) {
    std::string text =
        "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
        "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true on_done "
        "DUMPTRUCK_AT_LOADING_SITE_FLG=true\n";
    for (int i = 0; i < n; ++i)
      text += std::to_string(i + 3) +
              ". excavate_and_release(excavator, mound, dump_truck) depends_on "
              "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true\n";
    return text;
  };
  const VerifyReport seven = verify_text(loads(7));
  EXPECT_TRUE(seven.ok()) << ::testing::PrintToString(messages(seven, Finding::Kind::kWork));
  const VerifyReport eight = verify_text(loads(8));
  EXPECT_THAT(messages(eight, Finding::Kind::kWork),
              ::testing::ElementsAre(
                  "excavator loads dump_truck beyond its payload (step 10): 8 buckets of 0.8 m3 "
                  "at 1.8 t/m3 are 11.5 t, over its payload of 11.0 t (7 buckets)"));
}

TEST(WorkCheck, DifferencesNameEachCount) {
  WorkSummary expected, actual;
  expected.cap = actual.cap = 6;
  expected.soil = {{"dumping_site", 2}};
  actual.soil = {{"dumping_site", 6}};
  expected.places = {{"dump_truck", "loading_site"}};
  actual.places = {{"dump_truck", "parking"}};
  EXPECT_THAT(work_differences(expected, actual),
              ::testing::ElementsAre("at least 6 loads to dumping_site (expected 2 loads)",
                                     "dump_truck ends at parking (expected loading_site)"));
  EXPECT_TRUE(work_differences(expected, expected).empty());
}

}  // namespace
}  // namespace tandem::planner
