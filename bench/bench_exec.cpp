// Execution benchmark: pick-and-place transits planned AND executed in the physics through
// exec::CellPlatform on the full cell (sim::build_cell), one World per arm, the other arm at home.
// bench_motion measures the planner alone on the stand-in cell; this one measures what execution
// adds: CellPlatform::start() wall time (IK + seeded planning + arm-conflict check + trajectory),
// the command success rate in the physics, and the TCP tracking error of the computed-torque
// tracker following the planned trajectories.
//
// Per arm: its three bins (arm1 bins 4-6, arm2 bins 1-3) at a 3 x 3 grid of points (cup 0.15 m
// above the bin floor, random yaw), and for each point the sequence move_above(point),
// approach(0.08) (ends free, 7 cm above the floor), retreat(0.08), move_above(above the arm's
// tray, 0.2 m, on the half facing the arm, random yaw): 2 x 27 x 2 = 108 transit queries and
// 108 Cartesian moves.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>

#include "raekit/exec/platform.hpp"
#include "raekit/exec/run_loop.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/scene.hpp"

namespace {

using namespace raekit;
using acting::Command;
using acting::CommandState;
namespace L = raekit::sim::layout;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double idx = p * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(idx);
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (idx - lo) * (v[hi] - v[lo]);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

void BM_ExecutePickPlaceTransits(benchmark::State& state) {
  const sim::Cell cell = sim::build_cell(std::vector<sim::PartSpec>{});
  orders::Trial trial;
  trial.time_limit = 100000;
  std::vector<double> start_ms, transit_err, cart_err;
  std::map<std::string, int> failures;
  int transits = 0, transit_ok = 0, carts = 0, cart_ok = 0, cap_hits = 0;
  double sim_time = 0, wall = 0;
  for (auto _ : state) {
    const auto w0 = std::chrono::steady_clock::now();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> yaw(-3.14159, 3.14159);
    for (int arm = 0; arm < 2; ++arm) {
      sim::World world(cell.model, cell.parts, trial);
      exec::CellPlatform platform(world);
      exec::RunLoop loop(world, platform);
      const int a = arm + 1;
      auto run = [&](const Command& c, bool transit) {
        const std::size_t e0 = platform.tracking_errors().size();
        const auto t0 = std::chrono::steady_clock::now();
        const auto id = platform.start(c);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        if (transit) start_ms.push_back(ms);
        const auto s = loop.wait_for(id, 60);
        const auto& e = platform.tracking_errors();
        (transit ? transit_err : cart_err)
            .insert((transit ? transit_err : cart_err).end(), e.begin() + e0, e.end());
        (transit ? transits : carts) += 1;
        if (s.state == CommandState::done) {
          (transit ? transit_ok : cart_ok) += 1;
        } else {
          const auto colon = s.reason.find(": ");
          ++failures[colon == std::string::npos ? s.reason : s.reason.substr(colon + 2, 40)];
        }
        return s.state == CommandState::done;
      };
      const std::array<int, 3> bins =
          arm == 0 ? std::array<int, 3>{4, 5, 6} : std::array<int, 3>{1, 2, 3};
      const Eigen::Vector3d tray = L::tray_origin(a);
      const double toward = arm == 0 ? -1.0 : 1.0;
      int k = 0;
      for (int b : bins)
        for (int i = -1; i <= 1; ++i)
          for (int j = -1; j <= 1; ++j, ++k) {
            const Eigen::Vector3d p(L::kBinX + 0.18 * i, L::kBinY[b - 1] + 0.18 * j,
                                    L::kBinFloorZ + 0.15);
            const Eigen::Vector3d t =
                tray + Eigen::Vector3d(k % 2 ? -0.12 : 0.12, toward * 0.2, 0.2);
            if (run({"move_above", {a, p.x(), p.y(), p.z(), yaw(rng)}}, true)) {
              run({"approach", {a, 0.08}}, false);
              run({"retreat", {a, 0.08}}, false);
            }
            run({"move_above", {a, t.x(), t.y(), t.z(), yaw(rng)}}, true);
          }
      cap_hits += platform.planner_cap_hits();
      sim_time += world.time();
    }
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  }
  state.counters["transits"] = transits;
  state.counters["transit_success"] = transits ? double(transit_ok) / transits : 0;
  state.counters["cartesian_success"] = carts ? double(cart_ok) / carts : 0;
  state.counters["start_median_ms"] = percentile(start_ms, 0.5);
  state.counters["start_p95_ms"] = percentile(start_ms, 0.95);
  state.counters["transit_err_mean_mm"] = 1000 * mean(transit_err);
  state.counters["transit_err_p95_mm"] = 1000 * percentile(transit_err, 0.95);
  state.counters["cart_err_mean_mm"] = 1000 * mean(cart_err);
  state.counters["cart_err_p95_mm"] = 1000 * percentile(cart_err, 0.95);
  state.counters["planner_cap_hits"] = cap_hits;
  std::printf(
      "executed %d transits (success %.1f%%) and %d Cartesian moves (success %.1f%%) in "
      "%.1f s simulated, %.1f s wall; planner cap hits %d\n",
      transits, transits ? 100.0 * transit_ok / transits : 0.0, carts,
      carts ? 100.0 * cart_ok / carts : 0.0, sim_time, wall, cap_hits);
  std::printf(
      "  CellPlatform::start (IK + planning + conflict check): median %.1f ms, p95 %.1f ms, "
      "max %.1f ms\n",
      percentile(start_ms, 0.5), percentile(start_ms, 0.95), percentile(start_ms, 1.0));
  std::printf(
      "  TCP tracking error, transits: mean %.2f mm, p95 %.2f mm, max %.2f mm (%zu periods)\n",
      1000 * mean(transit_err), 1000 * percentile(transit_err, 0.95),
      1000 * percentile(transit_err, 1.0), transit_err.size());
  std::printf(
      "  TCP tracking error, Cartesian: mean %.2f mm, p95 %.2f mm, max %.2f mm (%zu periods)\n",
      1000 * mean(cart_err), 1000 * percentile(cart_err, 0.95), 1000 * percentile(cart_err, 1.0),
      cart_err.size());
  for (const auto& [k, v] : failures) std::printf("  failed: %s... x%d\n", k.c_str(), v);
}

BENCHMARK(BM_ExecutePickPlaceTransits)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
