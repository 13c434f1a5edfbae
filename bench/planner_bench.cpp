// Stage 1 + stage 2 without an LLM: the offline planner and the BT compiler on the
// paper's hardest instruction (scenario 10). The paper's best model took about 50 s.

#include <benchmark/benchmark.h>

#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/model_checker.hpp"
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

// The verifier on scenario 10 (one excavator, two trucks, four trips, two loads each):
// every interleaving of its 30-odd steps. Goal: under 1 s.
void BM_VerifyScenario10(benchmark::State& state) {
  const site::Site site = *site::load_site_file("assets/sites/two_trucks.json").site;
  OfflinePlan plan = plan_offline(
      "Use two dump trucks to excavate and transport soil a total of four times. Load soil onto "
      "each dump truck twice per trip.",
      site);
  PlanCheck check = check_plan(*plan.sequence, site);
  std::vector<common::Diagnostic> diagnostics;
  const PlanModel model = model_of_plan(check.explicit_sequence, site, "", diagnostics);
  std::size_t states = 0;
  for (auto _ : state) {
    const VerifyReport r = verify_model(model, site);
    states = r.states;
    benchmark::DoNotOptimize(r.findings.size());
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["steps"] = static_cast<double>(model.steps.size());
}
BENCHMARK(BM_VerifyScenario10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tandem::planner

BENCHMARK_MAIN();
