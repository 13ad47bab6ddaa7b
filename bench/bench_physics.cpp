// Physics throughput of the populated cell (ARIAC 2019 final_01): raw mj_step, World::step (our
// control, belt, AGVs, suction, events, sensors on top), and `mujoco-testspeed` on the exported
// MJCF for reference. The ratio testspeed / World is our overhead.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "raekit/orders/parse.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

namespace {

using namespace raekit;

const char* kTrial = RAEKIT_ARIAC_DIR "/ariac2019_final_01.yaml";

struct Fixture {
  orders::Trial trial;
  sim::Cell cell;
  Fixture() : trial(orders::load_trial(kTrial)), cell(sim::build_cell(trial, 1)) {}
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_RawMjStep(benchmark::State& state) {
  const mjModel* m = fixture().cell.model.get();
  auto d = sim::make_data(m);
  for (auto _ : state) mj_step(m, d.get());
  state.counters["mj_steps/s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawMjStep)->Unit(benchmark::kMicrosecond);

/// Arg 0: sensors on/off; arg 1: sleeping parts on/off (WorldOptions::sleep; the cell settles
/// for 1 s first, so with sleep the resting parts are asleep as they are most of a run).
void BM_WorldStep(benchmark::State& state) {
  auto& f = fixture();
  sim::WorldOptions o;
  o.sensors = state.range(0) != 0;
  o.sleep = state.range(1) != 0;
  sim::World w(f.cell.model, f.cell.parts, f.trial, o);
  (void)w.run_for(1.0);
  state.counters["asleep"] = w.asleep_count();
  const int nsub = static_cast<int>(std::lround(o.control_period / f.cell.model->opt.timestep));
  for (auto _ : state) {
    w.step();
    benchmark::DoNotOptimize(w.time());
    if (state.iterations() % 100 == 0) (void)w.take_sensor_reports();
  }
  state.counters["mj_steps/s"] =
      benchmark::Counter(state.iterations() * nsub, benchmark::Counter::kIsRate);
  state.counters["realtime_x"] = benchmark::Counter(state.iterations() * o.control_period,
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldStep)
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Unit(benchmark::kMicrosecond);

/// mj_steps per second of World::step over `seconds` of simulated time.
double world_steps_per_second(double seconds) {
  auto& f = fixture();
  sim::World w(f.cell.model, f.cell.parts, f.trial);
  const auto t0 = std::chrono::steady_clock::now();
  w.run_for(seconds);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return seconds / f.cell.model->opt.timestep / wall;
}

/// `mujoco-testspeed file nstep 1`: its "Steps per second" figure, or -1.
double testspeed(const std::string& xml, int nstep) {
  const auto path = std::filesystem::temp_directory_path() / "raekit_bench_final01.xml";
  std::ofstream(path) << xml;
  const std::string cmd = "mujoco-testspeed '" + path.string() + "' " + std::to_string(nstep) +
                          " 1 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  std::filesystem::remove(path);
  std::smatch m;
  if (std::regex_search(out, m, std::regex(R"(Steps per second\s*:\s*([0-9.]+))")))
    return std::stod(m[1]);
  std::fprintf(stderr, "mujoco-testspeed output not understood:\n%s\n", out.c_str());
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  const double ours = world_steps_per_second(10.0);
  const double ref = testspeed(fixture().cell.xml, 5000);
  std::printf("\nfinal_01 populated cell (%zu parts, nv %d):\n", fixture().cell.parts.parts.size(),
              fixture().cell.model->nv);
  std::printf("  raekit World::step      : %10.0f mj_steps/s (%.1fx realtime)\n", ours,
              ours * fixture().cell.model->opt.timestep);
  std::printf("  mujoco-testspeed (1 thr): %10.0f steps/s\n", ref);
  if (ref > 0 && ours > 0) std::printf("  overhead ratio testspeed/World: %.2f\n", ref / ours);
  return 0;
}
