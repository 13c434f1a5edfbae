// The verifier on hand-written plans: each bad plan is caught for its reason, with the
// shortest interleaving that shows it; correct plans pass.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/file_io.hpp"
#include "planner/offline/offline_planner.hpp"
#include "tests/planner/verify/verify_text.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;

constexpr const char* kFlags =
    "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose; False otherwise.\n"
    "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site; False "
    "otherwise.\n";

TEST(ModelChecker, ThePapersFigure3PlanIsSafeAndDeadlockFree) {
  const VerifyReport r = verify_text(
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true\n\n" +
      std::string(kFlags));
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.complete);
  EXPECT_TRUE(of_kind(r, Finding::Kind::kDeadlock).empty());
  EXPECT_TRUE(of_kind(r, Finding::Kind::kSafety).empty());
  // Sensing sees the truck in the zone before it stops: the truck's own arrival flag
  // is not the same state as SENSING_ARRIVAL_FLG.
  EXPECT_TRUE(r.redundant_flags.empty()) << ::testing::PrintToString(r.redundant_flags);
}

// The normalize -> rehearse failure of the coarse model: gated on sensing alone, the
// excavator can release onto a truck that is still driving into its loading pose.
TEST(ModelChecker, ReleasingOnSensedArrivalAloneHitsATruckStillDrivingIn) {
  const VerifyReport r = verify_text(
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "SENSING_ARRIVAL_FLG==true\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n");
  EXPECT_FALSE(r.ok());
  const Finding* hit = nullptr;
  for (const Finding* f : of_kind(r, Finding::Kind::kSafety)) {
    if (f->message.find("releases soil toward dump_truck, which has not stopped at its loading "
                        "pose") != std::string::npos)
      hit = f;
  }
  ASSERT_NE(hit, nullptr);
  ASSERT_GE(hit->counter_example.size(), 3u);
  bool entered = false, sensed = false;
  for (const std::string& line : hit->counter_example) {
    entered = entered || line.find("dump_truck enters loading_site in step 2") != std::string::npos;
    sensed = sensed || line.find("sensing sees SENSING_ARRIVAL_FLG=true") != std::string::npos;
  }
  EXPECT_TRUE(entered && sensed) << ::testing::PrintToString(hit->counter_example);
  // Starting work makes the truck's own gate false while it drives in: under 4.x it is
  // halted in the loading zone, an error, not a warning.
  bool halts = false;
  for (const Finding* f : of_kind(r, Finding::Kind::kInterference)) {
    halts =
        halts || (f->error && f->message.find("halts dump_truck mid-motion") != std::string::npos);
  }
  EXPECT_TRUE(halts);
}

// One plan, two semantics (DESIGN.md "Two semantics"): when the excavator starts work
// under a truck still driving in, 4.x halts the truck in the loading zone, 3.8 lets it
// drive on beside the working excavator. Both are unsafe, for different reasons.
TEST(ModelChecker, TheTreesDialectDecidesWhatAFalsifiedGateDoes) {
  const std::string plan =
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "SENSING_ARRIVAL_FLG==true\n"
      "4. initial_pose(excavator)\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n";
  const auto messages = [](const VerifyReport& r, Finding::Kind kind) {
    std::string out;
    for (const Finding* f : of_kind(r, kind)) out += (f->error ? "E " : "W ") + f->message + "\n";
    return out;
  };
  const VerifyReport v4 = verify_text(plan, paper_site(), GateSemantics::kHalt);
  EXPECT_THAT(messages(v4, Finding::Kind::kInterference), HasSubstr("halts dump_truck mid-motion"));
  EXPECT_THAT(messages(v4, Finding::Kind::kSafety),
              HasSubstr("dump_truck is stopped in loading_site short of its stop"));
  // Under 3.8 nothing halts: only a failed command leaves the truck stopped short.
  VerifyOptions no_failures;
  no_failures.explore_failures = false;
  const VerifyReport v3 = verify_text(plan, paper_site(), GateSemantics::kBlock, no_failures);
  EXPECT_THAT(messages(v3, Finding::Kind::kInterference), ::testing::Not(HasSubstr("E ")));
  EXPECT_THAT(messages(v3, Finding::Kind::kSafety),
              ::testing::Not(HasSubstr("stopped in loading_site")));
  EXPECT_THAT(messages(v3, Finding::Kind::kSafety),
              HasSubstr("dump_truck enters loading_site while excavator is out of its initial "
                        "pose"));
  EXPECT_FALSE(v3.ok());
  EXPECT_FALSE(v4.ok());
}

// A command can fail: the machine stops where it is and its tree ends. The others
// waiting after that is no deadlock, but what they do to the stopped machine is
// checked: an excavator that starts on sensing alone digs over a truck whose drive in
// failed short of its stop.
TEST(ModelChecker, AFailedCommandStopsItsMachineAndWhatFollowsIsChecked) {
  const std::string safe =
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true\n\n" +
      std::string(kFlags);
  VerifyOptions no_failures;
  no_failures.explore_failures = false;
  const VerifyReport with = verify_text(safe, paper_site(), GateSemantics::kBlock);
  const VerifyReport without = verify_text(safe, paper_site(), GateSemantics::kBlock, no_failures);
  EXPECT_TRUE(with.ok());
  EXPECT_TRUE(without.ok());
  EXPECT_GT(with.states, without.states);

  const std::string on_sensing_alone =
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "SENSING_ARRIVAL_FLG==true\n\n" +
      std::string(kFlags);
  const VerifyReport r = verify_text(on_sensing_alone, paper_site(), GateSemantics::kBlock);
  bool after_failure = false;
  for (const Finding* f : of_kind(r, Finding::Kind::kSafety)) {
    if (f->message.find("stopped in loading_site short of its stop") == std::string::npos) continue;
    for (const std::string& line : f->counter_example)
      after_failure = after_failure || line.find("dump_truck fails") != std::string::npos;
  }
  EXPECT_TRUE(after_failure);
  EXPECT_FALSE(r.ok());
}

TEST(ModelChecker, CircularWaitIsADeadlockNamingWhatEachMachineWaitsFor) {
  const VerifyReport r = verify_text(
      "1. initial_pose(excavator) depends_on DUMPTRUCK_AT_LOADING_SITE_FLG==true\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n\n" +
      std::string(kFlags));
  EXPECT_FALSE(r.ok());
  const auto d = of_kind(r, Finding::Kind::kDeadlock);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_THAT(
      d[0]->message,
      HasSubstr("excavator waits at step 1 initial_pose(excavator) for "
                "DUMPTRUCK_AT_LOADING_SITE_FLG==true (DUMPTRUCK_AT_LOADING_SITE_FLG=false)"));
  EXPECT_THAT(d[0]->message, HasSubstr("dump_truck waits at step 2"));
  EXPECT_TRUE(d[0]->counter_example.empty()) << "stuck from the very start";
  EXPECT_EQ(of_kind(r, Finding::Kind::kNeverRuns).size(), 2u);
}

TEST(ModelChecker, TruckLeavingDuringLoadingIsUnsafeWithTheShortestCounterExample) {
  const VerifyReport r = verify_text(
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true\n"
      "4. move(dump_truck, dumping_site) depends_on DUMPTRUCK_AT_LOADING_SITE_FLG==true\n"
      "5. dump_soil(dump_truck)\n\n" +
      std::string(kFlags));
  EXPECT_FALSE(r.ok());
  const auto s = of_kind(r, Finding::Kind::kSafety);
  ASSERT_FALSE(s.empty());
  const Finding* leaves = nullptr;
  for (const Finding* f : s) {
    if (f->message.find("leaves loading_site while excavator is out of its initial pose") !=
        std::string::npos)
      leaves = f;
  }
  ASSERT_NE(leaves, nullptr);
  ASSERT_GE(leaves->counter_example.size(), 2u);
  EXPECT_THAT(leaves->counter_example.back(),
              HasSubstr("dump_truck starts step 4 move(dump_truck, dumping_site)"));
  EXPECT_THAT(leaves->counter_example.front(), HasSubstr("1. excavator starts step 1"));
  bool missed = false;
  for (const Finding* f : s) {
    missed = missed ||
             f->message.find("releases soil toward dump_truck, which is not in the loading zone") !=
                 std::string::npos;
  }
  EXPECT_TRUE(missed) << "the truck can leave before the bucket lands";
}

TEST(ModelChecker, AFlagDuplicatingAnotherAndAFlagWithinOneMachineAreRedundant) {
  const VerifyReport r = verify_text(
      "1. level(excavator, leveling_area) on_done EXCAVATOR_LEVELED_FLG=true\n"
      "2. initial_pose(excavator) depends_on EXCAVATOR_LEVELED_FLG==true\n"
      "3. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true on_done "
      "TRUCK_ARRIVED_FLG=true\n"
      "4. excavate_and_release(excavator, mound, dump_truck) depends_on TRUCK_ARRIVED_FLG==true "
      "and "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true\n\n" +
      std::string(kFlags) +
      "EXCAVATOR_LEVELED_FLG: True when the excavator has finished leveling.\n"
      "TRUCK_ARRIVED_FLG: True when the dump truck is at the loading site.\n");
  // The two arrival flags are one state: one of them is redundant (the other stays).
  EXPECT_TRUE(r.ok());
  EXPECT_THAT(r.redundant_flags, ::testing::Contains("EXCAVATOR_LEVELED_FLG"));
  const auto count = [&](const char* flag) {
    return std::count(r.redundant_flags.begin(), r.redundant_flags.end(), flag);
  };
  EXPECT_EQ(count("TRUCK_ARRIVED_FLG") + count("DUMPTRUCK_AT_LOADING_SITE_FLG"), 1);
  bool self = false;
  for (const Finding* f : of_kind(r, Finding::Kind::kRedundantFlag)) {
    self = self || f->message.find("EXCAVATOR_LEVELED_FLG only orders steps of excavator") !=
                       std::string::npos;
  }
  EXPECT_TRUE(self);
}

TEST(ModelChecker, AGateItsOwnStepFalsifiesIsARace) {
  // The authors' excavator gate: load only while the bed reads empty. The load the
  // step itself drops makes SENSING_LOADED_FLG true before the step ends.
  const VerifyReport r = verify_text(
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_LOADED_FLG==false\n\n" +
      std::string(kFlags));
  const auto races = of_kind(r, Finding::Kind::kRace);
  ASSERT_EQ(races.size(), 1u);
  EXPECT_EQ(races[0]->step, 3);
  EXPECT_THAT(races[0]->message, HasSubstr("falsifies its own gate"));
  EXPECT_THAT(races[0]->counter_example.back(), HasSubstr("acts in step 3"));
  EXPECT_THAT(races[0]->counter_example.back(), HasSubstr("SENSING_LOADED_FLG=true"));
}

TEST(ModelChecker, AFlagReadButNeverSetIsAnError) {
  // A tree (or a model built by hand) can gate on a flag nothing writes.
  PlanModel model;
  ModelStep wait;
  wait.number = 1;
  wait.label = "move(dump_truck, loading_site)";
  wait.machine = "dump_truck";
  wait.skill = ModelSkill::kMove;
  wait.place = "loading_site";
  wait.gate = FlagExpr{FlagExpr::Kind::kFlag, "GO_FLG", true, true, {}, {}};
  model.steps.push_back(wait);
  const VerifyReport r = verify_model(model, paper_site());
  EXPECT_FALSE(r.ok());
  const auto never = of_kind(r, Finding::Kind::kFlagNeverSet);
  ASSERT_EQ(never.size(), 1u);
  EXPECT_EQ(never[0]->flag, "GO_FLG");
  EXPECT_FALSE(of_kind(r, Finding::Kind::kDeadlock).empty());
}

TEST(ModelChecker, DumpingAKnownEmptyTruckIsUnsafe) {
  const VerifyReport r = verify_text(
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true\n"
      "4. initial_pose(excavator)\n"
      "5. move(dump_truck, dumping_site) depends_on SENSING_LOADED_FLG==true and "
      "EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "6. dump_soil(dump_truck)\n"
      "7. dump_soil(dump_truck)\n\n" +
      std::string(kFlags));
  bool empty = false;
  for (const Finding* f : of_kind(r, Finding::Kind::kSafety)) {
    empty = empty || f->message == "dump_truck dumps while empty (step 7)";
  }
  EXPECT_TRUE(empty);
}

// Scenarios 7 and 10 were where the verifier first found defects in the offline
// planner (a truck could leave before its bed was leveled; a stale LEFT flag let the
// second truck in out of turn, and then the three machines deadlocked).
// Found by the differential test (bench --mutants, scenario 7, steps 3 and 4 swapped):
// leveling the bed before the load is in it verified, and on the twin the bucket hit
// the bed's wall and the trees deadlocked.
TEST(ModelChecker, LevelingABedBeforeItIsLoadedIsUnsafe) {
  const std::string load =
      "excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true\n";
  const std::string level =
      "level(excavator, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true\n";
  const auto plan = [&](const std::string& third, const std::string& fourth) {
    return "1. initial_pose(excavator)\n"
           "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
           "3. " +
           third + "4. " + fourth + "5. initial_pose(excavator)\n\n" + kFlags;
  };
  const auto safety = [&](const std::string& text) {
    const VerifyReport r = verify_text(text);
    std::string out;
    for (const Finding* f : of_kind(r, Finding::Kind::kSafety)) out += f->message + "\n";
    return out;
  };
  EXPECT_EQ(safety(plan(load, level)), "");
  EXPECT_THAT(safety(plan(level, load)),
              HasSubstr("excavator levels the bed of dump_truck, which no step has loaded"));
}

TEST(ModelChecker, OfflinePlansOfThePapersScenariosVerify) {
  const site::Site two = *site::load_site_file("assets/sites/two_trucks.json").site;
  // The paper's Table III instructions (scenarios 1-10).
  const std::vector<std::pair<const char*, const site::Site*>> cases = {
      {"Excavate once and load the soil at the temporary site.", &paper_site()},
      {"Perform three excavation actions with the excavator.", &paper_site()},
      {"Excavate once and return to the initial pose; afterward, move to another excavation point "
       "and repeat "
       "the same sequence once.",
       &paper_site()},
      {"The dump truck dumps the soil at its current location.", &paper_site()},
      {"The dump truck dumps the soil at the dumping site, then moves to the loading point.",
       &paper_site()},
      {"Excavate the soil once and transport it to the dumping site using a dump truck.",
       &paper_site()},
      {"Repeat the excavation and dumping sequence twice using the same excavator\xE2\x80\x93"
       "dump truck pair.",
       &paper_site()},
      {"Load soil onto each of the two dump trucks once and transport it.", &two},
      {"Use two dump trucks to excavate and transport soil a total of four times. Load soil onto "
       "each dump truck "
       "twice per trip.",
       &two}};
  for (const auto& [instruction, site] : cases) {
    const OfflinePlan plan = plan_offline(instruction, *site);
    ASSERT_TRUE(plan.sequence) << instruction;
    PlanCheck check = check_plan(*plan.sequence, *site);
    std::vector<common::Diagnostic> diagnostics;
    const VerifyReport r =
        verify_model(model_of_plan(check.explicit_sequence, *site, "", diagnostics), *site);
    for (const Finding& f : r.findings) {
      EXPECT_FALSE(f.error) << instruction << ": " << f.message << "\n  "
                            << ::testing::PrintToString(f.counter_example);
    }
    EXPECT_TRUE(r.complete);
  }
}

TEST(ModelChecker, SafetyRulesComeFromTheSiteFile) {
  auto text = common::read_text_file("assets/sites/two_trucks.json");
  ASSERT_TRUE(text);
  auto with_safety = [&](const std::string& member) {
    std::string t = *text;
    t.insert(t.rfind('}'), ", \"safety\": " + member + "\n");
    site::SiteLoadResult r = site::parse_site(t, "two_trucks.json");
    EXPECT_TRUE(r.site) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return *r.site;
  };
  const std::string plan =
      "1. move(dump_truck_1, dumping_site)\n2. move(dump_truck_2, dumping_site)\n3. "
      "dump_soil(dump_truck_1)\n"
      "4. dump_soil(dump_truck_1)\n";
  auto safety_messages = [&](const site::Site& site) {
    std::vector<std::string> out;
    for (const Finding& f : verify_text(plan, site).findings) {
      if (f.kind == Finding::Kind::kSafety) out.push_back(f.message);
    }
    return out;
  };
  const site::Site strict = with_safety("{\"exclusive_places\": [\"dumping_site\"]}");
  EXPECT_THAT(
      safety_messages(strict),
      ::testing::UnorderedElementsAre("dump_truck_1 and dump_truck_2 are in dumping_site at once",
                                      "dump_truck_1 dumps while empty (step 4)"));
  const site::Site lax = with_safety("{\"dump_needs_load\": false}");
  EXPECT_THAT(safety_messages(lax), ::testing::ElementsAre("dump_truck_1 and dump_truck_2 are in "
                                                           "dumping_site at once"))
      << "dumping sites are exclusive by default";
  const site::Site loading_only =
      with_safety("{\"dump_needs_load\": false, \"exclusive_places\": [\"loading_site\"]}");
  EXPECT_THAT(safety_messages(loading_only), ::testing::IsEmpty());

  std::string t = *text;
  t.insert(t.rfind('}'), ", \"safety\": {\"exclusive_places\": [\"moon\"]}\n");
  const site::SiteLoadResult bad = site::parse_site(t, "two_trucks.json");
  EXPECT_FALSE(bad.site);
  bool named = false;
  for (const auto& d : bad.diagnostics)
    named = named || (d.pointer == "/safety/exclusive_places/0");
  EXPECT_TRUE(named);
}

// Where the site lets machines reset default flags, a reset is planned and checked, and
// the verifier says that it races with sensing.
TEST(ModelChecker, AResetOfASensingFlagRacesWithSensing) {
  site::Site lenient = paper_site();
  lenient.machines_reset_default_flags = true;
  const VerifyReport r =
      verify_text("1. move(dump_truck, loading_site) on_done SENSING_LOADED_FLG=false\n", lenient);
  bool said = false;
  for (const Finding& f : r.findings) {
    if (f.kind != Finding::Kind::kRace) continue;
    EXPECT_FALSE(f.error);
    EXPECT_THAT(f.message, HasSubstr("step 1 (dump_truck) writes SENSING_LOADED_FLG=false, which "
                                     "sensing also writes"));
    said = true;
  }
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace tandem::planner
