#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "executor/global_blackboard.hpp"
#include "executor/services.hpp"
#include "executor/sqlite_global_blackboard.hpp"
#include "site/site_loader.hpp"

namespace tandem::executor {
namespace {

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

// A file of this test's own: ctest runs tests in parallel processes.
std::filesystem::path fresh_db(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string id = std::string(info->test_suite_name()) + "." + info->name() + "." + name;
  for (char& c : id) {
    if (c == '/') c = '_';
  }
  const auto path = std::filesystem::path(::testing::TempDir()) / (id + ".sqlite");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  return path;
}

using Factory = std::function<std::unique_ptr<GlobalBlackboard>(const site::Site*)>;

class Backends : public ::testing::TestWithParam<std::pair<const char*, Factory>> {
 protected:
  std::unique_ptr<GlobalBlackboard> make(const site::Site* site = &paper_site()) {
    return GetParam().second(site);
  }
};

TEST_P(Backends, VersionsWritersAndTimes) {
  auto bb = make(nullptr);
  EXPECT_FALSE(bb->read("A_FLG"));
  EXPECT_FALSE(bb->write("A_FLG", true, "excavator", 1.5));
  EXPECT_FALSE(bb->write("A_FLG", false, "dump_truck", 2.5));
  const auto r = bb->read("A_FLG");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value, Value{false});
  EXPECT_EQ(r->version, 2);
  EXPECT_EQ(r->writer, "dump_truck");
  EXPECT_DOUBLE_EQ(r->sim_time, 2.5);
}

TEST_P(Backends, ValuesKeepTheirTypes) {
  auto bb = make(nullptr);
  for (const Value& v :
       {Value{true}, Value{std::int64_t{-7}}, Value{0.25}, Value{std::string("x y")}}) {
    EXPECT_FALSE(bb->write("V", v, "operator", 0));
    EXPECT_EQ(bb->read("V")->value, v);
  }
}

TEST_P(Backends, DefaultFlagsSeededAndPermissionsEnforced) {
  auto bb = make();
  EXPECT_EQ(bb->read("SENSING_CHECK_MOUND_FLG")->value, Value{true});
  EXPECT_EQ(bb->read("SENSING_LOADED_FLG")->writer, "site");
  const auto refused = bb->write("SENSING_LOADED_FLG", true, "excavator", 3.0);
  ASSERT_TRUE(refused);
  EXPECT_THAT(*refused, ::testing::HasSubstr("owned by 'sensing'"));
  EXPECT_EQ(bb->read("SENSING_LOADED_FLG")->value, Value{false});
  const auto audit = bb->audit();
  ASSERT_FALSE(audit.empty());
  EXPECT_FALSE(audit.back().accepted);
  EXPECT_EQ(audit.back().writer, "excavator");
  EXPECT_EQ(audit.back().flag, "SENSING_LOADED_FLG");
  EXPECT_DOUBLE_EQ(audit.back().sim_time, 3.0);
  EXPECT_FALSE(bb->write("SENSING_LOADED_FLG", true, "sensing", 4.0));
  EXPECT_EQ(bb->audit().back().version, 2);
}

INSTANTIATE_TEST_SUITE_P(
    All, Backends,
    ::testing::Values(
        std::pair<const char*, Factory>{
            "memory",
            [](const site::Site* s) { return std::make_unique<MemoryGlobalBlackboard>(s); }},
        std::pair<const char*, Factory>{"sqlite",
                                        [](const site::Site* s) {
                                          return std::make_unique<SqliteGlobalBlackboard>(
                                              fresh_db("backends"), s);
                                        }}),
    [](const auto& p) { return std::string(p.param.first); });

TEST(SqliteGlobalBlackboard, PersistsAndAuditsWallTime) {
  const auto path = fresh_db("persist");
  {
    SqliteGlobalBlackboard bb(path, &paper_site(),
                              [] { return std::string("2026-01-02T03:04:05Z"); });
    EXPECT_FALSE(bb.write("ZX200_INITIAL_POSE_FLG", true, "excavator", 12.0));
    EXPECT_TRUE(std::filesystem::exists(path.string() + "-wal"));  // WAL mode
  }
  SqliteGlobalBlackboard again(path, &paper_site());
  EXPECT_EQ(again.read("ZX200_INITIAL_POSE_FLG")->value, Value{true});
  // Reopening does not seed the defaults a second time.
  int seeds = 0;
  for (const AuditEntry& a : again.audit()) seeds += a.writer == "site";
  EXPECT_EQ(seeds, 3);
}

// Two processes write to one file at once; every write lands, versions are dense.
TEST(SqliteGlobalBlackboard, SeveralProcessesShareOneFile) {
  const auto path = fresh_db("processes");
  { SqliteGlobalBlackboard init(path); }
  constexpr int kWrites = 100;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int status = 0;
    try {
      SqliteGlobalBlackboard bb(path);
      for (int i = 0; i < kWrites; ++i) {
        if (bb.write("SHARED_FLG", std::int64_t{i}, "child", i)) status = 1;
      }
    } catch (...) {
      status = 2;
    }
    _exit(status);
  }
  SqliteGlobalBlackboard bb(path);
  for (int i = 0; i < kWrites; ++i)
    EXPECT_FALSE(bb.write("SHARED_FLG", std::int64_t{i}, "parent", i));
  int status = -1;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(bb.read("SHARED_FLG")->version, 2 * kWrites);
  int parent = 0, from_child = 0;
  for (const AuditEntry& a : bb.audit()) {
    parent += a.writer == "parent";
    from_child += a.writer == "child";
  }
  EXPECT_EQ(parent, kWrites);
  EXPECT_EQ(from_child, kWrites);
}

TEST(SqliteGlobalBlackboard, UnopenableFileNamesThePath) {
  try {
    SqliteGlobalBlackboard bb("/no/such/dir/flags.sqlite");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/no/such/dir/flags.sqlite"));
  }
}

}  // namespace
}  // namespace tandem::executor

namespace tandem::executor {
namespace {

TEST(TerminalGate, AsksAndReadsTheAnswer) {
  std::istringstream in("\ny\nno\n");
  std::ostringstream out;
  TerminalGate gate(in, out);
  EXPECT_TRUE(gate.confirm("LOAD_PATH_待機", "LOAD_PATH_待機"));
  EXPECT_TRUE(gate.confirm("b", "w"));
  EXPECT_FALSE(gate.confirm("b", "w"));
  EXPECT_FALSE(gate.confirm("b", "w"));  // end of input
  EXPECT_NE(out.str().find("[LOAD_PATH_待機] LOAD_PATH_待機 -- go on? [Y/n]"), std::string::npos);
}

}  // namespace
}  // namespace tandem::executor
