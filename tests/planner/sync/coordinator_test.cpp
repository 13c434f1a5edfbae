// The coordination protocol on tasks written by hand, as an LLM planner or a person
// would hand them over: the flags it adds order the machines safely (the verifier
// explores every interleaving), and a task it cannot coordinate is refused with why.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/sync/task.hpp"
#include "planner/verify/model_checker.hpp"
#include "planner/verify/plan_model.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;
using Kind = TaskStep::Kind;

const site::Site& load(const char* file) {
  static std::map<std::string, site::Site> sites;
  auto it = sites.find(file);
  if (it == sites.end()) it = sites.emplace(file, *site::load_site_file(file).site).first;
  return it->second;
}

// Checks the sequence as the pipeline does and explores every interleaving.
VerifyReport verify(const ActionSequence& sequence, const site::Site& site) {
  PlanCheck check = check_plan(sequence, site, "task");
  for (const auto& d : check.diagnostics) {
    EXPECT_NE(d.severity, common::Severity::kError) << d.format();
  }
  std::vector<common::Diagnostic> diagnostics;
  const PlanModel model = model_of_plan(check.explicit_sequence, site, "task", diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  return verify_model(model, site);
}

std::string errors_of(const VerifyReport& r) {
  std::string out;
  for (const Finding& f : r.findings) {
    if (f.error) out += f.message + "\n";
  }
  return out;
}

TEST(Coordinator, OneLoadCarriedToTheDumpingSiteIsGatedLikeThePapersFigure3) {
  const site::Site& site = load("assets/sites/paper_site.json");
  const CoordinatedPlan plan = coordinate(
      {{{Kind::kLoad, "dump_truck", "", 1, ""}, {Kind::kTransport, "dump_truck", "", 1, ""}}},
      site);
  ASSERT_TRUE(plan.sequence) << plan.error;
  const std::string text = print_action_sequence(*plan.sequence);
  // The truck enters once the excavator is in its initial pose; the bucket is released
  // only onto a truck that has arrived; the truck leaves once sensing sees the load.
  EXPECT_THAT(text, HasSubstr("move(dump_truck, loading_site) depends_on "
                              "EXCAVATOR_INITIAL_POSE_FLG==true"));
  EXPECT_THAT(text, HasSubstr("excavate_and_release(excavator, mound, dump_truck) depends_on "
                              "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true"));
  EXPECT_THAT(text, HasSubstr("move(dump_truck, dumping_site) depends_on "
                              "SENSING_LOADED_FLG==true"));
  EXPECT_THAT(text, HasSubstr("dump_soil(dump_truck)"));
  const VerifyReport r = verify(*plan.sequence, site);
  EXPECT_TRUE(r.ok()) << errors_of(r);
}

TEST(Coordinator, TwoTrucksTakeTurnsAtTheLoadingSiteOverThreeTrips) {
  const site::Site& site = load("assets/sites/two_trucks.json");
  Task task;
  for (const char* truck : {"dump_truck_1", "dump_truck_2", "dump_truck_1"}) {
    task.steps.push_back({Kind::kLoad, truck, "", 2, ""});
    task.steps.push_back({Kind::kTransport, truck, "dumping_site", 1, ""});
  }
  const CoordinatedPlan plan = coordinate(task, site);
  ASSERT_TRUE(plan.sequence) << plan.error;
  int loads = 0, dumps = 0;
  for (const Step& s : plan.sequence->steps) {
    loads += s.skill == "excavate_and_release";
    dumps += s.skill == "dump_soil";
  }
  EXPECT_EQ(loads, 6);
  EXPECT_EQ(dumps, 3);
  const VerifyReport r = verify(*plan.sequence, site);
  EXPECT_TRUE(r.ok()) << errors_of(r);
  EXPECT_TRUE(r.complete);
}

// A truck the task itself sends from the dumping site to its parking ("comes back to its
// parking; truck 2 does the same"): the next truck waits until it has left. It drove in
// while the first still dumped there (a collision every interleaving explorer finds).
TEST(Coordinator, TheNextTruckWaitsForOneTheTaskSendsAwayFromTheDumpingSite) {
  const site::Site& site = load("assets/sites/two_trucks.json");
  Task task;
  for (const char* truck : {"dump_truck_1", "dump_truck_2"}) {
    task.steps.push_back({Kind::kLoad, truck, "", 1, ""});
    task.steps.push_back({Kind::kTransport, truck, "dumping_site", 1, ""});
    task.steps.push_back({Kind::kMove, truck,
                          truck == std::string("dump_truck_1") ? "parking_1" : "parking_2", 1, ""});
  }
  const CoordinatedPlan plan = coordinate(task, site);
  ASSERT_TRUE(plan.sequence) << plan.error;
  const VerifyReport r = verify(*plan.sequence, site);
  EXPECT_TRUE(r.ok()) << errors_of(r);
  EXPECT_TRUE(r.complete);
}

// The excavator's work elsewhere while a loaded truck waits to leave: the truck's way
// out opens on the initial pose the work leaves, so both could move at once. Refused.
TEST(Coordinator, ExcavatorWorkWhileALoadedTruckWaitsToLeaveIsRefused) {
  const site::Site& site = load("assets/sites/paper_site.json");
  const CoordinatedPlan plan =
      coordinate({{{Kind::kLoad, "dump_truck", "", 2, ""},
                   {Kind::kExcavateTo, "", "temporary_site", 1, ""},
                   {Kind::kTransport, "dump_truck", "dumping_site", 1, ""}}},
                 site);
  EXPECT_FALSE(plan.sequence);
  EXPECT_THAT(plan.error, HasSubstr("while dump_truck waits loaded at loading_site"));
  // With the truck staying, the same work is fine.
  const CoordinatedPlan stays = coordinate(
      {{{Kind::kLoad, "dump_truck", "", 2, ""}, {Kind::kExcavateTo, "", "temporary_site", 1, ""}}},
      site);
  ASSERT_TRUE(stays.sequence) << stays.error;
  EXPECT_TRUE(verify(*stays.sequence, site).ok());
}

// Three carriers dump in turn at one dumping site, then each drives back to it: on a
// carrier's second visit its LEFT flag has been true since its first, so the truck after
// it waits for the move that makes way this time (found by the instruction fuzzer:
// "send each one to the tipping area, then to the tipping area").
TEST(Coordinator, ASecondVisitToTheDumpingSiteWaitsForThisVisitsHandoff) {
  const site::Site& site = load("assets/sites/three_carriers.json");
  Task task;
  for (const char* truck : {"carrier_1", "carrier_2", "carrier_3"}) {
    task.steps.push_back({Kind::kLoad, truck, "", 2, ""});
    task.steps.push_back({Kind::kTransport, truck, "fill_zone", 1, ""});
  }
  for (const char* truck : {"carrier_1", "carrier_2", "carrier_3"})
    task.steps.push_back({Kind::kMove, truck, "fill_zone", 1, ""});
  const CoordinatedPlan plan = coordinate(task, site);
  ASSERT_TRUE(plan.sequence) << plan.error;
  EXPECT_THAT(print_action_sequence(*plan.sequence),
              HasSubstr("move(carrier_2, fill_zone) depends_on "
                        "DUMPTRUCK_1_MADE_WAY_FOR_DUMPTRUCK_2_FLG==true"));
  const VerifyReport r = verify(*plan.sequence, site);
  EXPECT_TRUE(r.ok()) << errors_of(r);
  EXPECT_TRUE(r.complete);
}

// A truck loaded twice before it dumps: one visit when nothing comes between the loads;
// with other work of the excavator between them, refused (its way out would open after
// the first load; found by the instruction fuzzer).
TEST(Coordinator, ATruckLoadedAgainBeforeItDumpsIsOneVisitOrRefused) {
  const site::Site& site = load("assets/sites/two_trucks.json");
  const CoordinatedPlan plan = coordinate({{{Kind::kLoad, "dump_truck_2", "", 1, ""},
                                            {Kind::kLoad, "dump_truck_2", "", 2, ""},
                                            {Kind::kTransport, "dump_truck_2", "", 1, ""}}},
                                          site);
  ASSERT_TRUE(plan.sequence) << plan.error;
  int poses = 0;
  for (const Step& s : plan.sequence->steps) poses += s.skill == "initial_pose";
  EXPECT_EQ(poses, 2);  // one before the visit, one after its last load
  const VerifyReport r = verify(*plan.sequence, site);
  EXPECT_TRUE(r.ok()) << errors_of(r);
  ASSERT_TRUE(r.work);
  EXPECT_EQ(r.work->loaded.at("dump_truck_2"), 3);
  const CoordinatedPlan between = coordinate({{{Kind::kLoad, "dump_truck_2", "", 1, ""},
                                               {Kind::kLevelPlace, "", "leveling_area", 1, ""},
                                               {Kind::kLoad, "dump_truck_2", "", 2, ""},
                                               {Kind::kTransport, "dump_truck_2", "", 1, ""}}},
                                             site);
  EXPECT_FALSE(between.sequence);
  EXPECT_THAT(between.error, HasSubstr("loaded again before it dumps"));
}

// A record for a release is not enough: the place must be within the excavator's reach
// of where it stands, as the verifier holds it (found by the CI fuzz run: the excavator
// moved to excavation point 2 and was to load a truck at the loading site, 18 m away).
TEST(Coordinator, WorkBeyondTheExcavatorsReachIsRefused) {
  const site::Site& site = load("assets/sites/paper_site.json");
  const CoordinatedPlan plan = coordinate({{{Kind::kMove, "excavator", "excavation_point_2", 1, ""},
                                            {Kind::kLoad, "dump_truck", "", 1, ""},
                                            {Kind::kTransport, "dump_truck", "", 1, ""}}},
                                          site);
  EXPECT_FALSE(plan.sequence);
  EXPECT_THAT(plan.error, HasSubstr("beyond its reach"));
}

// Work away from the loading site after a truck is sent off waits until the truck has
// left (it leaves only while the excavator is in its initial pose); between two trips of
// the same truck there is no flag for that, and the coordinator says so.
TEST(Coordinator, ExcavatorWorkAfterATruckIsSentOffWaitsUntilItHasLeft) {
  const site::Site& site = load("assets/sites/paper_site.json");
  const CoordinatedPlan plan = coordinate({{{Kind::kLoad, "dump_truck", "", 1, ""},
                                            {Kind::kTransport, "dump_truck", "", 1, ""},
                                            {Kind::kLevelPlace, "", "leveling_area", 1, ""}}},
                                          site);
  ASSERT_TRUE(plan.sequence) << plan.error;
  EXPECT_THAT(print_action_sequence(*plan.sequence),
              HasSubstr("level(excavator, leveling_area) depends_on "
                        "DUMPTRUCK_LEFT_LOADING_SITE_FLG==true"));
  const VerifyReport r = verify(*plan.sequence, site);
  EXPECT_TRUE(r.ok()) << errors_of(r);
  const CoordinatedPlan between = coordinate({{{Kind::kLoad, "dump_truck", "", 1, ""},
                                               {Kind::kTransport, "dump_truck", "", 1, ""},
                                               {Kind::kLevelPlace, "", "leveling_area", 1, ""},
                                               {Kind::kLoad, "dump_truck", "", 1, ""},
                                               {Kind::kTransport, "dump_truck", "", 1, ""}}},
                                             site);
  EXPECT_FALSE(between.sequence);
  EXPECT_THAT(between.error, HasSubstr("between two trips of dump_truck"));
}

// There is no soil to dig at a place with no pile where nothing was put before.
TEST(Coordinator, NoDigWhereThereIsNoSoil) {
  const site::Site& site = load("assets/sites/paper_site.json");
  const CoordinatedPlan bare =
      coordinate({{{Kind::kLoad, "dump_truck", "", 1, "temporary_site"}}}, site);
  EXPECT_FALSE(bare.sequence);
  EXPECT_THAT(bare.error, HasSubstr("no soil for 1 more bucket at temporary_site"));
  const CoordinatedPlan stocked =
      coordinate({{{Kind::kExcavateTo, "", "temporary_site", 1, ""},
                   {Kind::kLoad, "dump_truck", "", 1, "temporary_site"}}},
                 site);
  EXPECT_TRUE(stocked.sequence) << stocked.error;
  // One bucket put there is one bucket to dig.
  const CoordinatedPlan twice = coordinate({{{Kind::kExcavateTo, "", "temporary_site", 1, ""},
                                             {Kind::kLoad, "dump_truck", "", 2, "temporary_site"}}},
                                           site);
  EXPECT_FALSE(twice.sequence);
  EXPECT_THAT(twice.error, HasSubstr("no soil for 2 more buckets at temporary_site"));
}

// A truck takes no more buckets than its payload carries, counted over a trip.
TEST(Coordinator, ABedTakesNoMoreThanItsPayload) {
  const site::Site& site = load("assets/sites/paper_site.json");
  EXPECT_TRUE(coordinate({{{Kind::kLoad, "dump_truck", "", 7, ""}}}, site).sequence);
  const CoordinatedPlan more = coordinate(
      {{{Kind::kLoad, "dump_truck", "", 4, ""}, {Kind::kLoad, "dump_truck", "", 4, ""}}}, site);
  EXPECT_FALSE(more.sequence);
  EXPECT_THAT(more.error, HasSubstr("dump_truck cannot take 8 buckets: 8 buckets of 0.8 m3"));
  EXPECT_TRUE(coordinate({{{Kind::kLoad, "dump_truck", "", 4, ""},
                           {Kind::kTransport, "dump_truck", "", 1, ""},
                           {Kind::kLoad, "dump_truck", "", 4, ""}}},
                         site)
                  .sequence);
}

// A pile holds its volume in buckets (the mound: 18.85 m3, 23 of 0.8 m3), counted over
// the whole plan, and soil dumped on it can be dug again.
TEST(Coordinator, APileGivesOut) {
  const site::Site& site = load("assets/sites/paper_site.json");
  EXPECT_TRUE(coordinate({{{Kind::kExcavateTo, "", "temporary_site", 23, ""}}}, site).sequence);
  const CoordinatedPlan more = coordinate(
      {{{Kind::kExcavateTo, "", "temporary_site", 20, ""}, {Kind::kLoad, "dump_truck", "", 4, ""}}},
      site);
  EXPECT_FALSE(more.sequence);
  EXPECT_EQ(more.error,
            "there is no soil for 4 more buckets at mound: its pile of 18.8 m3 holds 23 buckets "
            "of 0.8 m3, and 20 have been dug");
}

TEST(Coordinator, SoilReleasedAtAPlaceNeedsNoTruckAndNoFlag) {
  const site::Site& site = load("assets/sites/paper_site.json");
  const CoordinatedPlan plan = coordinate(
      {{{Kind::kExcavateTo, "", "temporary_site", 2, ""}, {Kind::kInitialPose, "", "", 1, ""}}},
      site);
  ASSERT_TRUE(plan.sequence) << plan.error;
  ASSERT_EQ(plan.sequence->steps.size(), 3u);
  for (const Step& s : plan.sequence->steps) {
    EXPECT_EQ(s.machine(), "excavator");
    EXPECT_FALSE(s.depends_on);
  }
  EXPECT_TRUE(plan.sequence->flags.empty());
}

TEST(Coordinator, ATaskItCannotCoordinateIsRefusedWithTheReason) {
  const site::Site& site = load("assets/sites/paper_site.json");
  const CoordinatedPlan unknown = coordinate({{{Kind::kLoad, "dump_truck_9", "", 1, ""}}}, site);
  EXPECT_FALSE(unknown.sequence);
  EXPECT_THAT(unknown.error, HasSubstr("'dump_truck_9' is not a dump truck"));
  const CoordinatedPlan excavator_as_truck =
      coordinate({{{Kind::kTransport, "excavator", "dumping_site", 1, ""}}}, site);
  EXPECT_FALSE(excavator_as_truck.sequence);
  EXPECT_THAT(excavator_as_truck.error, HasSubstr("'excavator' is not a dump truck"));
  const CoordinatedPlan zero = coordinate({{{Kind::kLoad, "dump_truck", "", 0, ""}}}, site);
  EXPECT_FALSE(zero.sequence);
  EXPECT_THAT(zero.error, HasSubstr("at least one"));
  const CoordinatedPlan nowhere = coordinate({{{Kind::kMove, "bulldozer", "mound", 1, ""}}}, site);
  EXPECT_FALSE(nowhere.sequence);
  EXPECT_THAT(nowhere.error, HasSubstr("no machine 'bulldozer'"));
}

}  // namespace
}  // namespace tandem::planner
