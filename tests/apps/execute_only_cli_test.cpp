// One process per machine, as on a real site: `tandem execute --only MACHINE` for each
// machine's tree, the machines behind their ECUs in `tandem ecu` (one UDP gateway per
// controller onto the same bus), sensing writing its flags to a shared PostgreSQL
// Global Blackboard, and each controller connected as its machine's database role.

#include <libpq-fe.h>

#include <chrono>
#include <regex>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "execute_support.hpp"
#include "tests/support/postgres_server.hpp"

namespace {

using namespace tandem::execute_test;
using tandem::execute_test::tandem;  // the function, not the namespace
using tandem::testing::PostgresServer;
using ::testing::HasSubstr;

std::string value_of(const std::string& uri, const std::string& sql) {
  PGconn* c = PQconnectdb(uri.c_str());
  PGresult* r = PQexec(c, sql.c_str());
  const std::string v =
      PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) > 0 ? PQgetvalue(r, 0, 0) : "";
  PQclear(r);
  PQfinish(c);
  return v;
}

// A site of two machines on a shared database: scenario 6 planned, its permissions set
// up, the ECUs and sensing running behind a gateway per controller.
struct TwoProcessSite {
  explicit TwoProcessSite(const std::string& name)
      : dir(temp_path(name)), db(server.create_database()) {
    EXPECT_EQ(plan_scenario_six(dir).exit_code, 0);
    const CliRun setup = tandem("blackboard setup " + server.uri(db) + " " + dir);
    EXPECT_EQ(setup.exit_code, 0) << setup.output;
    ecu = std::make_unique<TandemProcess>(
        "ecu",
        std::vector<std::string>{"--bus", excavator_bus.ecu, "--bus", truck_bus.ecu, "--speed",
                                 "10", "--blackboard", server.uri(db, "sensing")},
        dir + "/ecu.log");
  }
  // `tandem execute --only machine` in a process of its own, as the machine's role.
  std::unique_ptr<TandemProcess> controller(const std::string& machine, const BusPair& bus,
                                            const std::string& time_limit = "1800") const {
    return std::make_unique<TandemProcess>(
        "execute",
        std::vector<std::string>{dir, "--hal", "can", "--bus", bus.controller, "--only", machine,
                                 "--blackboard", server.uri(db, machine), "--speed", "10",
                                 "--time-limit", time_limit, "-o", dir + "/" + machine + ".json"},
        dir + "/" + machine + ".log");
  }

  PostgresServer server;
  std::string dir, db;
  BusPair excavator_bus, truck_bus;
  std::unique_ptr<TandemProcess> ecu;
};

// Scenario 6 as two controllers in two processes: both trees succeed, the soil arrives,
// and the shared audit log has the rehearsal's flag changes in the rehearsal's order.
TEST(ExecuteOnly, ScenarioSixWithAControllerProcessPerMachineOnPostgres) {
  TwoProcessSite site("execute_only_pg");
  ASSERT_TRUE(site.excavator_bus.ok() && site.truck_bus.ok());
  ASSERT_EQ(
      tandem("rehearse " + site.dir + " --no-report -o " + site.dir + "/rehearsal.json").exit_code,
      0);
  const auto excavator = site.controller("excavator", site.excavator_bus);
  const auto truck = site.controller("dump_truck", site.truck_bus);
  const int excavator_code = excavator->wait(), truck_code = truck->wait();
  EXPECT_EQ(site.ecu->stop(), 0);
  const std::string log = read_text(site.dir + "/ecu.log");
  ASSERT_EQ(excavator_code, 0) << read_text(site.dir + "/excavator.log") << log;
  ASSERT_EQ(truck_code, 0) << read_text(site.dir + "/dump_truck.log") << log;
  EXPECT_THAT(read_text(site.dir + "/excavator.log"), HasSubstr("tree excavator: SUCCESS"));
  EXPECT_THAT(read_text(site.dir + "/dump_truck.log"), HasSubstr("tree dump_truck: SUCCESS"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("soil at dumping_site: ([0-9.]+) m3"))) << log;
  EXPECT_GT(std::stod(m[1]), 0.5);
  EXPECT_EQ(accepted_changes(read_json(site.dir + "/dump_truck.json")),
            accepted_changes(read_json(site.dir + "/rehearsal.json")));
  // Each wrote as itself: sensing's flags by the sensing role, the trees' by theirs.
  EXPECT_EQ(value_of(site.server.uri(site.db),
                     "SELECT count(*) FROM tandem.audit WHERE name LIKE 'SENSING%' AND writer NOT "
                     "IN ('sensing', 'site')"),
            "0");
}

// The truck's controller is killed while the truck drives in: its ECU stops the truck
// within the heartbeat bound and says why, and the excavator's controller, left waiting
// for a truck that will not come, gives up at its time limit without a crash.
TEST(ExecuteOnly, AKilledControllerStopsItsMachine) {
  TwoProcessSite site("execute_only_killed");
  ASSERT_TRUE(site.excavator_bus.ok() && site.truck_bus.ok());
  const auto excavator = site.controller("excavator", site.excavator_bus, "40");
  const auto truck = site.controller("dump_truck", site.truck_bus);
  // Once the truck's tree has written a flag, it is under way.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (value_of(site.server.uri(site.db),
                  "SELECT count(*) FROM tandem.audit WHERE writer = 'dump_truck'") == "0") {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << read_text(site.dir + "/dump_truck.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double killed =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  EXPECT_EQ(truck->stop(SIGKILL), -1);
  std::smatch m;
  const std::regex stopped(
      "dump_truck stopped: no heartbeat from its controller at 0x11 for 0.20 s \\(monotonic "
      "([0-9.]+) s\\)");
  std::string log;
  while (!std::regex_search(log = read_text(site.dir + "/ecu.log"), m, stopped)) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << log;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double gap = std::stod(m[1]) - killed;
  std::cout << "the truck stopped " << gap << " s after its controller was killed\n";
  EXPECT_GT(gap, 0.15);
  EXPECT_LT(gap, 1.0) << "bound 0.2 s; generous for a loaded machine";
  EXPECT_EQ(excavator->wait(), 1);
  EXPECT_THAT(read_text(site.dir + "/excavator.log"), HasSubstr("FAILED: time limit"));
  EXPECT_EQ(site.ecu->stop(), 0);
}

TEST(ExecuteOnly, NeedsASharedBlackboardAndATreeForTheMachine) {
  const std::string dir = temp_path("execute_only_bad");
  ASSERT_EQ(plan_scenario_six(dir).exit_code, 0);
  const BusPair bus;
  const CliRun alone =
      tandem("execute " + dir + " --hal can --bus " + bus.controller + " --only excavator");
  EXPECT_EQ(alone.exit_code, 2) << alone.output;
  EXPECT_THAT(alone.output, HasSubstr("--only excavator needs a shared --blackboard"));
  const CliRun nobody = tandem("execute " + dir + " --hal can --bus " + bus.controller +
                               " --only crane --blackboard " + dir + "/flags.sqlite");
  EXPECT_EQ(nobody.exit_code, 2) << nobody.output;
  EXPECT_THAT(nobody.output, HasSubstr("--only crane: no tree drives it (trees for: "));
  const CliRun twin = tandem("execute " + dir + " --only excavator");
  EXPECT_EQ(twin.exit_code, 2) << twin.output;
  EXPECT_THAT(twin.output, HasSubstr("--bus and --only go with --hal can"));
}

}  // namespace
