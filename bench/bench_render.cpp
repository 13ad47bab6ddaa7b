// Off-screen rendering throughput (frames/s) with OSMesa, on the render test scene and, when it
// exists, on the cell scene (scenes/cell.xml). Run: ./build-render/bench_render
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "../tests/render/scene.hpp"
#include "raekit/render/image.hpp"
#include "raekit/render/renderer.hpp"
#include "raekit/sim/mujoco.hpp"

namespace {

using raekit::render::Overlay;
using raekit::render::Renderer;
using raekit::render::RenderOptions;

void render_loop(benchmark::State& state, const raekit::sim::ModelPtr& model,
                 const std::string& camera, RenderOptions opt, bool overlay) {
  Renderer r(model.get(), opt);
  auto d = raekit::sim::make_data(model.get());
  Overlay ov;
  if (overlay) {
    ov.top_left = {{"time", "12.34 s"}};
    ov.top_right = {{"arm1", "pick part"}, {"arm2", "idle"}};
    ov.bottom_left = {{"score", "7"}};
  }
  (void)r.render(d.get(), camera, overlay ? &ov : nullptr);  // warm-up: shader compilation
  for (auto _ : state) {
    auto img = r.render(d.get(), camera, overlay ? &ov : nullptr);
    benchmark::DoNotOptimize(img.rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}

const raekit::sim::ModelPtr& test_model() {
  static const auto m = raekit::sim::compile_mjcf(raekit::render::test::kSceneXml);
  return m;
}

void BM_TestScene640x480(benchmark::State& state) {
  render_loop(state, test_model(), "free:overview", {}, false);
}
BENCHMARK(BM_TestScene640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TestScene640x480Overlay(benchmark::State& state) {
  render_loop(state, test_model(), "free:overview", {}, true);
}
BENCHMARK(BM_TestScene640x480Overlay)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TestScene640x480NoShadowsNoReflections(benchmark::State& state) {
  RenderOptions opt;
  opt.shadows = false;
  opt.reflections = false;
  render_loop(state, test_model(), "free:overview", opt, false);
}
BENCHMARK(BM_TestScene640x480NoShadowsNoReflections)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_TestScene320x240(benchmark::State& state) {
  RenderOptions opt;
  opt.width = 320;
  opt.height = 240;
  render_loop(state, test_model(), "free:overview", opt, false);
}
BENCHMARK(BM_TestScene320x240)->Unit(benchmark::kMillisecond)->UseRealTime();

const raekit::sim::ModelPtr* cell_model(benchmark::State& state) {
  static const std::string path = std::string(RAEKIT_SOURCE_DIR) + "/scenes/cell.xml";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("scenes/cell.xml does not exist yet");
    return nullptr;
  }
  static const auto m = raekit::sim::load_mjcf_file(path);
  return &m;
}

void BM_CellScene640x480(benchmark::State& state) {
  if (const auto* m = cell_model(state)) render_loop(state, *m, "free:overview", {}, true);
}
BENCHMARK(BM_CellScene640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CellScene640x480Shadow1024(benchmark::State& state) {
  RenderOptions opt;
  opt.shadow_size = 1024;
  if (const auto* m = cell_model(state)) render_loop(state, *m, "free:overview", opt, true);
}
BENCHMARK(BM_CellScene640x480Shadow1024)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CellScene640x480NoShadowsNoMsaa(benchmark::State& state) {
  RenderOptions opt;
  opt.shadows = false;
  opt.samples = 0;
  if (const auto* m = cell_model(state)) render_loop(state, *m, "free:overview", opt, true);
}
BENCHMARK(BM_CellScene640x480NoShadowsNoMsaa)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RendererConstruction(benchmark::State& state) {
  for (auto _ : state) {
    Renderer r(test_model().get(), {});
    benchmark::DoNotOptimize(&r);
  }
}
BENCHMARK(BM_RendererConstruction)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_EncodePng640x480(benchmark::State& state) {
  Renderer r(test_model().get(), {});
  auto d = raekit::sim::make_data(test_model().get());
  const auto img = r.render(d.get(), "free:overview");
  size_t bytes = 0;
  for (auto _ : state) bytes = raekit::render::encode_png(img).size();
  state.counters["png_kB"] = static_cast<double>(bytes) / 1024.0;
}
BENCHMARK(BM_EncodePng640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
