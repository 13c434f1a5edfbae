// Cost of the terrain edits the twin makes while digging: one bucket stroke (cut)
// plus the relaxation it triggers, on a 60 m x 60 m site of 0.1 m cells. The dirty
// window keeps this independent of the site's size (compare the two sizes).

#include <benchmark/benchmark.h>

#include "terrain/heightfield.hpp"

namespace tandem::terrain {
namespace {

void BM_DigStrokeAndRelax(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  Heightfield field(0, 0, cells, cells, 0.1, 0.0);
  const double c = cells * 0.05;   // the middle of the site
  field.deposit(c, c, 2.0, 20.0);  // a mound
  field.relax(0.61);
  double y = c - 1.0;
  for (auto _ : state) {
    // A 1 m wide stroke 3 m long through the mound, 5 cm deep at a time.
    const double removed = field.cut(c - 1.5, y, 0.3, c + 1.5, y, 0.3, 0.5);
    field.deposit(c, c + 3.0, 0.5, removed);  // keep the soil on the site
    benchmark::DoNotOptimize(field.relax(0.61));
    y += 0.05;
    if (y > c + 1.0) y = c - 1.0;
  }
}
BENCHMARK(BM_DigStrokeAndRelax)->Arg(600)->Arg(1200)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tandem::terrain

BENCHMARK_MAIN();
