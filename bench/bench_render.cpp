// Off-screen rendering throughput (frames/s) with OSMesa, on the render test scene and, when it
// exists, on the cell scene (scenes/cell.xml); and the RunRecorder on the real cell (build_cell
// on orders/default.yaml): frames/s and the slow-down of World stepping with a recorder at
// 10 fps. Run: ./build-render/bench_render
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "../tests/render/scene.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/render/image.hpp"
#include "raekit/render/recorder.hpp"
#include "raekit/render/renderer.hpp"
#include "raekit/sim/mujoco.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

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

// ---- RunRecorder on the real cell ----

struct RealCell {
  raekit::orders::Trial trial;
  raekit::sim::Cell cell;
};
const RealCell& real_cell() {
  static const RealCell c = [] {
    RealCell r;
    r.trial = raekit::orders::load_trial(std::string(RAEKIT_SOURCE_DIR) + "/orders/default.yaml");
    r.cell = raekit::sim::build_cell(r.trial, 1);
    return r;
  }();
  return c;
}

/// A fresh directory under /tmp for the frames, removed at the end.
struct BenchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "raekit_bench_recorder";
  BenchDir() { std::filesystem::remove_all(path); }
  ~BenchDir() { std::filesystem::remove_all(path); }
};

/// One recorded frame per iteration (render + overlay + PNG), 640x480, the recorder's defaults
/// (camera "overview", no shadows, no multisampling). Counter fps = frames per wall second.
void BM_RecorderCellFrame640x480Png(benchmark::State& state) {
  const RealCell& c = real_cell();
  raekit::sim::World w(c.cell.model, c.cell.parts, c.trial);
  BenchDir dir;
  raekit::render::RecorderOptions o;
  o.frames_dir = dir.path.string();
  raekit::render::RunRecorder rec(w.model(), o);
  double t = 0;
  (void)rec.on_tick(w.data(), t, {.arm1 = "pick(gear_part)", .arm2 = "idle", .score = "0/8"});
  for (auto _ : state) {
    t += 1.0 / o.fps;  // every call is a frame
    (void)rec.on_tick(w.data(), t, {.arm1 = "pick(gear_part)", .arm2 = "idle", .score = "0/8"});
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RecorderCellFrame640x480Png)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Same, streaming to an H.264 video instead of PNGs.
void BM_RecorderCellFrame640x480Video(benchmark::State& state) {
  const RealCell& c = real_cell();
  raekit::sim::World w(c.cell.model, c.cell.parts, c.trial);
  BenchDir dir;
  std::filesystem::create_directories(dir.path);
  raekit::render::RecorderOptions o;
  o.video_path = (dir.path / "bench.mp4").string();
  raekit::render::RunRecorder rec(w.model(), o);
  double t = 0;
  (void)rec.on_tick(w.data(), t);
  for (auto _ : state) {
    t += 1.0 / o.fps;
    (void)rec.on_tick(w.data(), t, {.status = "fulfil_order(order_0)"});
  }
  (void)rec.finish();
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RecorderCellFrame640x480Video)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Wall seconds to step the cell World `sim_seconds`, with a recorder at `fps` (0 = none).
double step_cell(double sim_seconds, double fps, long* frames) {
  const RealCell& c = real_cell();
  raekit::sim::World w(c.cell.model, c.cell.parts, c.trial);
  BenchDir dir;
  std::unique_ptr<raekit::render::RunRecorder> rec;
  if (fps > 0) {
    raekit::render::RecorderOptions o;
    o.frames_dir = dir.path.string();
    o.fps = fps;
    rec = std::make_unique<raekit::render::RunRecorder>(w.model(), o);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (w.time() < sim_seconds - 1e-9) {
    (void)w.step();
    if (rec) (void)rec->on_tick(w, {.status = "bench"});
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rec) *frames = rec->finish().frames;
  return wall;
}

/// 2 s of simulated time stepped with and without a recorder (640x480 PNGs at 10 fps).
/// Counters: slowdown = wall(with) / wall(without); realtime_* = sim seconds per wall second.
void BM_RecorderCellSteppingSlowdown10fps(benchmark::State& state) {
  const double sim = 2.0;
  double with = 0, without = 0;
  long frames = 0;
  for (auto _ : state) {
    without += step_cell(sim, 0, nullptr);
    with += step_cell(sim, 10, &frames);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["slowdown"] = with / without;
  state.counters["realtime_without"] = sim * n / without;
  state.counters["realtime_with"] = sim * n / with;
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_RecorderCellSteppingSlowdown10fps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
