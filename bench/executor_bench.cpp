// Ticking cost of the executor, with the trace observer attached (as in rehearsal),
// and the cost of a flag read on each Global Blackboard backend.
//
// Reference, BehaviorTree.CPP 4.10 built on this kind of machine (issue 3): 15,100 ns
// per tick for a Sequence of 100 AlwaysSuccess, 2,260 ns for a ReactiveSequence of 5
// ScriptConditions before a RUNNING leaf, 4,800 ns for a Sequence of 10 Scripts
// `a:=1; b:=a+2*3`. Goal: a fifth of that or less.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "executor/global_blackboard.hpp"
#include "executor/sqlite_global_blackboard.hpp"
#include "executor/trace.hpp"
#include "executor/xml_loader.hpp"
#include "hal/clock.hpp"

namespace tandem::executor {
namespace {

std::string v4(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}

std::string repeat(const std::string& node, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += node;
  return out;
}

// A tree of about `nodes` nodes: random controls and decorators over condition and
// action leaves, seeded so that every run builds the same tree.
std::string mixed_tree(int nodes) {
  std::mt19937 rng(12345);
  int budget = nodes;
  std::function<std::string(int)> build = [&](int depth) -> std::string {
    --budget;
    if (budget <= 0 || depth > 6) return "<AlwaysSuccess/>";
    switch (rng() % 6) {
      case 0:
        return "<ScriptCondition code=\"x &lt; 10\"/>";
      case 1:
        return "<Inverter><AlwaysFailure/></Inverter>";
      case 2:
        return "<ForceSuccess>" + build(depth + 1) + "</ForceSuccess>";
      default: {
        static const char* const kControls[] = {"Sequence", "ReactiveSequence", "Fallback"};
        const std::string tag = kControls[rng() % 3];
        std::string children;
        const int n = 2 + static_cast<int>(rng() % 6);
        for (int i = 0; i < n && budget > 0; ++i) children += build(depth + 1);
        if (children.empty()) children = "<AlwaysSuccess/>";
        if (tag == "Fallback") children = "<AlwaysFailure/>" + children;
        return "<" + tag + ">" + children + "</" + tag + ">";
      }
    }
  };
  std::string body;
  while (budget > 0) body += build(0);
  return v4("<Sequence>" + body + "</Sequence>");
}

void tick_tree(benchmark::State& state, const std::string& xml) {
  TreeLoadResult r = load_tree_xml(xml, "bench.xml");
  if (!r.tree) {
    state.SkipWithError(r.diagnostics.empty() ? "load failed" : r.diagnostics[0].format().c_str());
    return;
  }
  hal::ManualClock clock;
  TraceRecorder trace("bench", r.tree->context());
  r.tree->context().clock = &clock;
  r.tree->context().observer = &trace;
  r.tree->blackboard().set("x", std::int64_t{3});
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.tree->tick());
    if (trace.events().size() > 100000) trace.clear();
  }
  state.counters["nodes"] = static_cast<double>(r.tree->nodes().size());
}

void BM_SequenceOf100AlwaysSuccess(benchmark::State& state) {
  tick_tree(state, v4("<Sequence>" + repeat("<AlwaysSuccess/>", 100) + "</Sequence>"));
}
BENCHMARK(BM_SequenceOf100AlwaysSuccess);

void BM_ReactiveSequence5ConditionsBeforeRunningLeaf(benchmark::State& state) {
  tick_tree(state, v4("<ReactiveSequence>" + repeat("<ScriptCondition code=\"x &lt; 10\"/>", 5) +
                      "<TestAction running_ticks=\"2000000000\"/></ReactiveSequence>"));
}
BENCHMARK(BM_ReactiveSequence5ConditionsBeforeRunningLeaf);

void BM_SequenceOf10Scripts(benchmark::State& state) {
  tick_tree(state,
            v4("<Sequence>" + repeat("<Script code=\"a:=1; b:=a+2*3\"/>", 10) + "</Sequence>"));
}
BENCHMARK(BM_SequenceOf10Scripts);

void BM_MixedTree1000Nodes(benchmark::State& state) { tick_tree(state, mixed_tree(1000)); }
BENCHMARK(BM_MixedTree1000Nodes);

void read_flags(benchmark::State& state, GlobalBlackboard& bb) {
  (void)bb.write("EXCAVATOR_INITIAL_POSE_FLG", true, "operator", 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(bb.read("EXCAVATOR_INITIAL_POSE_FLG"));
}

void BM_FlagReadMemory(benchmark::State& state) {
  MemoryGlobalBlackboard bb;
  read_flags(state, bb);
}
BENCHMARK(BM_FlagReadMemory);

void BM_FlagReadSqlite(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "tandem_bench_flags.sqlite";
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
  SqliteGlobalBlackboard bb(path);
  read_flags(state, bb);
}
BENCHMARK(BM_FlagReadSqlite);

void BM_FlagWriteSqlite(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "tandem_bench_writes.sqlite";
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
  SqliteGlobalBlackboard bb(path);
  bool v = false;
  for (auto _ : state) benchmark::DoNotOptimize(bb.write("A_FLG", v = !v, "operator", 0.0));
}
BENCHMARK(BM_FlagWriteSqlite);

}  // namespace
}  // namespace tandem::executor

BENCHMARK_MAIN();
