// Stage 1 + stage 2 without an LLM: the offline planner and the BT compiler on the
// paper's hardest instruction (scenario 10). The paper's best model took about 50 s.

#include <benchmark/benchmark.h>

#include "planner/bt_compiler.hpp"
#include "planner/offline_planner.hpp"
#include "planner/plan_checker.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner {
namespace {

void BM_PlanAndCompileScenario10(benchmark::State& state) {
  const site::Site site = *site::load_site_file("assets/sites/two_trucks.json").site;
  const char* instruction =
      "Use two dump trucks to excavate and transport soil a total of four times. Load soil onto "
      "each dump truck twice per trip.";
  for (auto _ : state) {
    OfflinePlan plan = plan_offline(instruction, site);
    PlanCheck check = check_plan(*plan.sequence, site);
    CompileResult trees = compile_trees(check.explicit_sequence, site);
    benchmark::DoNotOptimize(trees.trees.size());
  }
}
BENCHMARK(BM_PlanAndCompileScenario10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tandem::planner

BENCHMARK_MAIN();
