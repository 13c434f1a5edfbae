#include "planner/sequence/effect_inference.hpp"

#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_parser.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner {
namespace {

using Predicate = FlagMeaning::Predicate;

const site::Site& site_named(const char* file) {
  static std::map<std::string, site::Site> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, *site::load_site_file(file).site).first;
  return it->second;
}

struct MeaningCase {
  const char* flag;
  const char* description;
  const char* site;
  Predicate predicate;
  const char* machine;
  const char* place;
};

class FlagMeanings : public ::testing::TestWithParam<MeaningCase> {};

TEST_P(FlagMeanings, ReadFromNameAndDescription) {
  const MeaningCase& c = GetParam();
  std::string why;
  const auto m = read_flag_meaning(c.flag, c.description, site_named(c.site), why);
  ASSERT_TRUE(m) << c.flag << ": " << why;
  EXPECT_EQ(m->predicate, c.predicate) << c.flag << " -> " << m->phrase();
  EXPECT_EQ(m->machine, c.machine) << c.flag;
  EXPECT_EQ(m->place, c.place) << c.flag;
}

constexpr const char* kPaper = "assets/sites/paper_site.json";
constexpr const char* kTwo = "assets/sites/two_trucks.json";

INSTANTIATE_TEST_SUITE_P(
    Names, FlagMeanings,
    ::testing::Values(
        MeaningCase{"EXCAVATOR_INITIAL_POSE_FLG", "", kPaper, Predicate::kInitialPose, "excavator",
                    ""},
        MeaningCase{"ZX200_INITIAL_POSE_FLG", "", kPaper, Predicate::kInitialPose, "excavator", ""},
        MeaningCase{"DUMPTRUCK_AT_LOADING_SITE_FLG", "", kPaper, Predicate::kAt, "dump_truck",
                    "loading_site"},
        MeaningCase{"MST110CR_AT_DUMP_SITE_FLG", "", kPaper, Predicate::kAt, "dump_truck",
                    "dumping_site"},
        MeaningCase{"DUMP_TRUCK_ARRIVED_UNLOADING_AREA_FLG", "", kPaper, Predicate::kAt,
                    "dump_truck", "dumping_site"},
        MeaningCase{"FLAG_A", "True when the dump truck has arrived at the dumping site.", kPaper,
                    Predicate::kAt, "dump_truck", "dumping_site"},
        MeaningCase{"EXCAVATOR_AT_POINT_2_FLG",
                    "True when the excavator stands at the second "
                    "excavation point; false otherwise",
                    kPaper, Predicate::kAt, "excavator", "excavation_point_2"},
        MeaningCase{"TRUCK_LOADED_FLG", "", kPaper, Predicate::kLoaded, "dump_truck", ""},
        MeaningCase{"EXCAVATOR_LOADING_DONE_FLG", "", kPaper, Predicate::kLoaded, "dump_truck", ""},
        MeaningCase{"DUMPTRUCK_DUMPED_FLG", "", kPaper, Predicate::kDumped, "dump_truck", ""},
        MeaningCase{"DUMPTRUCK_LEFT_LOADING_SITE_FLG", "", kPaper, Predicate::kLeft, "dump_truck",
                    "loading_site"},
        MeaningCase{"EXCAVATION_DONE_FLG", "", kPaper, Predicate::kExcavated, "excavator", ""},
        MeaningCase{"EXCAVATOR_LEVELED_FLG", "", kPaper, Predicate::kLeveled, "excavator", ""},
        MeaningCase{"DUMPTRUCK_2_AT_LOADING_SITE_FLG", "", kTwo, Predicate::kAt, "dump_truck_2",
                    "loading_site"},
        MeaningCase{"SECOND_TRUCK_LOADED_FLG", "", kTwo, Predicate::kLoaded, "dump_truck_2", ""},
        MeaningCase{"MST110CR_1_DUMPED_FLG", "", kTwo, Predicate::kDumped, "dump_truck_1", ""}),
    [](const ::testing::TestParamInfo<MeaningCase>& p) { return std::string(p.param.flag); });

TEST(FlagMeanings, ParkingOfTruckTwo) {
  std::string why;
  const auto m = read_flag_meaning("TRUCK2_AT_PARKING_2_FLG", "", site_named(kTwo), why);
  ASSERT_TRUE(m) << why;
  EXPECT_EQ(m->place, "parking_2");
}

TEST(FlagMeanings, UnreadableOrAmbiguousSaysWhy) {
  std::string why;
  EXPECT_FALSE(read_flag_meaning("READY_FLG", "True when ready.", site_named(kPaper), why));
  EXPECT_NE(why.find("say no state"), std::string::npos) << why;
  EXPECT_FALSE(read_flag_meaning("TRUCK_LOADED_FLG", "", site_named(kTwo), why));
  EXPECT_NE(why.find("which dump_truck"), std::string::npos) << why;
  EXPECT_FALSE(read_flag_meaning("MST110CR_ARRIVAL_FLG", "", site_named(kPaper), why));
  EXPECT_NE(why.find("names no place"), std::string::npos) << why;
}

TEST(FlagMeanings, TheFalseClauseDoesNotCount) {
  std::string why;
  const auto m = read_flag_meaning(
      "FLAG_B",
      "True when the dump truck is at the loading site; false when it is at the dumping "
      "site.",
      site_named(kPaper), why);
  ASSERT_TRUE(m) << why;
  EXPECT_EQ(m->place, "loading_site");
}

std::vector<std::string> effects_of(const char* plan, const char* flag, FlagMeaning meaning) {
  ParseResult r = parse_action_sequence(plan);
  EXPECT_TRUE(r.sequence);
  std::vector<std::string> out;
  for (const InferredEffect& e : infer_effects(*r.sequence, site_named(kPaper), flag, meaning)) {
    out.push_back(std::to_string(e.step_index + 1) + (e.on_start ? " start " : " done ") +
                  common::to_string(e.effect.value));
  }
  return out;
}

TEST(InferEffects, FollowsTheStateThroughRepeatedCycles) {
  const char* plan =
      "1. move(dump_truck, loading_site)\n"
      "2. excavate_and_release(excavator, mound, dump_truck)\n"
      "3. move(dump_truck, dumping_site)\n"
      "4. dump_soil(dump_truck)\n"
      "5. move(dump_truck, loading_site)\n"
      "6. excavate_and_release(excavator, mound, dump_truck)\n";
  using V = std::vector<std::string>;
  EXPECT_EQ(effects_of(plan, "AT", {Predicate::kAt, "dump_truck", "loading_site"}),
            (V{"1 done true", "3 start false", "5 done true"}));
  EXPECT_EQ(effects_of(plan, "LOADED", {Predicate::kLoaded, "dump_truck", ""}),
            (V{"2 done true", "4 done false", "6 done true"}));
  EXPECT_EQ(effects_of(plan, "DUMPED", {Predicate::kDumped, "dump_truck", ""}),
            (V{"4 done true", "6 start false"}));
  EXPECT_EQ(effects_of(plan, "LEFT", {Predicate::kLeft, "dump_truck", "loading_site"}),
            (V{"3 done true", "5 start false"}));
  EXPECT_EQ(effects_of(plan, "EXC", {Predicate::kExcavated, "excavator", ""}),
            (V{"2 done true", "6 start false", "6 done true"}));
}

TEST(InferEffects, InitialPoseClearsWhenTheExcavatorLeavesIt) {
  using V = std::vector<std::string>;
  EXPECT_EQ(effects_of("1. initial_pose(excavator)\n2. excavate_and_release(excavator, mound, "
                       "temporary_site)\n3. initial_pose(excavator)\n4. level(excavator, "
                       "leveling_area)\n",
                       "P", {Predicate::kInitialPose, "excavator", ""}),
            (V{"1 done true", "2 start false", "3 done true", "4 start false"}));
}

}  // namespace
}  // namespace tandem::planner
