// The shared Global Blackboards side by side: a flag write and read on PostgreSQL (a
// real server started here, on 127.0.0.1) against SQLite (a WAL file), and the time from
// a write in one process to another process seeing it: PostgreSQL's LISTEN/NOTIFY
// against polling the SQLite file every millisecond.

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "executor/postgres_global_blackboard.hpp"
#include "executor/sqlite_global_blackboard.hpp"
#include "site/site.hpp"
#include "tests/support/postgres_server.hpp"

namespace tandem::executor {
namespace {

testing::PostgresServer& server() {
  static testing::PostgresServer s;
  return s;
}

site::Site open_site() {
  site::Site s;
  site::Machine m;
  m.id = "operator";
  s.machines = {m};
  s.write_rules = {{"operator", {"*"}, std::nullopt}};
  return s;
}

std::string fresh_postgres() {
  const std::string db = server().create_database();
  PostgresGlobalBlackboard admin(server().uri(db));
  admin.install_site(open_site());
  return server().uri(db, "operator");
}

std::filesystem::path fresh_sqlite(const char* name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
  return path;
}

void write_flags(benchmark::State& state, GlobalBlackboard& bb) {
  bool v = false;
  for (auto _ : state) benchmark::DoNotOptimize(bb.write("A_FLG", v = !v, "operator", 0.0));
}

void read_flags(benchmark::State& state, GlobalBlackboard& bb) {
  (void)bb.write("A_FLG", true, "operator", 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(bb.read("A_FLG"));
}

void BM_WritePostgres(benchmark::State& state) {
  PostgresGlobalBlackboard bb(fresh_postgres());
  write_flags(state, bb);
}
BENCHMARK(BM_WritePostgres)->Unit(benchmark::kMicrosecond);

void BM_WriteSqlite(benchmark::State& state) {
  const site::Site s = open_site();
  SqliteGlobalBlackboard bb(fresh_sqlite("tandem_bench_bb_write.sqlite"), &s);
  write_flags(state, bb);
}
BENCHMARK(BM_WriteSqlite)->Unit(benchmark::kMicrosecond);

void BM_ReadPostgres(benchmark::State& state) {
  PostgresGlobalBlackboard bb(fresh_postgres());
  read_flags(state, bb);
}
BENCHMARK(BM_ReadPostgres)->Unit(benchmark::kMicrosecond);

void BM_ReadSqlite(benchmark::State& state) {
  const site::Site s = open_site();
  SqliteGlobalBlackboard bb(fresh_sqlite("tandem_bench_bb_read.sqlite"), &s);
  read_flags(state, bb);
}
BENCHMARK(BM_ReadSqlite)->Unit(benchmark::kMicrosecond);

// A child process waits for each new value of A_FLG (`wait` blocks until it may have
// changed) and answers on a pipe; each iteration is one write and its answer.
template <typename Open, typename Wait>
void seen_by_another_process(benchmark::State& state, Open open, Wait wait) {
  int to_child[2], to_parent[2];
  if (pipe(to_child) != 0 || pipe(to_parent) != 0) {
    state.SkipWithError("no pipe");
    return;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    std::unique_ptr<GlobalBlackboard> bb = open();
    char go = 1;
    (void)!write(to_parent[1], &go, 1);  // listening
    std::int64_t last = 0;
    for (;;) {
      const std::optional<FlagRecord> r = bb->read("A_FLG");
      if (r && r->version > last) {
        last = r->version;
        if (std::get<std::int64_t>(r->value) < 0) break;
        (void)!write(to_parent[1], &go, 1);
        continue;
      }
      wait(*bb);
    }
    _exit(0);
  }
  std::unique_ptr<GlobalBlackboard> bb = open();
  char c;
  (void)!read(to_parent[0], &c, 1);
  std::int64_t k = 0;
  for (auto _ : state) {
    (void)bb->write("A_FLG", ++k, "operator", 0.0);
    (void)!read(to_parent[0], &c, 1);
  }
  (void)bb->write("A_FLG", std::int64_t{-1}, "operator", 0.0);
  waitpid(pid, nullptr, 0);
}

void BM_SeenByAnotherProcessPostgresNotify(benchmark::State& state) {
  const std::string uri = fresh_postgres();
  seen_by_another_process(
      state, [&] { return std::make_unique<PostgresGlobalBlackboard>(uri); },
      [](GlobalBlackboard& bb) {
        (void)static_cast<PostgresGlobalBlackboard&>(bb).wait_for_change(1);
      });
}
BENCHMARK(BM_SeenByAnotherProcessPostgresNotify)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SeenByAnotherProcessSqlitePolling1ms(benchmark::State& state) {
  const auto path = fresh_sqlite("tandem_bench_bb_seen.sqlite");
  static const site::Site s = open_site();
  { SqliteGlobalBlackboard create(path, &s); }
  seen_by_another_process(
      state, [&] { return std::make_unique<SqliteGlobalBlackboard>(path, &s); },
      [](GlobalBlackboard&) { usleep(1000); });
}
BENCHMARK(BM_SeenByAnotherProcessSqlitePolling1ms)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace tandem::executor

BENCHMARK_MAIN();
