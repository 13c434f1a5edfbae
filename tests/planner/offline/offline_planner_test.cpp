#include "planner/offline/offline_planner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/compile/bt_compiler.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "site/site_loader.hpp"
#include "tests/planner/site_files.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;

struct Scenario {
  const char* name;
  const char* instruction;
  const char* site;
  std::vector<std::string> skills;  // "machine:skill" per step, in order
};

class PaperScenarios : public ::testing::TestWithParam<Scenario> {};

// Plans, validates without errors and compiles in both dialects.
TEST_P(PaperScenarios, PlanValidateCompile) {
  const Scenario& s = GetParam();
  const site::Site& site = site_named(s.site);
  OfflinePlan plan = plan_offline(s.instruction, site);
  ASSERT_TRUE(plan.sequence) << (plan.diagnostics.empty() ? "" : plan.diagnostics[0].message);
  const std::string text = print_action_sequence(*plan.sequence);
  PlanCheck check = check_plan(*plan.sequence, site);
  for (const auto& d : check.diagnostics) {
    EXPECT_NE(d.severity, common::Severity::kError) << d.format() << "\n" << text;
  }
  EXPECT_TRUE(check.inferred.empty()) << "effects must be explicit:\n" << text;
  std::vector<std::string> skills;
  for (const Step& step : plan.sequence->steps) skills.push_back(step.machine() + ":" + step.skill);
  EXPECT_EQ(skills, s.skills) << text;
  for (TreeDialect d : {TreeDialect::kBtcpp4, TreeDialect::kRos2Tms}) {
    CompileOptions options;
    options.dialect = d;
    CompileResult compiled = compile_trees(*plan.sequence, site, options);
    for (const auto& diag : compiled.diagnostics) ADD_FAILURE() << diag.format() << "\n" << text;
  }
}

constexpr const char* kPaper = "assets/sites/paper_site.json";
constexpr const char* kTwo = "assets/sites/two_trucks.json";

INSTANTIATE_TEST_SUITE_P(
    TableIII, PaperScenarios,
    ::testing::Values(
        Scenario{"s1",
                 "Excavate once and load the soil at the temporary site.",
                 kPaper,
                 {"excavator:excavate_and_release"}},
        Scenario{"s2",
                 "Perform three excavation actions with the excavator.",
                 kPaper,
                 {"excavator:excavate_and_release", "excavator:excavate_and_release",
                  "excavator:excavate_and_release"}},
        Scenario{"s3",
                 "Excavate once and return to the initial pose; afterward, move to another "
                 "excavation point and repeat the same sequence once.",
                 kPaper,
                 {"excavator:excavate_and_release", "excavator:initial_pose", "excavator:move",
                  "excavator:excavate_and_release", "excavator:initial_pose"}},
        Scenario{"s4",
                 "The dump truck dumps the soil at its current location.",
                 kPaper,
                 {"dump_truck:dump_soil"}},
        Scenario{"s5",
                 "The dump truck dumps the soil at the dumping site, then moves to the "
                 "loading point.",
                 kPaper,
                 {"dump_truck:move", "dump_truck:dump_soil", "dump_truck:move"}},
        Scenario{"s6",
                 "Excavate the soil once and transport it to the dumping site using a dump "
                 "truck.",
                 kPaper,
                 {"excavator:initial_pose", "dump_truck:move", "excavator:excavate_and_release",
                  "excavator:initial_pose", "dump_truck:move", "dump_truck:dump_soil"}},
        Scenario{"s7",
                 "Load soil onto the dump truck, level the soil on its bed, and then move "
                 "it to the dumping site to unload.",
                 kPaper,
                 // Leveling straight after the load: the truck may leave only after it.
                 {"excavator:initial_pose", "dump_truck:move", "excavator:excavate_and_release",
                  "excavator:level", "excavator:initial_pose", "dump_truck:move",
                  "dump_truck:dump_soil"}},
        Scenario{"s8",
                 "Repeat the excavation and dumping sequence twice using the same "
                 "excavator\xE2\x80\x93"
                 "dump truck pair.",
                 kPaper,
                 {"excavator:initial_pose", "dump_truck:move", "excavator:excavate_and_release",
                  "excavator:initial_pose", "dump_truck:move", "dump_truck:dump_soil",
                  "dump_truck:move", "excavator:excavate_and_release", "excavator:initial_pose",
                  "dump_truck:move", "dump_truck:dump_soil"}},
        Scenario{"s9",
                 "Load soil onto each of the two dump trucks once and transport it.",
                 kTwo,
                 {"excavator:initial_pose", "dump_truck_1:move", "excavator:excavate_and_release",
                  "excavator:initial_pose", "dump_truck_1:move", "dump_truck_1:dump_soil",
                  "dump_truck_2:move", "excavator:excavate_and_release", "excavator:initial_pose",
                  // dump_truck_1 makes way at the dumping site before dump_truck_2 comes.
                  "dump_truck_1:move", "dump_truck_2:move", "dump_truck_2:dump_soil"}},
        Scenario{"s10",
                 "Use two dump trucks to excavate and transport soil a total of four times. Load "
                 "soil onto each dump truck twice per trip.",
                 kTwo,
                 {"excavator:initial_pose", "dump_truck_1:move", "excavator:excavate_and_release",
                  "excavator:excavate_and_release", "excavator:initial_pose", "dump_truck_1:move",
                  "dump_truck_1:dump_soil", "dump_truck_2:move", "excavator:excavate_and_release",
                  "excavator:excavate_and_release",
                  // Each truck makes way at the dumping site (to its parking place)
                  // before the other comes, and queues there for its next turn.
                  "excavator:initial_pose", "dump_truck_1:move", "dump_truck_2:move",
                  "dump_truck_2:dump_soil", "dump_truck_1:move", "excavator:excavate_and_release",
                  "excavator:excavate_and_release", "excavator:initial_pose", "dump_truck_2:move",
                  "dump_truck_1:move", "dump_truck_1:dump_soil", "dump_truck_2:move",
                  "excavator:excavate_and_release", "excavator:excavate_and_release",
                  "excavator:initial_pose", "dump_truck_1:move", "dump_truck_2:move",
                  "dump_truck_2:dump_soil"}}),
    [](const auto& p) { return std::string(p.param.name); });

// Phrasings not used while writing the planner.
INSTANTIATE_TEST_SUITE_P(
    Paraphrases, PaperScenarios,
    ::testing::Values(
        Scenario{"dig_and_haul",
                 "Dig once and haul the soil to the dump site with the truck.",
                 kPaper,
                 {"excavator:initial_pose", "dump_truck:move", "excavator:excavate_and_release",
                  "excavator:initial_pose", "dump_truck:move", "dump_truck:dump_soil"}},
        Scenario{"unload_then_go",
                 "The carrier unloads at the unloading area and then goes to the loading zone.",
                 kPaper,
                 {"dump_truck:move", "dump_truck:dump_soil", "dump_truck:move"}},
        Scenario{"flatten", "Flatten the leveling area.", kPaper, {"excavator:level"}},
        Scenario{"gather", "Gather the soil at the soil pile.", kPaper, {"excavator:gather"}},
        Scenario{"both_trucks",
                 "Load both trucks once and haul the soil to the dumping area.",
                 kTwo,
                 {"excavator:initial_pose", "dump_truck_1:move", "excavator:excavate_and_release",
                  "excavator:initial_pose", "dump_truck_1:move", "dump_truck_1:dump_soil",
                  "dump_truck_2:move", "excavator:excavate_and_release", "excavator:initial_pose",
                  // dump_truck_1 makes way at the dumping site before dump_truck_2 comes.
                  "dump_truck_1:move", "dump_truck_2:move", "dump_truck_2:dump_soil"}},
        Scenario{"after_that",
                 "Dig once and put it at the temporary storage. After that, return to the initial "
                 "position.",
                 kPaper,
                 {"excavator:excavate_and_release", "excavator:initial_pose"}},
        Scenario{"second_truck",
                 "Load the second dump truck once and carry it to the dumping site.",
                 kTwo,
                 {"excavator:initial_pose", "dump_truck_2:move", "excavator:excavate_and_release",
                  "excavator:initial_pose", "dump_truck_2:move", "dump_truck_2:dump_soil"}}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(OfflinePlanner, WhichTruckIsNotGuessed) {
  OfflinePlan plan = plan_offline("Load soil onto the truck and transport it.", site_named(kTwo));
  ASSERT_FALSE(plan.sequence);
  EXPECT_THAT(plan.diagnostics[0].message, HasSubstr("does not say which dump truck"));
}

TEST(OfflinePlanner, UnknownWordsAreQuoted) {
  OfflinePlan plan = plan_offline("Excavate the soil and teleport it to Mars.", site_named(kPaper));
  ASSERT_FALSE(plan.sequence);
  ASSERT_FALSE(plan.diagnostics.empty());
  EXPECT_THAT(plan.diagnostics[0].message, HasSubstr("'teleport', 'mars'"));
}

// A destination cut off by the end of its clause ("to the." and then a stray fragment)
// is refused with the words, not planned to the site's default dumping place.
TEST(OfflinePlanner, ADestinationWithNothingAfterItIsRefused) {
  for (const char* instruction :
       {"Load the dump truck and send it to the.", "Load the dump truck and send it to the; area.",
        "Load the dump truck and drive it into."}) {
    const OfflinePlan plan = plan_offline(instruction, site_named(kPaper));
    EXPECT_FALSE(plan.sequence) << instruction;
    ASSERT_FALSE(plan.diagnostics.empty()) << instruction;
    EXPECT_THAT(plan.diagnostics[0].message, HasSubstr("could not place the word")) << instruction;
  }
  EXPECT_TRUE(
      plan_offline("Load the dump truck and send it to the dumping site.", site_named(kPaper))
          .sequence);
}

// Readings found by the third held-out part (session 19), each as a general rule.
TEST(OfflinePlanner, ReadingsOfTheThirdHeldOutPart) {
  struct Case {
    const char* site;
    const char* instruction;
    const char* understood;  ///< a line of what was understood, or the refusal's words
    bool refused = false;
  };
  const Case cases[] = {
      // A negative count is refused by name, not read as its digits.
      {kPaper, "Load the truck with -2 buckets and send it to the dumping site.",
       "'-2' (a count cannot be negative)", true},
      // A participle that only counts trips belongs to the clause before it.
      {kPaper, "Haul four buckets of soil with the truck, making two runs.",
       "dump_truck: 2 trips; trip 1: 2 buckets"},
      // "twice" repeats a carry; "in two trips" splits its total.
      {kPaper, "Send two buckets to the dumping site twice.",
       "dump_truck: 2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: 2 "
       "buckets"},
      {kPaper, "Carry four buckets to the dumping site in two trips.",
       "dump_truck: 2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: 2 "
       "buckets"},
      // A quantifier after the machines it counts makes each of them do the work.
      {kTwo, "The trucks each take two buckets to the dumping site.",
       "dump_truck_2: 1 trip; trip 1: 2 buckets"},
      // "dump it" after a dig, no truck named: the dug soil, carried where trucks go...
      {kPaper, "Excavate once and dump it at the dumping site.",
       "dump_truck: 1 trip; trip 1: 1 bucket from mound, dumped at dumping_site"},
      // ...and released by the excavator where no truck goes.
      {kPaper, "Scoop up one bucket of dirt and tip it at the temporary storage.",
       "excavator: 1 bucket from mound to temporary_site"},
      // "don't use" a place forbids the place, not the machines.
      {kPaper,
       "Load two buckets onto the truck and send it to the dumping site, but don't use the "
       "temporary site.",
       "dump_truck: 1 trip; trip 1: 2 buckets from mound, dumped at dumping_site"},
      {kPaper, "Don't use the temporary site: put one bucket there.",
       "not to put soil at temporary_site", true},
      // Words of two names of one place make that place; of two places, nothing.
      {kPaper, "Take one bucket from the soil pile to the temporary stock area.",
       "excavator: 1 bucket from mound to temporary_site"},
      {kPaper, "Put a bucket at the temporary dumping site.", "'temporary'", true},
      // A heading that counts buckets is work, not framing to drop: what the truck takes.
      {kPaper, "Two buckets: drive the truck to the dumping site.",
       "dump_truck: 1 trip; trip 1: 2 buckets from mound, dumped at dumping_site"},
      // Politeness around the work.
      {kPaper,
       "If it's not too much trouble, please dig twice and leave the soil at the "
       "temporary storage.",
       "excavator: 2 buckets from mound to temporary_site"},
  };
  for (const Case& c : cases) {
    const OfflinePlan plan = plan_offline(c.instruction, site_named(c.site));
    if (c.refused) {
      EXPECT_FALSE(plan.sequence) << c.instruction;
      ASSERT_FALSE(plan.diagnostics.empty()) << c.instruction;
      EXPECT_THAT(plan.diagnostics[0].message, HasSubstr(c.understood)) << c.instruction;
      continue;
    }
    ASSERT_TRUE(plan.sequence) << c.instruction << ": " << plan.diagnostics[0].message;
    std::string said;
    for (const std::string& line : plan.restatement) said += line + "\n";
    EXPECT_THAT(said, HasSubstr(c.understood)) << c.instruction;
  }
}

// A count of zero is no work to plan (and the reader once divided by it): an error that
// names the count, on both sites.
TEST(OfflinePlanner, ACountOfZeroIsAnErrorThatNamesIt) {
  const struct {
    const char* instruction;
    const char* named;
  } cases[] = {
      {"Excavate the soil three times and transport it in 0 trips.", "0 trips"},
      {"Load the dump truck 4 times, 0 loads per trip, and send it to the dumping site.",
       "0 loads per trip"},
      {"Excavate the soil 0 times and put it at the temporary site.", "0 times"},
  };
  for (const char* site : {kPaper, kTwo}) {
    for (const auto& c : cases) {
      const OfflinePlan plan = plan_offline(c.instruction, site_named(site));
      EXPECT_FALSE(plan.sequence) << c.instruction;
      ASSERT_FALSE(plan.diagnostics.empty()) << c.instruction;
      EXPECT_THAT(plan.diagnostics[0].message, HasSubstr(c.named)) << c.instruction;
      EXPECT_THAT(plan.diagnostics[0].message, HasSubstr("at least one")) << c.instruction;
    }
  }
}

}  // namespace
}  // namespace tandem::planner

#include "tests/planner/scripted_site.hpp"

namespace tandem::planner {
namespace {

// Which place's zone a truck's last finished drive ended in ("" while driving).
std::string truck_place(const hal::ScriptedMachine& m, const site::Site& site,
                        const std::string& start) {
  std::string place = start;
  for (std::size_t i = 0; i < m.received().size(); ++i) {
    const auto* drive = std::get_if<hal::FollowWaypoints>(&m.received()[i].body);
    if (drive == nullptr) continue;
    if (m.status(i + 1).state != hal::CommandState::kSucceeded) return "";
    for (const site::Place& p : site.places) {
      if (site::point_in_polygon(p.zone, {drive->waypoints.back().x, drive->waypoints.back().y})) {
        place = p.name;
      }
    }
  }
  return place;
}

struct RunCase {
  const char* name;
  const char* instruction;
  const char* site;
  int dumps;
  int loads;
};

class PlannedRuns : public ::testing::TestWithParam<RunCase> {};

// Planned, compiled and run on scripted machines with a sensing model that sees a
// truck in the loading zone and the soil in its bed once the bucket has opened.
TEST_P(PlannedRuns, RunToCompletionOnTheExecutor) {
  const site::Site& site = site_named(GetParam().site);
  OfflinePlan plan = plan_offline(GetParam().instruction, site);
  ASSERT_TRUE(plan.sequence);
  CompileResult compiled = compile_trees(*plan.sequence, site);
  ASSERT_FALSE(compiled.trees.empty());
  testing::ScriptedSite run(site, compiled.trees);
  hal::ManualClock& clock = run.clock;
  const hal::ScriptedMachine& zx200 = run.machine("excavator");
  auto& flags = run.flags;
  auto& runner = run.runner;
  std::map<std::string, const hal::ScriptedMachine*> trucks;
  for (const site::Machine* t : site.machines_of_type(site::MachineType::kDumpTruck)) {
    trucks[t->id] = &run.machine(t->id);
  }
  std::map<std::string, int> releases_seen;  // per truck, bucket releases while in the zone
  std::size_t releases_counted = 0;
  while (clock.now() < 2000 && !runner.step()) {
    std::string in_zone;
    for (const auto& [id, m] : trucks) {
      if (truck_place(*m, site, site.find_machine(id)->initial_place) == "loading_site")
        in_zone = id;
    }
    // Count each finished bucket release for the truck then in the zone.
    for (; releases_counted < zx200.received().size(); ++releases_counted) {
      const auto& c = zx200.received()[releases_counted];
      if (!std::holds_alternative<hal::ReleaseBucket>(c.body)) continue;
      if (zx200.status(releases_counted + 1).state == hal::CommandState::kRunning) break;
      if (!in_zone.empty()) ++releases_seen[in_zone];
    }
    run.sense("SENSING_ARRIVAL_FLG", !in_zone.empty());
    if (!in_zone.empty()) {
      // The bed is seen: loaded once a bucket has landed in it since it arrived.
      run.sense("SENSING_LOADED_FLG", releases_seen[in_zone] > 0);
    }
    for (const auto& [id, m] : trucks) {
      if (truck_place(*m, site, site.find_machine(id)->initial_place) != "loading_site") {
        // Gone from the zone: its count starts again on its next visit.
        if (id != in_zone) releases_seen[id] = 0;
      }
    }
    clock.advance(0.1);
  }
  std::string audit;
  for (const executor::AuditEntry& a : flags.audit()) {
    audit += std::to_string(a.sim_time) + " " + a.writer + " " + a.flag + "=" +
             common::to_string(a.value) + (a.accepted ? "" : " REFUSED: " + a.reason) + "\n";
  }
  for (std::size_t i = 0; i < runner.size(); ++i) {
    EXPECT_EQ(runner.result(i), executor::NodeStatus::kSuccess) << runner.machine(i) << "\n"
                                                                << audit;
  }
  int dumps = 0, loads = 0;
  for (const auto& [id, m] : trucks) {
    for (const hal::Command& c : m->received()) {
      const auto* v = std::get_if<hal::SetVesselAngle>(&c.body);
      dumps += v != nullptr && v->angle > 0;
    }
  }
  for (const hal::Command& c : zx200.received())
    loads += std::holds_alternative<hal::ReleaseBucket>(c.body);
  EXPECT_EQ(dumps, GetParam().dumps);
  EXPECT_EQ(loads, GetParam().loads);
  // The loading-site flags of the two trucks never say both are there.
  bool one_there = false, two_there = false;
  for (const executor::AuditEntry& a : flags.audit()) {
    if (a.flag == "DUMPTRUCK_1_AT_LOADING_SITE_FLG") one_there = a.value == common::FlagValue{true};
    if (a.flag == "DUMPTRUCK_2_AT_LOADING_SITE_FLG") two_there = a.value == common::FlagValue{true};
    EXPECT_FALSE(one_there && two_there);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, PlannedRuns,
    ::testing::Values(
        RunCase{"s6",
                "Excavate the soil once and transport it to the dumping site using a dump truck.",
                kPaper, 1, 1},
        RunCase{"s8",
                "Repeat the excavation and dumping sequence twice using the same "
                "excavator and dump truck pair.",
                kPaper, 2, 2},
        RunCase{"s9", "Load soil onto each of the two dump trucks once and transport it.", kTwo, 2,
                2},
        RunCase{"s10",
                "Use two dump trucks to excavate and transport soil a total of four times. Load "
                "soil onto each dump truck twice per trip.",
                kTwo, 4, 8}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace tandem::planner
