// `tandem execute --hal twin`: the trees on the wall clock (run ten times faster so the
// test takes seconds), against the twin in-process, with the safety interlock.

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

using tandem::cli_test::CliRun;
using tandem::cli_test::tandem;
using ::testing::HasSubstr;

std::string temp_path(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / name).string();
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<std::pair<std::string, std::string>> accepted_changes(const nlohmann::json& result) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : result.at("flag_changes")) {
    if (f.at("accepted").get<bool>())
      out.emplace_back(f.at("flag").get<std::string>(), f.at("value").get<std::string>());
  }
  return out;
}

// The paper's scenario 6 on the wall clock gives the rehearsal's outcome: the same
// flag changes in the same order, the same load delivered; and it reports how well it
// kept its ticks.
TEST(ExecuteCli, TheTwinOnTheWallClockDoesWhatTheRehearsalDoes) {
  const std::string dir = temp_path("execute_s6");
  const CliRun plan = tandem(
      "plan \"Excavate the soil once and transport it to the dumping site using a dump "
      "truck.\" -o " +
      dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  const CliRun rehearsed = tandem("rehearse " + dir + " -o " + dir + "/rehearsal.json");
  ASSERT_EQ(rehearsed.exit_code, 0) << rehearsed.output;
  const CliRun executed =
      tandem("execute " + dir + " --hal twin --speed 10 -o " + dir + "/execution.json");
  ASSERT_EQ(executed.exit_code, 0) << executed.output;
  EXPECT_THAT(executed.output, HasSubstr("SUCCESS: every tree succeeded"));
  EXPECT_THAT(executed.output, HasSubstr("wall clock at 10x"));
  const nlohmann::json r = read_json(dir + "/rehearsal.json"),
                       e = read_json(dir + "/execution.json");
  EXPECT_EQ(accepted_changes(e), accepted_changes(r));
  ASSERT_EQ(e.at("soil").at("loads_per_truck_m3").size(),
            r.at("soil").at("loads_per_truck_m3").size());
  for (const auto& [truck, loads] : r.at("soil").at("loads_per_truck_m3").items()) {
    ASSERT_EQ(e.at("soil").at("loads_per_truck_m3").at(truck).size(), loads.size()) << truck;
    for (std::size_t k = 0; k < loads.size(); ++k)
      EXPECT_NEAR(e.at("soil").at("loads_per_truck_m3").at(truck)[k].get<double>(),
                  loads[k].get<double>(), 0.05);
  }
  EXPECT_GT(e.at("wall_clock").at("ticks").get<int>(), 800);
  EXPECT_NEAR(e.at("sim_time_s").get<double>(), r.at("sim_time_s").get<double>(), 5.0);
}

// A truck that drives into the loading site while the excavator digs: the rehearsal
// records the violation and goes on; execution stops both machines at once and fails.
TEST(ExecuteCli, TheInterlockStopsTheMachinesARuleNames) {
  const std::string plan = temp_path("interlock.txt"), dir = temp_path("interlock");
  std::ofstream(plan) << "1. excavate_and_release(excavator, mound, temporary_site) # Dig.\n"
                         "2. move(dump_truck, loading_site) # Drives in while the excavator "
                         "works.\n";
  ASSERT_EQ(tandem("compile " + plan + " -o " + dir).exit_code, 0);
  const CliRun rehearsed = tandem("rehearse " + dir);
  EXPECT_EQ(rehearsed.exit_code, 1);
  EXPECT_THAT(rehearsed.output, HasSubstr("tree excavator: SUCCESS"));
  const CliRun executed = tandem("execute " + dir + " --speed 10");
  EXPECT_EQ(executed.exit_code, 1) << executed.output;
  EXPECT_THAT(executed.output,
              HasSubstr("interlock: dump_truck drives in loading_site while excavator is out of "
                        "its initial pose; stopped dump_truck, excavator"));
  EXPECT_THAT(executed.output, HasSubstr("tree excavator: RUNNING"));
}

TEST(ExecuteCli, BadOptionsAreUsageErrors) {
  EXPECT_EQ(tandem("execute assets --speed 0").exit_code, 2);
  EXPECT_EQ(tandem("execute assets --hal bogus").exit_code, 2);
  const CliRun none = tandem("execute " + temp_path("no_such_dir"));
  EXPECT_NE(none.exit_code, 0);
}

}  // namespace
