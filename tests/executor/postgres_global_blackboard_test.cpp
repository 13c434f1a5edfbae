// The PostgreSQL Global Blackboard against a real server started for these tests
// (initdb + pg_ctl on 127.0.0.1): schema migration, permissions enforced by the database
// itself (hand-written SQL as a machine's role), notifications between connections, a
// server restart, and several processes writing at once.

#include <libpq-fe.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "executor/postgres_global_blackboard.hpp"
#include "site/site.hpp"
#include "tests/support/postgres_server.hpp"

namespace tandem::executor {
namespace {

using ::testing::HasSubstr;
using testing::PostgresServer;

// One server for the suite (initdb takes seconds); every test has a database of its own.
PostgresServer& server() {
  static PostgresServer s;
  return s;
}

// Two machines and sensing: the excavator writes EXCAVATOR_*, the truck its own flags
// with true or false only, sensing owns SENSING_LOADED_FLG.
site::Site small_site() {
  site::Site s;
  s.name = "small";
  site::Machine excavator;
  excavator.id = "excavator";
  site::Machine truck;
  truck.id = "dump_truck_1";
  s.machines = {excavator, truck};
  site::DefaultFlag loaded;
  loaded.name = "SENSING_LOADED_FLG";
  loaded.owner = "sensing";
  s.default_flags = {loaded};
  s.write_rules = {
      {"excavator", {"EXCAVATOR_*"}, std::nullopt},
      {"dump_truck_1", {"DUMPTRUCK_1_*"}, std::vector<common::FlagValue>{true, false}}};
  return s;
}

// A raw connection as `role`, for hand-written SQL.
struct RawConnection {
  explicit RawConnection(const std::string& uri) : c(PQconnectdb(uri.c_str())) {}
  ~RawConnection() { PQfinish(c); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  // The error of `sql`, empty when it succeeded.
  std::string error_of(const std::string& sql) const {
    PGresult* r = PQexec(c, sql.c_str());
    const ExecStatusType s = PQresultStatus(r);
    const std::string e = (s == PGRES_COMMAND_OK || s == PGRES_TUPLES_OK) ? "" : PQerrorMessage(c);
    PQclear(r);
    return e;
  }
  std::string value_of(const std::string& sql) const {
    PGresult* r = PQexec(c, sql.c_str());
    const std::string v =
        PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) > 0 ? PQgetvalue(r, 0, 0) : "?";
    PQclear(r);
    return v;
  }
  PGconn* c;
};

class PostgresBlackboard : public ::testing::Test {
 protected:
  void SetUp() override {
    database_ = server().create_database();
    admin_ = std::make_unique<PostgresGlobalBlackboard>(server().uri(database_));
    admin_->install_site(site_);
  }
  std::string uri(const std::string& role) const { return server().uri(database_, role); }

  site::Site site_ = small_site();
  std::string database_;
  std::unique_ptr<PostgresGlobalBlackboard> admin_;
};

TEST_F(PostgresBlackboard, CreatesItsSchemaOnceAndRefusesANewerOne) {
  RawConnection raw(uri(PostgresServer::kAdmin));
  EXPECT_EQ(raw.value_of("SELECT version FROM tandem.schema_version"), "1");
  // A second connection finds the schema and leaves it as it is.
  PostgresGlobalBlackboard again(uri(PostgresServer::kAdmin));
  EXPECT_EQ(raw.value_of("SELECT count(*) FROM tandem.schema_version"), "1");
  ASSERT_EQ(raw.error_of("UPDATE tandem.schema_version SET version = 7"), "");
  try {
    PostgresGlobalBlackboard newer(uri(PostgresServer::kAdmin));
    FAIL() << "a schema newer than the build was used";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("schema is version 7, newer than this build's (1)"));
  }
}

TEST_F(PostgresBlackboard, SeedsDefaultFlagsAndKeepsVersionsAndTheAudit) {
  const auto seeded = admin_->read("SENSING_LOADED_FLG");
  ASSERT_TRUE(seeded);
  EXPECT_EQ(seeded->writer, "site");
  EXPECT_EQ(seeded->version, 1);
  PostgresGlobalBlackboard excavator(uri("excavator"));
  EXPECT_FALSE(excavator.write("EXCAVATOR_READY_FLG", true, "excavator", 1.5));
  EXPECT_FALSE(excavator.write("EXCAVATOR_READY_FLG", std::int64_t{3}, "excavator", 2.25));
  const auto r = excavator.read("EXCAVATOR_READY_FLG");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value, Value{std::int64_t{3}});
  EXPECT_EQ(r->version, 2);
  EXPECT_DOUBLE_EQ(r->sim_time, 2.25);
  const std::vector<AuditEntry> audit = admin_->audit();
  ASSERT_EQ(audit.size(), 3u);  // the seed and two writes
  EXPECT_EQ(audit[2].flag, "EXCAVATOR_READY_FLG");
  EXPECT_EQ(audit[2].version, 2);
  EXPECT_EQ(admin_->audit_size(), 3u);
}

TEST_F(PostgresBlackboard, TheDatabaseRefusesWhatTheSiteForbidsEvenInHandWrittenSql) {
  PostgresGlobalBlackboard truck(uri("dump_truck_1"));
  // Through the blackboard: sensing's flag, another machine's, a value it may not write,
  // and writing as someone else.
  EXPECT_THAT(truck.write("SENSING_LOADED_FLG", true, "dump_truck_1", 1).value_or(""),
              HasSubstr("SENSING_LOADED_FLG is a default flag owned by 'sensing'"));
  EXPECT_THAT(truck.write("EXCAVATOR_READY_FLG", true, "dump_truck_1", 1).value_or(""),
              HasSubstr("no write rule lets 'dump_truck_1' write EXCAVATOR_READY_FLG"));
  EXPECT_THAT(truck.write("DUMPTRUCK_1_AT_FLG", std::int64_t{2}, "dump_truck_1", 1).value_or(""),
              HasSubstr("but not the value 2"));
  EXPECT_THAT(truck.write("SENSING_LOADED_FLG", true, "sensing", 1).value_or(""),
              HasSubstr("role 'dump_truck_1' may not write as 'sensing'"));
  EXPECT_FALSE(truck.write("DUMPTRUCK_1_AT_FLG", true, "dump_truck_1", 1));
  // By hand, as the truck's role: no table can be changed, and the one function that
  // writes says no.
  RawConnection raw(uri("dump_truck_1"));
  EXPECT_THAT(raw.error_of("UPDATE tandem.flags SET value = 'true' WHERE name = "
                           "'SENSING_LOADED_FLG'"),
              HasSubstr("permission denied"));
  EXPECT_THAT(raw.error_of("INSERT INTO tandem.audit (name, type, value, version, sim_time, "
                           "writer, accepted, reason) VALUES ('X', 'bool', 'true', 1, 0, "
                           "'sensing', true, '')"),
              HasSubstr("permission denied"));
  EXPECT_THAT(raw.error_of("DELETE FROM tandem.write_grants"), HasSubstr("permission denied"));
  EXPECT_EQ(raw.value_of("SELECT out_refusal FROM tandem.write(NULL, 'SENSING_LOADED_FLG', "
                         "'bool', 'true', 0, 'sensing')"),
            "the connection's role 'dump_truck_1' may not write as 'sensing'");
  EXPECT_EQ(admin_->read("SENSING_LOADED_FLG")->value, Value{false});
  // Sensing writes its own flag; every refusal is in the audit log.
  PostgresGlobalBlackboard sensing(uri("sensing"));
  EXPECT_FALSE(sensing.write("SENSING_LOADED_FLG", true, "sensing", 2));
  int refused = 0;
  for (const AuditEntry& e : admin_->audit()) refused += e.accepted ? 0 : 1;
  EXPECT_EQ(refused, 5);
}

TEST_F(PostgresBlackboard, AnotherConnectionSeesAChangeByNotification) {
  PostgresGlobalBlackboard excavator(uri("excavator"));
  PostgresBlackboardOptions no_resync;
  no_resync.resync_s = 3600;  // only notifications can bring the change
  PostgresGlobalBlackboard truck(uri("dump_truck_1"), no_resync);
  EXPECT_FALSE(truck.read("EXCAVATOR_READY_FLG"));
  EXPECT_FALSE(excavator.write("EXCAVATOR_READY_FLG", true, "excavator", 4));
  ASSERT_TRUE(truck.wait_for_change(10));
  const auto seen = truck.read("EXCAVATOR_READY_FLG");
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->value, Value{true});
  EXPECT_EQ(seen->writer, "excavator");
}

TEST_F(PostgresBlackboard, NotificationsLostStillReadWithinTheResyncBound) {
  PostgresBlackboardOptions fast;
  fast.resync_s = 0.05;
  PostgresGlobalBlackboard truck(uri("dump_truck_1"), fast);
  EXPECT_FALSE(truck.read("EXCAVATOR_READY_FLG"));
  // Written behind the listeners' back (as the owner, with no NOTIFY).
  RawConnection raw(uri(PostgresServer::kAdmin));
  ASSERT_EQ(raw.error_of("INSERT INTO tandem.flags (name, type, value, version, sim_time, "
                         "writer) VALUES ('EXCAVATOR_READY_FLG', 'bool', 'true', 1, 0, "
                         "'excavator')"),
            "");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  std::optional<FlagRecord> seen;
  while (!seen && std::chrono::steady_clock::now() < until) {
    seen = truck.read("EXCAVATOR_READY_FLG");
    if (!seen) (void)truck.wait_for_change(0.02);
  }
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->value, Value{true});
}

// Four processes, 10,000 writes each to the same four flags: every write audited, none
// lost, each flag's versions dense from 1.
TEST_F(PostgresBlackboard, FourProcessesWritingAtOnceLoseNothing) {
  constexpr int kProcesses = 4, kWrites = 10000;
  const std::vector<std::string> flags = {"EXCAVATOR_A_FLG", "EXCAVATOR_B_FLG", "EXCAVATOR_C_FLG",
                                          "EXCAVATOR_D_FLG"};
  std::vector<pid_t> children;
  for (int p = 0; p < kProcesses; ++p) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int failures = 0;
      try {
        PostgresGlobalBlackboard bb(uri("excavator"));
        for (int k = 0; k < kWrites; ++k) {
          const std::string& f = flags[static_cast<std::size_t>((k + p) % 4)];
          if (bb.write(f, std::int64_t{p * kWrites + k}, "excavator", k)) ++failures;
        }
      } catch (...) {
        failures = 1;
      }
      _exit(failures == 0 ? 0 : 1);
    }
    children.push_back(pid);
  }
  for (const pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  std::map<std::string, std::vector<std::int64_t>> versions;
  for (const AuditEntry& e : admin_->audit()) {
    if (e.writer == "excavator" && e.accepted) versions[e.flag].push_back(e.version);
  }
  std::size_t total = 0;
  for (const std::string& f : flags) {
    std::vector<std::int64_t> v = versions[f];
    std::sort(v.begin(), v.end());
    total += v.size();
    for (std::size_t i = 0; i < v.size(); ++i)
      ASSERT_EQ(v[i], static_cast<std::int64_t>(i + 1)) << f;
    EXPECT_EQ(admin_->read(f)->version, static_cast<std::int64_t>(v.size()));
  }
  EXPECT_EQ(total, static_cast<std::size_t>(kProcesses * kWrites));
}

// Its own server, stopped and started again: reads fail while it is down, a write is
// reported not written, and after the restart both work with nothing lost.
TEST(PostgresRestart, ReadsFailWritesRetryAndNothingIsLost) {
  PostgresServer own;
  const std::string db = own.create_database();
  PostgresGlobalBlackboard admin(own.uri(db));
  admin.install_site(small_site());
  PostgresBlackboardOptions quick;
  quick.write_retry_s = 0.3;
  PostgresGlobalBlackboard excavator(own.uri(db, "excavator"), quick);
  EXPECT_FALSE(excavator.write("EXCAVATOR_READY_FLG", true, "excavator", 1));
  ASSERT_TRUE(excavator.read("EXCAVATOR_READY_FLG"));
  own.stop();
  EXPECT_FALSE(excavator.read("EXCAVATOR_READY_FLG")) << "a read while the server is down";
  EXPECT_FALSE(excavator.connected());
  EXPECT_THAT(excavator.write("EXCAVATOR_READY_FLG", false, "excavator", 2).value_or(""),
              HasSubstr("not written"));
  own.start();
  // Reconnects are attempted with a backoff of at most a second.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::optional<FlagRecord> back;
  while (!back && std::chrono::steady_clock::now() < until) {
    back = excavator.read("EXCAVATOR_READY_FLG");
    if (!back) (void)excavator.wait_for_change(0.05);
  }
  ASSERT_TRUE(back);
  EXPECT_EQ(back->value, Value{true});  // the refused write never happened
  EXPECT_EQ(back->version, 1);
  EXPECT_GE(excavator.reconnects(), 1);
  EXPECT_FALSE(excavator.write("EXCAVATOR_READY_FLG", false, "excavator", 3));
  PostgresGlobalBlackboard after(own.uri(db));
  const std::vector<AuditEntry> audit = after.audit();
  ASSERT_EQ(audit.size(), 3u);  // the seed and the two writes that were made
  EXPECT_EQ(audit[2].version, 2);
  EXPECT_DOUBLE_EQ(audit[2].sim_time, 3);
}

TEST(PostgresConnect, AServerThatIsNotThereIsNamed) {
  try {
    PostgresGlobalBlackboard bb("postgres://nobody@127.0.0.1:1/none");
    FAIL() << "connected to nothing";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot connect to the Global Blackboard database"));
    EXPECT_THAT(e.what(), HasSubstr("127.0.0.1"));
  }
}

}  // namespace
}  // namespace tandem::executor
