// `tandem blackboard setup` and `--blackboard` as a user runs them: a plan rehearsed with
// its flags on a real PostgreSQL server (and in a SQLite file), and the database then
// holding the run's audit log and refusing a machine's role what its tree never writes.

#include <libpq-fe.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_run.hpp"
#include "tests/support/postgres_server.hpp"

namespace tandem {
namespace {

using cli_test::tandem;
using ::testing::HasSubstr;

std::string temp_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

std::string planned(const std::string& name) {
  const std::string out = temp_dir(name);
  const auto plan = tandem(
      "plan \"Excavate the soil once and transport it to the dumping site using a dump truck.\" "
      "-o " +
      out);
  EXPECT_EQ(plan.exit_code, 0) << plan.output;
  return out;
}

std::string value_of(const std::string& uri, const std::string& sql) {
  PGconn* c = PQconnectdb(uri.c_str());
  PGresult* r = PQexec(c, sql.c_str());
  const std::string v = PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) > 0
                            ? PQgetvalue(r, 0, 0)
                            : std::string("error: ") + PQerrorMessage(c);
  PQclear(r);
  PQfinish(c);
  return v;
}

TEST(BlackboardCli, APlanRehearsedWithItsFlagsOnPostgres) {
  testing::PostgresServer server;
  const std::string db = server.create_database();
  const std::string plan = planned("bb_cli_pg");
  const auto setup = tandem("blackboard setup " + server.uri(db) + " " + plan);
  ASSERT_EQ(setup.exit_code, 0) << setup.output;
  EXPECT_THAT(setup.output, HasSubstr("role dump_truck (machine)"));
  EXPECT_THAT(setup.output, HasSubstr("SENSING_LOADED_FLG: written by sensing only"));
  const std::string result = plan + "/pg_result.json";
  const auto run =
      tandem("rehearse " + plan + " --no-report --blackboard " + server.uri(db) + " -o " + result);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("SUCCESS"));
  std::ifstream in(result);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["blackboard"], server.uri(db));
  // The run's writes are the server's audit log (and the seeds before them).
  const std::size_t seeds = std::stoul(
      value_of(server.uri(db), "SELECT count(*) FROM tandem.audit WHERE writer = 'site'"));
  EXPECT_EQ(std::stoul(value_of(server.uri(db), "SELECT count(*) FROM tandem.audit")),
            seeds + j["flag_changes"].size());
  // The truck's role may not write sensing's flag, even by hand.
  EXPECT_EQ(value_of(server.uri(db, "dump_truck"),
                     "SELECT out_refusal FROM tandem.write(NULL, 'SENSING_LOADED_FLG', 'bool', "
                     "'true', 0, 'dump_truck')"),
            "SENSING_LOADED_FLG is a default flag owned by 'sensing'; 'dump_truck' may not "
            "write it");
  // Rehearsing again on flags the first run left set is refused with the reason.
  const auto again = tandem("rehearse " + plan + " --no-report --blackboard " + server.uri(db));
  EXPECT_NE(again.exit_code, 0);
  EXPECT_THAT(again.output, HasSubstr("rehearse against a fresh one"));
}

// Sensing run as a machine's role: the database refuses its first write, and `tandem ecu`
// ends with the reason (exit 1), not a crash.
TEST(BlackboardCli, AnEcuWhoseSensingTheDatabaseRefusesSaysWhy) {
  testing::PostgresServer server;
  const std::string db = server.create_database();
  const std::string plan = planned("bb_cli_ecu");
  ASSERT_EQ(tandem("blackboard setup " + server.uri(db) + " " + plan).exit_code, 0);
  // A truck said to be at the loading site, which sensing will correct at once.
  ASSERT_EQ(value_of(server.uri(db),
                     "UPDATE tandem.flags SET value = 'true' WHERE name = "
                     "'SENSING_ARRIVAL_FLG' RETURNING name"),
            "SENSING_ARRIVAL_FLG");
  const auto ecu = tandem("ecu --bus udp://127.0.0.1:0 --speed 10 --duration 20 --blackboard " +
                          server.uri(db, "dump_truck"));
  EXPECT_EQ(ecu.exit_code, 1) << ecu.output;
  EXPECT_THAT(ecu.output, HasSubstr("error: sensing may not write SENSING_ARRIVAL_FLG"));
  EXPECT_THAT(ecu.output, HasSubstr("may not write as 'sensing'"));
}

TEST(BlackboardCli, ASqliteFileAndBadSpecs) {
  const std::string plan = planned("bb_cli_sqlite");
  const std::string file = plan + "/flags.sqlite";
  const auto run = tandem("rehearse " + plan + " --no-report --blackboard " + file);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(std::filesystem::exists(file));
  const auto bad = tandem("rehearse " + plan + " --no-report --blackboard mongodb://x");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.output, HasSubstr("--blackboard 'mongodb://x': expected memory, sqlite:PATH"));
  const auto setup = tandem("blackboard setup " + file);
  EXPECT_NE(setup.exit_code, 0);
  EXPECT_THAT(setup.output, HasSubstr("setup is for a PostgreSQL server"));
  const auto nowhere = tandem("blackboard setup postgres://nobody@127.0.0.1:1/none " + plan);
  EXPECT_NE(nowhere.exit_code, 0);
  EXPECT_THAT(nowhere.output, HasSubstr("cannot connect to the Global Blackboard database"));
}

}  // namespace
}  // namespace tandem
