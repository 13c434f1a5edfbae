// One 32 x 1,024 scan from the loading-site pole, cast in the twin and turned into the
// site's three sensing flags (goal: under 10 ms), casting every ray (/0) against only
// the rays over what the rules read (/1, what a rehearsal does; the readings are the
// same, tests/rehearsal/rehearsal_test.cpp): read the ratio. And the flags alone on a
// recorded fixture cloud.

#include <random>

#include <benchmark/benchmark.h>

#include "rehearsal/sensing_loop.hpp"
#include "sensing/flag_rules.hpp"
#include "sensing/pcd_io.hpp"
#include "site/site_loader.hpp"
#include "twin/lidar.hpp"
#include "twin/record_commands.hpp"

namespace tandem {
namespace {

const site::Site& paper_site() {
  static const site::Site site = *site::load_site_file("assets/sites/paper_site.json").site;
  return site;
}

void BM_ScanToFlags32x1024(benchmark::State& state) {
  twin::World world(paper_site(), {});
  const auto& load =
      std::get<site::Waypoints>(paper_site().find_record("mst110cr_2", "LOAD_PATH")->value);
  (void)twin::run_to_end(world, world.machine("mst110cr_2"), twin::path_command(load), 120);
  site::LidarSpec spec = paper_site().sensors.at(0);
  spec.channels = 32;
  spec.columns = 1024;
  sensing::FlagEvaluator evaluator(paper_site());
  std::vector<twin::ScanRegion> regions;
  for (const site::DefaultFlag& f : paper_site().default_flags) {
    if (!f.rule || !f.rule->reads(spec.name)) continue;
    const sensing::Box2 b =
        sensing::reading_bounds(*f.rule, *paper_site().find_place(f.rule->place));
    regions.push_back({b.x0, b.y0, b.x1, b.y1});
  }
  std::mt19937_64 rng(1);
  std::size_t points = 0;
  for (auto _ : state) {
    const twin::Scan scan = twin::scan(world, twin::RayCaster(world.scene_view()), spec, rng,
                                       state.range(0) == 1 ? &regions : nullptr);
    sensing::Cloud cloud;
    rehearsal::add_scan(cloud, scan);
    points = cloud.points.size();
    benchmark::DoNotOptimize(evaluator.evaluate(cloud).size());
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_ScanToFlags32x1024)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FlagsFromRecordedCloud(benchmark::State& state) {
  const sensing::Cloud cloud = sensing::read_pcd("tests/fixtures/sensing/one_bucket.pcd");
  sensing::FlagEvaluator evaluator(paper_site());
  for (auto _ : state) benchmark::DoNotOptimize(evaluator.evaluate(cloud).size());
  state.counters["points"] = static_cast<double>(cloud.points.size());
}
BENCHMARK(BM_FlagsFromRecordedCloud)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tandem

BENCHMARK_MAIN();
