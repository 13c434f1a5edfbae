// Stage 1 + stage 2 without an LLM: the offline planner and the BT compiler on the
// paper's hardest instruction (scenario 10). The paper's best model took about 50 s.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/plan_pipeline.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/model_checker.hpp"
#include "rehearsal/corpus_file.hpp"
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

// The longest instruction of the developed corpus (both sites), found in the corpus
// files, not written here: reading it (plan_offline: reader, interpreter, coordination),
// and reading, checking, compiling and verifying it. Goal: under 10 ms for the whole.
struct Longest {
  rehearsal::CorpusEntry entry;
  site::Site site;
};
const Longest& longest_corpus_instruction() {
  static const Longest kLongest = [] {
    Longest out;
    for (const char* dir : {"tests/planner/corpus", "tests/planner/corpus/three_carriers"}) {
      for (const rehearsal::CorpusEntry& e : rehearsal::load_corpus(dir).entries) {
        if (e.work && e.instruction.size() > out.entry.instruction.size()) out.entry = e;
      }
    }
    out.site = *site::load_site_file(out.entry.site).site;
    return out;
  }();
  return kLongest;
}

void BM_ReadLongestCorpusInstruction(benchmark::State& state) {
  const Longest& l = longest_corpus_instruction();
  for (auto _ : state) {
    OfflinePlan plan = plan_offline(l.entry.instruction, l.site);
    benchmark::DoNotOptimize(plan.sequence->steps.size());
  }
  state.SetLabel(l.entry.id + ", " + std::to_string(l.entry.instruction.size()) + " characters");
}
BENCHMARK(BM_ReadLongestCorpusInstruction)->Unit(benchmark::kMicrosecond);

void BM_PlanCheckCompileVerifyLongestCorpusInstruction(benchmark::State& state) {
  const Longest& l = longest_corpus_instruction();
  std::size_t states = 0;
  for (auto _ : state) {
    OfflinePlan plan = plan_offline(l.entry.instruction, l.site);
    const PipelineResult r = check_compile_verify(*plan.sequence, l.site, {}, l.entry.id);
    states = r.verified->states;
    benchmark::DoNotOptimize(r.verified->ok());
  }
  state.counters["states"] = static_cast<double>(states);
  state.SetLabel(l.entry.id);
}
BENCHMARK(BM_PlanCheckCompileVerifyLongestCorpusInstruction)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tandem::planner

BENCHMARK_MAIN();
