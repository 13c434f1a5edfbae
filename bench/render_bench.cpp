// Off-screen frames on llvmpipe: a whole frame of the paper site (terrain mesh, zones,
// machines) against the fixed cost of any OSMesa frame (clear and read back), at the
// report's size and at 1280x720 (goal: under 100 ms).

#include <benchmark/benchmark.h>

#include <GL/gl.h>

#include "rehearsal/replay_recorder.hpp"
#include "render/offscreen.hpp"
#include "render/site_renderer.hpp"
#include "site/site_loader.hpp"

namespace {

using namespace tandem;

struct Scene {
  site::Site site;
  rehearsal::Replay replay;
};

const Scene& scene() {
  static const Scene s = [] {
    site::SiteLoadResult loaded = site::load_site_file("assets/sites/paper_site.json");
    Scene out{*loaded.site, {}};
    twin::World world(out.site, twin::TwinOptions{});
    rehearsal::ReplayRecorder recorder(world, out.site);
    out.replay = recorder.finish();
    return out;
  }();
  return s;
}

void BM_Frame(benchmark::State& state) {
  render::SiteRenderer renderer(scene().site, scene().replay, ".");
  render::FrameOptions o;
  o.width = static_cast<int>(state.range(0));
  o.height = static_cast<int>(state.range(1));
  o.camera = state.range(2) == 0 ? "overview" : "loading";
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(0, o));
  state.SetLabel(o.camera);
}
BENCHMARK(BM_Frame)
    ->Args({1280, 720, 0})
    ->Args({1280, 720, 1})
    ->Args({640, 360, 1})
    ->Unit(benchmark::kMillisecond);

void BM_ClearAndRead(benchmark::State& state) {
  render::Offscreen gl(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    glClearColor(0.8f, 0.87f, 0.94f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    benchmark::DoNotOptimize(gl.read_image());
  }
}
BENCHMARK(BM_ClearAndRead)->Args({1280, 720})->Args({640, 360})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
