// `tandem execute --hal twin`: the trees on the wall clock (run ten times faster so the
// test takes seconds), against the twin in-process, with the safety interlock.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "execute_support.hpp"

namespace {

using namespace tandem::execute_test;
using tandem::execute_test::tandem;  // the function, not the namespace
using ::testing::HasSubstr;

// Each tree's FileLogger2 log (the format is read back in tests/executor/btlog_test.cpp):
// the header, the tree's XML, and the transitions of a whole run after it.
void expect_btlogs(const std::string& dir, const std::vector<std::string>& machines) {
  for (const std::string& m : machines) {
    const std::string bytes = read_text(dir + "/" + m + ".btlog");
    ASSERT_EQ(bytes.rfind("BTCPP4-FileLogger2", 0), 0u) << m;
    ASSERT_GT(bytes.size(), 19u + 4u);
    const auto u = [&](std::size_t at) {
      return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at]));
    };
    const std::uint32_t xml = u(19) | u(20) << 8 | u(21) << 16 | u(22) << 24;
    const std::size_t transitions = bytes.size() - 23 - xml - 8;
    EXPECT_EQ(transitions % 9, 0u) << m;
    EXPECT_GT(transitions / 9, 10u) << m << ": a whole run has many status changes";
    EXPECT_NE(bytes.find("<root", 23), std::string::npos) << m;
  }
}

// The paper's scenario 6 on the wall clock gives the rehearsal's outcome: the same
// flag changes in the same order, the same load delivered; and it reports how well it
// kept its ticks.
TEST(ExecuteCli, TheTwinOnTheWallClockDoesWhatTheRehearsalDoes) {
  const std::string dir = temp_path("execute_s6");
  const CliRun plan = plan_scenario_six(dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  const CliRun rehearsed = tandem("rehearse " + dir + " -o " + dir + "/rehearsal.json");
  ASSERT_EQ(rehearsed.exit_code, 0) << rehearsed.output;
  const CliRun executed =
      tandem("execute " + dir + " --hal twin --speed 10 --btlog -o " + dir + "/execution.json");
  ASSERT_EQ(executed.exit_code, 0) << executed.output;
  EXPECT_THAT(executed.output, HasSubstr("SUCCESS: every tree succeeded"));
  EXPECT_THAT(executed.output, HasSubstr("wall clock at 10x"));
  expect_btlogs(dir + "/btlog", {"dump_truck", "excavator"});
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
  // Every tick due was either kept or skipped and reported, never made up in a burst.
  // How many are kept is the computer's speed (a benchmark's business, not a test's):
  // under the sanitizers beside other tests a third to a half are skipped.
  const int kept = e.at("wall_clock").at("ticks").get<int>();
  int skipped = 0;
  for (const nlohmann::json& o : e.at("wall_clock").at("overruns"))
    skipped += o.at("skipped").get<int>();
  const double due = e.at("sim_time_s").get<double>() * 10 + 1;
  EXPECT_NEAR(kept + skipped, due, 2.0) << kept << " kept, " << skipped << " skipped";
  // A skipped tick postpones what the trees do next by up to one period (0.1 s).
  EXPECT_NEAR(e.at("sim_time_s").get<double>(), r.at("sim_time_s").get<double>(),
              5.0 + 0.1 * skipped);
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

// Scenario 6 with both machines over UDP-CAN: the twin and sensing behind their ECUs in
// one process (tandem ecu), the trees in another. The soil arrives, and the flags change
// in the rehearsal's order.
TEST(ExecuteCli, ScenarioSixOverUdpCanThroughEcusInAnotherProcess) {
  const std::string dir = temp_path("execute_can");
  ASSERT_EQ(plan_scenario_six(dir).exit_code, 0);
  ASSERT_EQ(tandem("rehearse " + dir + " -o " + dir + "/rehearsal.json").exit_code, 0);
  const BusPair bus;
  ASSERT_TRUE(bus.ok());
  TandemProcess ecu("ecu", {"--bus", bus.ecu, "--speed", "10"}, dir + "/ecu.log");
  const CliRun executed = tandem("execute " + dir + " --hal can --bus " + bus.controller +
                                 " --speed 10 --btlog -o " + dir + "/execution.json");
  EXPECT_EQ(ecu.stop(), 0);
  const std::string log = read_text(dir + "/ecu.log");
  ASSERT_EQ(executed.exit_code, 0) << executed.output << log;
  EXPECT_THAT(executed.output, HasSubstr("SUCCESS: every tree succeeded"));
  expect_btlogs(dir + "/btlog", {"dump_truck", "excavator"});
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("soil at dumping_site: ([0-9.]+) m3"))) << log;
  EXPECT_GT(std::stod(m[1]), 0.5);
  EXPECT_EQ(accepted_changes(read_json(dir + "/execution.json")),
            accepted_changes(read_json(dir + "/rehearsal.json")));
}

// The ECUs fall silent mid-scenario (their process ends at 30 s of the scaled clock):
// the controller loses the link within its bound and the run fails, naming each
// machine lost and why.
TEST(ExecuteCli, ALostLinkFailsTheTreeWithTheReason) {
  const std::string dir = temp_path("execute_lost");
  ASSERT_EQ(plan_scenario_six(dir).exit_code, 0);
  const BusPair bus;
  ASSERT_TRUE(bus.ok());
  TandemProcess ecu("ecu", {"--bus", bus.ecu, "--speed", "10", "--duration", "30"},
                    dir + "/ecu.log");
  const CliRun executed =
      tandem("execute " + dir + " --hal can --speed 10 --bus " + bus.controller);
  EXPECT_EQ(executed.exit_code, 1) << executed.output;
  EXPECT_THAT(executed.output, HasSubstr("FAILED"));
  EXPECT_THAT(executed.output,
              HasSubstr("the link to excavator at 0x20 was lost: no heartbeat for 0.20 s"));
  EXPECT_THAT(executed.output, HasSubstr("the link to dump_truck at 0x21 was lost"));
}

// Sensing dies at 15 s while the excavator waits to dig: its flags go stale 2.3-7.6 s later,
// read as unknown, and the gate that needs SENSING_ARRIVAL_FLG holds the excavator
// back instead of trusting a flag nobody confirms any more.
TEST(ExecuteCli, FlagsOfADeadSensingReadAsUnknown) {
  const std::string dir = temp_path("execute_stale");
  ASSERT_EQ(plan_scenario_six(dir).exit_code, 0);
  const BusPair bus;
  ASSERT_TRUE(bus.ok());
  TandemProcess ecu("ecu", {"--bus", bus.ecu, "--speed", "10", "--sensing-for", "15"},
                    dir + "/ecu.log");
  const CliRun executed = tandem("execute " + dir + " --hal can --speed 10 --time-limit 60 -o " +
                                 dir + "/execution.json --bus " + bus.controller);
  EXPECT_EQ(executed.exit_code, 1) << executed.output;
  EXPECT_THAT(executed.output, HasSubstr("FAILED: time limit"));
  EXPECT_THAT(executed.output, HasSubstr("SENSING_ARRIVAL_FLG reads as unknown"));
  // The load never reached the truck: SENSING_LOADED_FLG never turned true.
  for (const auto& [flag, value] : accepted_changes(read_json(dir + "/execution.json")))
    EXPECT_FALSE(flag == "SENSING_LOADED_FLG" && value == "true");
}

TEST(ExecuteCli, BadOptionsAreUsageErrors) {
  EXPECT_EQ(tandem("execute assets --hal can").exit_code, 2) << "--hal can needs --bus";
  EXPECT_EQ(tandem("execute assets --hal twin --bus udp://127.0.0.1:1").exit_code, 2);
  EXPECT_EQ(tandem("execute assets --speed 0").exit_code, 2);
  EXPECT_EQ(tandem("execute assets --hal bogus").exit_code, 2);
  const CliRun btlog = tandem("execute assets --btlog");
  EXPECT_EQ(btlog.exit_code, 2);
  EXPECT_THAT(btlog.output, HasSubstr("--btlog writes beside result.json: give -o too"));
  const CliRun none = tandem("execute " + temp_path("no_such_dir"));
  EXPECT_NE(none.exit_code, 0);
}

}  // namespace
