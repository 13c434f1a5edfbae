// Rehearsals whose trees and sensing share flags through a real PostgreSQL server (the
// site-wide Global Blackboard): the same run as in memory, and a server restarted in the
// middle of one.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "executor/postgres_global_blackboard.hpp"
#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "rehearsal/rehearsal.hpp"
#include "site/site_loader.hpp"
#include "tests/support/postgres_server.hpp"

namespace tandem::rehearsal {
namespace {

using testing::PostgresServer;

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

std::vector<TreeSource> scenario6_trees() {
  const planner::OfflinePlan plan = planner::plan_offline(
      "Excavate the soil once and transport it to the dumping site using a dump truck.",
      paper_site());
  const planner::PlanCheck check = planner::check_plan(*plan.sequence, paper_site());
  std::vector<TreeSource> out;
  for (const planner::CompiledTree& t :
       planner::compile_trees(check.explicit_sequence, paper_site()).trees)
    out.push_back({t.machine + ".xml", t.xml});
  return out;
}

// The permissions a rehearsal of `trees` needs, installed as `tandem blackboard setup`
// installs them.
void install(executor::PostgresGlobalBlackboard& admin, const std::vector<TreeSource>& trees) {
  admin.install_site(*tree_permissions(paper_site(), trees));
}

std::vector<std::string> changes_of(const RehearsalResult& r) {
  std::vector<std::string> out;
  for (const FlagChange& f : r.flags) {
    if (f.writer != "site") out.push_back(f.flag + "=" + f.value + " by " + f.writer);
  }
  return out;
}

TEST(PostgresRehearsal, GivesTheRunOfTheMemoryBlackboard) {
  PostgresServer server;
  const std::string db = server.create_database();
  executor::PostgresGlobalBlackboard store(server.uri(db));
  const std::vector<TreeSource> trees = scenario6_trees();
  install(store, trees);
  RehearsalOptions shared;
  shared.blackboard = &store;
  const RehearsalResult in_memory = rehearse(paper_site(), trees);
  const RehearsalResult on_server = rehearse(paper_site(), trees, shared);
  ASSERT_TRUE(on_server.success) << on_server.outcome;
  EXPECT_EQ(on_server.sim_time_s, in_memory.sim_time_s);
  EXPECT_EQ(changes_of(on_server), changes_of(in_memory));
  EXPECT_EQ(on_server.loads_m3, in_memory.loads_m3);
  // A second run against the same database, whose flags the first left set, is refused.
  try {
    (void)rehearse(paper_site(), trees, shared);
    FAIL() << "rehearsed on flags an earlier run left";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("rehearse against a fresh one"));
  }
}

// Passes everything to the server's blackboard and counts what went through; at the
// `stop_at`-th accepted write it stops the server, and `down_reads` reads later it
// starts it again.
class RestartingBlackboard final : public executor::GlobalBlackboard {
 public:
  RestartingBlackboard(executor::PostgresGlobalBlackboard& inner, PostgresServer& server,
                       int stop_at, int down_reads)
      : inner_(inner), server_(server), stop_at_(stop_at), down_reads_(down_reads) {}

  std::optional<executor::FlagRecord> read(std::string_view flag) override {
    if (down_ && --down_reads_ == 0) {
      server_.start();
      down_ = false;
    }
    std::optional<executor::FlagRecord> r = inner_.read(flag);
    failed_reads += r ? 0 : 1;
    return r;
  }
  std::optional<std::string> write(std::string_view flag, const executor::Value& value,
                                   std::string_view writer, double sim_time) override {
    std::optional<std::string> refusal = inner_.write(flag, value, writer, sim_time);
    if (!refusal) {
      accepted.push_back(std::string(flag) + "@" + std::to_string(sim_time));
      if (static_cast<int>(accepted.size()) == stop_at_) {
        server_.stop();
        down_ = true;
      }
    } else {
      refused.push_back(*refusal);
    }
    return refusal;
  }
  std::vector<executor::AuditEntry> audit() const override { return inner_.audit(); }
  std::size_t audit_size() const override { return inner_.audit_size(); }

  std::vector<std::string> accepted, refused;
  int failed_reads = 0;

 private:
  executor::PostgresGlobalBlackboard& inner_;
  PostgresServer& server_;
  int stop_at_, down_reads_;
  bool down_ = false;
};

TEST(PostgresRehearsal, AServerRestartedMidRunHaltsTheTreesSafelyAndLosesNothing) {
  PostgresServer server;
  const std::string db = server.create_database();
  executor::PostgresBlackboardOptions quick;
  quick.write_retry_s = 0.2;
  executor::PostgresGlobalBlackboard store(server.uri(db), quick);
  const std::vector<TreeSource> trees = scenario6_trees();
  install(store, trees);
  // Down after the third write the run makes (the truck is on its way), for 300 reads
  // (a few seconds of simulated time: every tree reads its gates every tick).
  RestartingBlackboard flaky(store, server, 3, 300);
  RehearsalOptions o;
  o.blackboard = &flaky;
  const RehearsalResult r = rehearse(paper_site(), trees, o);
  EXPECT_GT(flaky.failed_reads, 0) << "the outage was never seen";
  // Whatever the outcome, nothing unsafe happened and the reason is said.
  for (const twin::Event& e : r.events) EXPECT_FALSE(is_unsafe(e)) << e.kind << " " << e.part_a;
  EXPECT_TRUE(r.violations.empty()) << r.violations.front().detail;
  if (!r.success) {
    EXPECT_FALSE(flaky.refused.empty()) << "failed without a refused write: " << r.outcome;
    for (const std::string& why : flaky.refused)
      EXPECT_THAT(why, ::testing::HasSubstr("not written"));
  }
  // Every write reported done is in the server's audit log, in order.
  executor::PostgresGlobalBlackboard after(server.uri(db));
  std::vector<std::string> audited;
  for (const executor::AuditEntry& e : after.audit()) {
    if (e.accepted && e.writer != "site")
      audited.push_back(e.flag + "@" + std::to_string(e.sim_time));
  }
  EXPECT_EQ(audited, flaky.accepted);
  std::cout << "outcome: " << r.outcome << "; " << flaky.failed_reads << " failed reads, "
            << flaky.refused.size() << " writes not written\n";
}

}  // namespace
}  // namespace tandem::rehearsal
