// One process per machine, as on a real site: `tandem execute --only MACHINE` for each
// machine's tree, the machines behind their ECUs in `tandem ecu` (one UDP gateway per
// controller onto the same bus), sensing writing its flags to a shared PostgreSQL
// Global Blackboard, and each controller connected as its machine's database role.

#include <libpq-fe.h>
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <regex>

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

// Waits (on the server's notifications, up to `timeout_s`) until `writer` has written a
// flag; whether it did.
bool notified_of_a_write_by(const std::string& uri, const std::string& writer, double timeout_s) {
  PGconn* c = PQconnectdb(uri.c_str());
  PQclear(PQexec(c, "LISTEN tandem_flags"));
  const std::string already = "SELECT count(*) FROM tandem.audit WHERE writer = '" + writer + "'";
  PGresult* r = PQexec(c, already.c_str());
  bool seen = PQresultStatus(r) == PGRES_TUPLES_OK && std::string(PQgetvalue(r, 0, 0)) != "0";
  PQclear(r);
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  while (!seen && std::chrono::steady_clock::now() < until) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    pollfd p{PQsocket(c), POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::max<long>(left.count(), 1))) <= 0) break;
    PQconsumeInput(c);
    while (PGnotify* n = PQnotifies(c)) {
      const nlohmann::json j = nlohmann::json::parse(n->extra, nullptr, false);
      seen = seen || (j.is_object() && j.value("writer", "") == writer);
      PQfreemem(n);
    }
  }
  PQfinish(c);
  return seen;
}

// The text of `path` once a line matching `line` is in it, waiting on the file's
// changes (inotify) up to `timeout_s`; what it holds then, matched or not.
std::string wait_for_line(const std::string& path, const std::regex& line, double timeout_s) {
  const int fd = inotify_init1(IN_NONBLOCK);
  inotify_add_watch(fd, path.c_str(), IN_MODIFY);
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  std::string text = read_text(path);
  while (!std::regex_search(text, line) && std::chrono::steady_clock::now() < until) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::max<long>(left.count(), 1))) > 0) {
      char events[4096];
      while (::read(fd, events, sizeof events) > 0) {
      }
    }
    text = read_text(path);
  }
  ::close(fd);
  return text;
}

// The values each tree's flag went through, in order (a write that leaves the value as
// it was is not a change). Trees in separate processes on the wall clock write at their
// own moments, and a reactive gate that flickers restarts its step (its on_start writes
// again), but what each flag went through is the plan's.
std::map<std::string, std::vector<std::string>> tree_flag_values(const nlohmann::json& result) {
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& f : result.at("flag_changes")) {
    const std::string writer = f.at("writer").get<std::string>();
    if (!f.at("accepted").get<bool>() || writer == "sensing" || writer == "site") continue;
    std::vector<std::string>& values = out[f.at("flag").get<std::string>()];
    const std::string value = f.at("value").get<std::string>();
    if (values.empty() || values.back() != value) values.push_back(value);
  }
  return out;
}

// A plan run one process per machine on a shared database: planned, its permissions
// set up, the ECUs and sensing running behind a gateway per controller.
struct ProcessPerMachine {
  ProcessPerMachine(const std::string& name, const std::string& instruction,
                    const std::string& site_file, const std::vector<std::string>& machine_ids)
      : dir(temp_path(name)), site(site_file), db(server.create_database()), machines(machine_ids) {
    const CliRun plan = tandem("plan \"" + instruction + "\" --site " + site + " -o " + dir);
    EXPECT_EQ(plan.exit_code, 0) << plan.output;
    const CliRun setup =
        tandem("blackboard setup " + server.uri(db) + " --site " + site + " " + dir);
    EXPECT_EQ(setup.exit_code, 0) << setup.output;
    std::vector<std::string> args = {"--site", site};
    for (std::size_t k = 0; k < machines.size(); ++k) {
      buses.emplace_back();
      args.insert(args.end(), {"--bus", buses.back().ecu});
    }
    args.insert(args.end(), {"--speed", "10", "--blackboard", server.uri(db, "sensing")});
    ecu = std::make_unique<TandemProcess>("ecu", args, dir + "/ecu.log");
  }
  [[nodiscard]] bool ok() const {
    return std::all_of(buses.begin(), buses.end(), [](const BusPair& b) { return b.ok(); });
  }
  // `tandem execute --only` for machine k in a process of its own, as the machine's role.
  std::unique_ptr<TandemProcess> controller(std::size_t k,
                                            const std::string& time_limit = "1800") const {
    const std::string& machine = machines[k];
    return std::make_unique<TandemProcess>(
        "execute",
        std::vector<std::string>{dir, "--site", site, "--hal", "can", "--bus", buses[k].controller,
                                 "--only", machine, "--blackboard", server.uri(db, machine),
                                 "--speed", "10", "--time-limit", time_limit, "-o",
                                 dir + "/" + machine + ".json"},
        dir + "/" + machine + ".log");
  }

  PostgresServer server;
  std::string dir, site, db;
  std::vector<std::string> machines;
  std::vector<BusPair> buses;
  std::unique_ptr<TandemProcess> ecu;
};

constexpr const char* kScenarioSix =
    "Excavate the soil once and transport it to the dumping site using a dump truck.";

// Every controller's tree succeeds, the soil arrives, and each tree's flags go through
// the rehearsal's values in the rehearsal's order.
void runs_as_rehearsed(ProcessPerMachine& p, double min_delivered_m3) {
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(tandem("rehearse " + p.dir + " --site " + p.site + " --no-report -o " + p.dir +
                   "/rehearsal.json")
                .exit_code,
            0);
  std::vector<std::unique_ptr<TandemProcess>> controllers;
  for (std::size_t k = 0; k < p.machines.size(); ++k) controllers.push_back(p.controller(k));
  std::vector<int> codes;
  for (const auto& c : controllers) codes.push_back(c->wait());
  EXPECT_EQ(p.ecu->stop(), 0);
  const std::string log = read_text(p.dir + "/ecu.log");
  for (std::size_t k = 0; k < p.machines.size(); ++k) {
    const std::string out = read_text(p.dir + "/" + p.machines[k] + ".log");
    ASSERT_EQ(codes[k], 0) << out << log;
    EXPECT_THAT(out, HasSubstr("tree " + p.machines[k] + ": SUCCESS"));
  }
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("soil at dumping_site: ([0-9.]+) m3"))) << log;
  EXPECT_GT(std::stod(m[1]), min_delivered_m3);
  EXPECT_EQ(tree_flag_values(read_json(p.dir + "/" + p.machines.back() + ".json")),
            tree_flag_values(read_json(p.dir + "/rehearsal.json")));
  // Each wrote as itself: sensing's flags by the sensing role, the trees' by theirs.
  EXPECT_EQ(value_of(p.server.uri(p.db),
                     "SELECT count(*) FROM tandem.audit WHERE name LIKE 'SENSING%' AND writer NOT "
                     "IN ('sensing', 'site')"),
            "0");
}

TEST(ExecuteOnly, ScenarioSixWithAControllerProcessPerMachineOnPostgres) {
  ProcessPerMachine p("execute_only_6", kScenarioSix, "assets/sites/paper_site.json",
                      {"excavator", "dump_truck"});
  runs_as_rehearsed(p, 0.5);
}

// The paper's scenario 10: two trucks, four trips, three controller processes.
TEST(ExecuteOnly, ScenarioTenWithThreeControllerProcessesOnPostgres) {
  ProcessPerMachine p("execute_only_10",
                      "Use two dump trucks to excavate and transport soil a total of four times. "
                      "Load soil onto each dump truck twice per trip.",
                      "assets/sites/two_trucks.json",
                      {"excavator", "dump_truck_1", "dump_truck_2"});
  runs_as_rehearsed(p, 4.0);
}

// The truck's controller is killed while the truck drives in: its ECU stops the truck
// within the heartbeat bound and says why, and the excavator's controller, left waiting
// for a truck that will not come, gives up at its time limit without a crash.
TEST(ExecuteOnly, AKilledControllerStopsItsMachine) {
  ProcessPerMachine site("execute_only_killed", kScenarioSix, "assets/sites/paper_site.json",
                         {"excavator", "dump_truck"});
  ASSERT_TRUE(site.ok());
  const auto excavator = site.controller(0, "40");
  const auto truck = site.controller(1);
  // Once the truck's tree has written a flag, it is under way: told by the server's
  // notification of that write.
  ASSERT_TRUE(notified_of_a_write_by(site.server.uri(site.db), "dump_truck", 60))
      << read_text(site.dir + "/dump_truck.log");
  const double killed =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  EXPECT_EQ(truck->stop(SIGKILL), -1);
  std::smatch m;
  const std::regex stopped(
      "dump_truck stopped: no heartbeat from its controller at 0x11 for 0.20 s \\(monotonic "
      "([0-9.]+) s\\)");
  const std::string log = wait_for_line(site.dir + "/ecu.log", stopped, 60);
  ASSERT_TRUE(std::regex_search(log, m, stopped)) << log;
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
