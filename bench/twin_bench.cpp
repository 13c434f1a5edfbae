// The twin headless on one core: the real-time factor of the paper's loading cycle
// (simulated seconds per wall second), with contact checks at 20 Hz (the default) and
// at every 100 Hz step side by side, and the cost of one physics step while the bucket
// is in the soil (cut, fill, relaxation of the dirty window, contacts).

#include <chrono>
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "site/site_loader.hpp"
#include "twin/lidar.hpp"
#include "twin/record_commands.hpp"
#include "twin/world.hpp"

namespace tandem::twin {
namespace {

const site::Site& paper_site() {
  static const site::Site site = *site::load_site_file("assets/sites/paper_site.json").site;
  return site;
}

template <typename T>
const T& record(const char* model, const char* name) {
  return std::get<T>(paper_site().find_record(model, name)->value);
}

double angle(const char* model, const char* name) {
  return record<site::TargetAngle>(model, name).target_angle;
}

// One cycle of the paper's scenario; returns simulated seconds.
double cycle(World& w) {
  hal::Machine& ex = w.machine("zx200");
  hal::Machine& truck = w.machine("mst110cr_2");
  const double start = w.time();
  auto pose = [&](const char* name) {
    (void)run_to_end(w, ex, pose_command(record<site::JointPose>("zx200", name)), 120);
  };
  pose("initial_pose");
  (void)run_to_end(w, truck, path_command(record<site::Waypoints>("mst110cr_2", "LOAD_PATH")), 120);
  (void)run_to_end(w, truck, hal::Swing{angle("mst110cr_2", "SWING_ANGLE_LOADING")}, 120);
  (void)run_to_end(
      w, ex, dig_command(record<site::PositionWithAngle>("zx200", "target_excavate_pose")), 120);
  pose("hold_soil_while_elevating_pose");
  pose("target_release_pose");
  (void)run_to_end(w, ex, hal::ReleaseBucket{angle("zx200", "release_angle")}, 120);
  pose("initial_pose");
  (void)run_to_end(w, truck, hal::Swing{angle("mst110cr_2", "SWING_ANGLE_FRONT")}, 120);
  (void)run_to_end(w, truck, path_command(record<site::Waypoints>("mst110cr_2", "RELEASE_PATH")),
                   120);
  (void)run_to_end(w, truck, hal::SetVesselAngle{angle("mst110cr_2", "release_angle_1")}, 120);
  (void)run_to_end(w, truck, hal::SetVesselAngle{angle("mst110cr_2", "release_angle_2")}, 120);
  return w.time() - start;
}

void BM_CycleRealTimeFactor(benchmark::State& state) {
  TwinOptions o;
  o.collision_every = static_cast<int>(state.range(0));
  World w(paper_site(), o);
  const WorldState start = w.snapshot();
  double simulated = 0;
  for (auto _ : state) {
    w.restore(start);
    simulated += cycle(w);
  }
  state.counters["sim_s_per_cycle"] = simulated / static_cast<double>(state.iterations());
  // Simulated seconds per wall second: the real-time factor.
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CycleRealTimeFactor)->Arg(5)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StepWhileDigging(benchmark::State& state) {
  World w(paper_site(), {});
  hal::Machine& ex = w.machine("zx200");
  (void)run_to_end(w, ex, pose_command(record<site::JointPose>("zx200", "initial_pose")), 120);
  const WorldState before = w.snapshot();
  std::int64_t steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    w.restore(before);
    const hal::CommandId id = ex.send(
        {dig_command(record<site::PositionWithAngle>("zx200", "target_excavate_pose")), false});
    // Step to where the edge enters the soil, then time the steps inside it.
    while (w.soil().buckets == 0 && ex.status(id).state == hal::CommandState::kRunning) w.step();
    state.ResumeTiming();
    while (ex.status(id).state == hal::CommandState::kRunning && ex.state().bucket_soil_m3 < 0.79) {
      w.step();
      ++steps;
    }
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StepWhileDigging)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same 4,096 rays from the loading-site pole, through both ray casters: ours
// (pyramid over the heightfield, boxes, bed soil) and Bullet's rayTest (with its
// accelerator built). Read the ratio of the two per-ray times.
struct RaySet {
  World world{paper_site(), {}};
  std::vector<Vec3> dirs;
  Vec3 origin{8, -9, 7};
  RaySet() {
    hal::Machine& truck = world.machine("mst110cr_2");
    (void)run_to_end(world, truck, path_command(record<site::Waypoints>("mst110cr_2", "LOAD_PATH")),
                     120);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> az(-M_PI, M_PI), el(-1.0, -0.09);
    for (int k = 0; k < 4096; ++k) {
      const double a = az(rng), e = el(rng);
      dirs.push_back({std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)});
    }
  }
};

void BM_RayMarch(benchmark::State& state) {
  static RaySet set;
  const RayCaster caster(set.world.scene_view());
  for (auto _ : state) {
    for (const Vec3& d : set.dirs) benchmark::DoNotOptimize(caster.cast(set.origin, d, 40));
  }
  state.counters["rays"] = benchmark::Counter(
      static_cast<double>(state.iterations() * set.dirs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RayMarch)->Unit(benchmark::kMicrosecond);

void BM_BulletRayTest(benchmark::State& state) {
  static RaySet set;
  (void)set.world.ray_test(set.origin, {0, 0, 0});  // builds the accelerator once
  for (auto _ : state)
    benchmark::DoNotOptimize(set.world.ray_test(set.origin, set.dirs, 40).size());
  state.counters["rays"] = benchmark::Counter(
      static_cast<double>(state.iterations() * set.dirs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BulletRayTest)->Unit(benchmark::kMicrosecond);

// One 32 x 1,024 scan from the pole (casting only; bench/sensing_bench adds the flags).
void BM_Scan32x1024(benchmark::State& state) {
  static RaySet set;
  site::LidarSpec spec = paper_site().sensors.at(0);
  spec.channels = 32;
  spec.columns = 1024;
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    const RayCaster caster(set.world.scene_view());
    benchmark::DoNotOptimize(scan(set.world, caster, spec, rng).points.size());
  }
}
BENCHMARK(BM_Scan32x1024)->Unit(benchmark::kMillisecond);

// A scan every 0.5 s of the truck driving its LOAD_PATH (as sensing scans in a
// rehearsal), cast whole (Arg 0) or again only where the scene changed since the last
// (Arg 1, twin::LidarMemory; the points are the same bit for bit, tests/twin/lidar_test).
// Read the ratio of the two times; the world's steps between scans are not timed.
void BM_ScanWhileATruckDrives(benchmark::State& state) {
  World world(paper_site(), {});
  hal::Machine& truck = world.machine("mst110cr_2");
  (void)truck.send({path_command(record<site::Waypoints>("mst110cr_2", "LOAD_PATH")), false});
  site::LidarSpec spec = paper_site().sensors.at(0);
  spec.channels = 32;
  spec.columns = 1024;
  std::mt19937_64 rng(1);
  LidarMemory memory;
  for (auto _ : state) {
    state.PauseTiming();
    world.run_until(world.time() + 0.5);
    state.ResumeTiming();
    const RayCaster caster(world.scene_view());
    benchmark::DoNotOptimize(
        scan(world, caster, spec, rng, nullptr, state.range(0) == 1 ? &memory : nullptr)
            .points.size());
  }
}
BENCHMARK(BM_ScanWhileATruckDrives)->Arg(0)->Arg(1)->Iterations(40)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tandem::twin

BENCHMARK_MAIN();
