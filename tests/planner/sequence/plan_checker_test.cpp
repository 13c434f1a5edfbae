#include "planner/sequence/plan_checker.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

site::Site load(const char* file) {
  site::SiteLoadResult r = site::load_site_file(file);
  EXPECT_TRUE(r.site);
  return r.site.value_or(site::Site{});
}

const site::Site& paper_site() {
  static const site::Site s = load("assets/sites/paper_site.json");
  return s;
}
const site::Site& two_trucks() {
  static const site::Site s = load("assets/sites/two_trucks.json");
  return s;
}

PlanCheck check(const std::string& text, const site::Site& site = paper_site()) {
  ParseResult r = parse_action_sequence(text, "plan.txt");
  EXPECT_TRUE(r.sequence) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
  return check_plan(r.sequence.value_or(ActionSequence{}), site, "plan.txt");
}

std::vector<std::string> formatted(const PlanCheck& c, common::Severity severity) {
  std::vector<std::string> out;
  for (const auto& d : c.diagnostics) {
    if (d.severity == severity) out.push_back(d.format());
  }
  return out;
}

std::string errors_of(const std::string& text, const site::Site& site = paper_site()) {
  std::string out;
  for (const std::string& e : formatted(check(text, site), common::Severity::kError))
    out += e + "\n";
  return out;
}

TEST(PlanChecker, PaperExampleIsValidAndItsEffectsAreInferred) {
  const PlanCheck c = check(
      "1. initial_pose(excavator) # Return excavator to initial pose.\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true # Move.\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true # Load.\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose; False "
      "otherwise.\n"
      "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site; False "
      "otherwise.\n");
  EXPECT_TRUE(formatted(c, common::Severity::kError).empty());
  // The effects DESIGN.md writes out for this plan, each reported as a warning.
  EXPECT_EQ(print_step(c.explicit_sequence.steps[0]),
            "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true # Return "
            "excavator to initial pose.");
  EXPECT_THAT(print_step(c.explicit_sequence.steps[1]),
              HasSubstr("on_done DUMPTRUCK_AT_LOADING_SITE_FLG=true"));
  EXPECT_THAT(print_step(c.explicit_sequence.steps[2]),
              HasSubstr("on_start EXCAVATOR_INITIAL_POSE_FLG=false #"));
  EXPECT_EQ(c.inferred.size(), 3u);
  const auto warnings = formatted(c, common::Severity::kWarning);
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_THAT(warnings[0], HasSubstr("plan.txt:1:1: warning: inferred on_done "
                                     "EXCAVATOR_INITIAL_POSE_FLG=true"));
  EXPECT_THAT(warnings[2], HasSubstr("plan.txt:3:1: warning: inferred on_start"));
}

TEST(PlanChecker, ExplicitEffectsNeedNoInference) {
  const PlanCheck c = check(
      "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n");
  EXPECT_TRUE(c.diagnostics.empty()) << c.diagnostics[0].format();
  EXPECT_TRUE(c.inferred.empty());
}

TEST(PlanChecker, UnknownSkillWithSuggestion) {
  EXPECT_THAT(errors_of("1. excavate_and_relase(excavator, mound, dump_truck)\n"),
              AllOf(HasSubstr("plan.txt:1:4: error: unknown skill 'excavate_and_relase'"),
                    HasSubstr("did you mean 'excavate_and_release'?")));
}

TEST(PlanChecker, UnknownMachine) {
  EXPECT_THAT(errors_of("1. initial_pose(excavater)\n"),
              AllOf(HasSubstr("1:17: error: unknown machine 'excavater'"),
                    HasSubstr("did you mean 'excavator'?")));
  EXPECT_THAT(errors_of("1. dump_soil(dump_truck_1)\n"),
              HasSubstr("machines on this site: excavator, dump_truck"));
}

TEST(PlanChecker, UnknownPlaceNamesTheSynonym) {
  EXPECT_THAT(errors_of("1. move(dump_truck, loading_point)\n"),
              AllOf(HasSubstr("1:21: error: unknown place 'loading_point' for destination of move"),
                    HasSubstr("'loading_point' is another name for 'loading_site'")));
  EXPECT_THAT(errors_of("1. move(dump_truck, dumpin_site)\n"),
              HasSubstr("did you mean 'dumping_site'?"));
}

TEST(PlanChecker, SkillNotAvailableToTheMachineType) {
  EXPECT_THAT(errors_of("1. dump_soil(excavator)\n"),
              AllOf(HasSubstr("1:4: error: excavator is a excavator and has no skill dump_soil"),
                    HasSubstr("initial_pose(machine)")));
  EXPECT_THAT(errors_of("1. excavate_and_release(dump_truck, mound, dump_truck)\n"),
              HasSubstr("has no skill excavate_and_release; its skills are move(machine, "
                        "destination), dump_soil(machine)"));
}

TEST(PlanChecker, WrongArity) {
  EXPECT_THAT(errors_of("1. excavate_and_release(excavator, mound)\n"),
              HasSubstr("1:4: error: excavate_and_release(machine, excavate_place, "
                        "release_place) takes 3 arguments, found 2"));
  EXPECT_THAT(errors_of("1. dump_soil(dump_truck, dumping_site)\n"),
              HasSubstr("dump_soil(machine) takes 1 argument, found 2"));
  EXPECT_THAT(errors_of("1. initial_pose()\n"), HasSubstr("needs the machine"));
}

TEST(PlanChecker, ArgumentKinds) {
  EXPECT_THAT(errors_of("1. move(dump_truck, excavator)\n"),
              HasSubstr("destination of move must be a place; 'excavator' is a excavator"));
  EXPECT_THAT(errors_of("1. excavate_and_release(excavator, mound, excavator)\n"),
              HasSubstr("must be a place or a dump truck"));
  EXPECT_THAT(errors_of("1. move(machine=dump_truck, place=dumping_site)\n"),
              HasSubstr("argument 2 of move(machine, destination) is destination, not place"));
  // A place of an unusual kind is allowed, with a warning.
  const PlanCheck c = check("1. gather(excavator, dumping_site)\n");
  EXPECT_TRUE(formatted(c, common::Severity::kError).empty());
  EXPECT_THAT(formatted(c, common::Severity::kWarning)[0],
              HasSubstr("unusual gather_place of gather: 'dumping_site' is a dumping_site"));
}

TEST(PlanChecker, FlagReadButNeverWritten) {
  EXPECT_THAT(errors_of("1. move(dump_truck, loading_site) on_done TRUCK_HERE_FLG=true\n"
                        "2. initial_pose(excavator) depends_on TRUCK_HER_FLG==true\n"),
              AllOf(HasSubstr("2:39: error: TRUCK_HER_FLG is read but no step sets it"),
                    HasSubstr("add `on_done TRUCK_HER_FLG=true`")));
}

TEST(PlanChecker, UninterpretableFlagIsAnErrorNotAGuess) {
  const std::string errors = errors_of(
      "1. initial_pose(excavator)\n"
      "2. move(dump_truck, loading_site) depends_on READY_FLG==true\n\n"
      "READY_FLG: True when everything is ready.\n");
  EXPECT_THAT(errors, HasSubstr("READY_FLG is read but no step sets it, and its meaning cannot "
                                "be inferred"));
}

TEST(PlanChecker, InterpretableFlagThatNoStepMakesTrue) {
  EXPECT_THAT(errors_of("1. move(dump_truck, loading_site) depends_on "
                        "DUMPTRUCK_AT_DUMPING_SITE_FLG==true\n"),
              HasSubstr("reads as 'dump_truck is at dumping_site', but no step makes that true"));
}

// A plan's own flags belong to the machines whose steps write them, whatever their
// names; only default (sensing) flags are the site's to give.
TEST(PlanChecker, OnlyDefaultFlagsAreProtected) {
  EXPECT_THAT(errors_of("1. excavate_and_release(excavator, mound, dump_truck) on_done "
                        "SENSING_LOADED_FLG=true\n"),
              HasSubstr("1:63: error: step 1 may not set SENSING_LOADED_FLG: SENSING_LOADED_FLG is "
                        "a default flag owned by 'sensing'; 'excavator' may not write it"));
  EXPECT_EQ(
      errors_of("1. move(dump_truck, loading_site) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"), "");
  EXPECT_EQ(errors_of("1. move(dump_truck_1, loading_site) on_done "
                      "DUMPTRUCK1_AT_LOADING_SITE_FLG=true\n"
                      "2. excavate_and_release(excavator, mound, dump_truck_1) depends_on "
                      "DUMPTRUCK1_AT_LOADING_SITE_FLG==true\n",
                      two_trucks()),
            "");
}

TEST(PlanChecker, StepNumbersMustBeConsecutive) {
  EXPECT_THAT(errors_of("1. initial_pose(excavator)\n3. dump_soil(dump_truck)\n"),
              HasSubstr("2:1: error: step numbers must count 1, 2, 3, ... without gaps: expected "
                        "2, found 3"));
  EXPECT_THAT(errors_of("2. initial_pose(excavator)\n"), HasSubstr("expected 1, found 2"));
}

TEST(PlanChecker, FlagWarnings) {
  const PlanCheck c = check(
      "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true on_done "
      "DUMPTRUCK_DONE_FLG=true\n\n"
      "OTHER_FLG: unused.\n"
      "SENSING_LOADED_FLG: the truck is full.\n");
  EXPECT_TRUE(formatted(c, common::Severity::kError).empty());
  const auto w = formatted(c, common::Severity::kWarning);
  const std::string all = ::testing::PrintToString(w);
  EXPECT_THAT(all, HasSubstr("generated flag EXCAVATOR_INITIAL_POSE_FLG has no description"));
  EXPECT_THAT(all, HasSubstr("DUMPTRUCK_DONE_FLG is set but no step waits on it"));
  EXPECT_THAT(all, HasSubstr("OTHER_FLG is described but no step uses it"));
  EXPECT_THAT(all, HasSubstr("SENSING_LOADED_FLG is a default flag"));
}

TEST(PlanChecker, TwoTruckFlagsResolveByIndex) {
  const PlanCheck c = check(
      "1. move(dump_truck_1, loading_site)\n"
      "2. excavate_and_release(excavator, mound, dump_truck_1) depends_on "
      "DUMPTRUCK_1_AT_LOADING_SITE_FLG==true\n"
      "3. move(dump_truck_1, dumping_site) depends_on EXCAVATOR_LOADED_TRUCK_1_FLG==true\n"
      "4. move(dump_truck_2, loading_site) depends_on DUMPTRUCK_1_AT_LOADING_SITE_FLG==false\n\n"
      "DUMPTRUCK_1_AT_LOADING_SITE_FLG: True when dump truck 1 is at the loading site.\n"
      "EXCAVATOR_LOADED_TRUCK_1_FLG: True when the first dump truck has been loaded.\n",
      two_trucks());
  EXPECT_TRUE(formatted(c, common::Severity::kError).empty())
      << ::testing::PrintToString(formatted(c, common::Severity::kError));
  EXPECT_THAT(print_step(c.explicit_sequence.steps[0]),
              HasSubstr("on_done DUMPTRUCK_1_AT_LOADING_SITE_FLG=true"));
  EXPECT_THAT(print_step(c.explicit_sequence.steps[1]),
              HasSubstr("on_done EXCAVATOR_LOADED_TRUCK_1_FLG=true"));
  EXPECT_THAT(print_step(c.explicit_sequence.steps[2]),
              HasSubstr("on_start DUMPTRUCK_1_AT_LOADING_SITE_FLG=false"));
}

// The flag reads as "dump_truck_1 is loaded": the excavator's load makes it true, so
// the excavator's step sets it, though its name is the truck's.
TEST(PlanChecker, AFlagNamedForAnotherMachineIsSetByTheStepThatMakesItTrue) {
  const PlanCheck c = check(
      "1. excavate_and_release(excavator, mound, dump_truck_1)\n"
      "2. move(dump_truck_1, dumping_site) depends_on TRUCK_1_LOADED_FLG==true\n",
      two_trucks());
  EXPECT_TRUE(formatted(c, common::Severity::kError).empty())
      << ::testing::PrintToString(formatted(c, common::Severity::kError));
  ASSERT_EQ(c.inferred.size(), 1u);
  EXPECT_EQ(c.inferred[0].step_index, 0u);
  EXPECT_EQ(c.inferred[0].effect.flag, "TRUCK_1_LOADED_FLG");
}

TEST(PlanChecker, AmbiguousTruckIsNotGuessed) {
  EXPECT_THAT(errors_of("1. move(dump_truck_1, loading_site)\n"
                        "2. initial_pose(excavator) depends_on TRUCK_AT_LOADING_SITE_FLG==true\n",
                        two_trucks()),
              HasSubstr("it does not say which dump_truck it is about"));
}

TEST(PlanChecker, DiagnosticsAreInTextOrder) {
  const PlanCheck c = check("1. dump_soil(excavator)\n2. move(dump_truck, nowhere)\n");
  ASSERT_EQ(c.diagnostics.size(), 2u);
  EXPECT_EQ(c.diagnostics[0].line, 1);
  EXPECT_EQ(c.diagnostics[1].line, 2);
}

}  // namespace
}  // namespace tandem::planner
