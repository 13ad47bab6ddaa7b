// Motion planning benchmark: pick-to-place queries across the (stand-in) cell.
// For each arm, its three bins (arm1: bins 4-6, arm2: bins 1-3) at a 3 x 3 grid of points (cup
// 0.15 m above the bin floor, random yaw), each to two points above its AGV's tray (0.2 m above
// the tray, on the half facing the arm): 108 queries. The other arm waits at home. Reported:
// median and 95th-percentile wall time of MotionPlanner::plan_to_pose (IK + planning +
// simplification) and the success rate, as counters and as text.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>

#include "raekit/motion/planner.hpp"
#include "raekit/motion/stand_in_cell.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

namespace {

using namespace raekit;
using namespace raekit::motion;
namespace L = raekit::sim::layout;

struct Query {
  int arm;
  Eigen::Isometry3d pick, place;
};

std::vector<Query> make_queries() {
  std::vector<Query> qs;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> yaw(-3.14159, 3.14159);
  for (int arm = 0; arm < 2; ++arm) {
    const std::array<int, 3> bins = arm == 0 ? std::array<int, 3>{4, 5, 6} : std::array<int, 3>{1, 2, 3};
    const int agv = arm + 1;
    const Eigen::Vector3d tray = L::tray_origin(agv);
    const double toward = arm == 0 ? -1.0 : 1.0;  // the tray half facing the arm
    for (int b : bins) {
      for (int i = -1; i <= 1; ++i) {
        for (int j = -1; j <= 1; ++j) {
          const Eigen::Vector3d p(L::kBinX + 0.18 * i, L::kBinY[b - 1] + 0.18 * j,
                                  L::kBinFloorZ + 0.15);
          for (int k = 0; k < 2; ++k) {
            const Eigen::Vector3d t = tray + Eigen::Vector3d((k == 0 ? -0.12 : 0.12),
                                                             toward * 0.2, 0.2);
            qs.push_back({arm, top_down_tcp_pose(p, yaw(rng)), top_down_tcp_pose(t, yaw(rng))});
          }
        }
      }
    }
  }
  return qs;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double idx = p * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(idx);
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (idx - lo) * (v[hi] - v[lo]);
}

void pick_place_planning(benchmark::State& state, const std::string& planner_name,
                         bool try_direct) {
  auto model = sim::compile_mjcf(stand_in_cell_mjcf(), "cell.xml");
  auto cm = std::make_shared<const CollisionModel>(model.get());
  PlannerOptions opt;
  opt.planner = planner_name;
  opt.try_direct = try_direct;
  opt.time_limit = static_cast<double>(state.range(0)) / 1000.0;
  MotionPlanner planner(cm, opt);
  const auto queries = make_queries();
  std::vector<double> times, plan_times, simplify_times, iterations;
  std::map<std::string, int> outcomes;
  int ok = 0, n = 0, start_unreachable = 0, direct = 0;
  for (auto _ : state) {
    times.clear();
    plan_times.clear();
    simplify_times.clear();
    iterations.clear();
    outcomes.clear();
    ok = n = start_unreachable = direct = 0;
    for (const auto& q : queries) {
      const auto& kin = cm->kinematics(q.arm);
      WorldCollisionState w;
      w.other_arm = cm->kinematics(1 - q.arm).home();
      // The pick configuration: the first collision-free IK solution from home.
      const auto ik = kin.solve_ik(q.pick, kin.home());
      std::optional<ArmConfig> start;
      for (const auto& s : ik.solutions)
        if (planner.is_valid(q.arm, s, w)) {
          start = s;
          break;
        }
      if (!start) {
        ++start_unreachable;
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = planner.plan_to_pose(q.arm, *start, q.place, w);
      times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ++n;
      ok += r.ok();
      direct += r.direct;
      plan_times.push_back(1000 * r.planning_time);
      simplify_times.push_back(1000 * r.simplify_time);
      if (!r.direct) iterations.push_back(static_cast<double>(r.iterations));
      ++outcomes[to_string(r.status)];
    }
  }
  state.counters["queries"] = n;
  state.counters["pick_ik_failed"] = start_unreachable;
  state.counters["success_rate"] = n ? static_cast<double>(ok) / n : 0;
  state.counters["median_ms"] = percentile(times, 0.5);
  state.counters["p95_ms"] = percentile(times, 0.95);
  state.counters["max_ms"] = percentile(times, 1.0);
  state.counters["direct"] = direct;
  state.counters["plan_median_ms"] = percentile(plan_times, 0.5);
  state.counters["simplify_median_ms"] = percentile(simplify_times, 0.5);
  // The planner's budget is iterations (PlannerOptions::max_iterations): how far from it.
  state.counters["iterations_p95"] = percentile(iterations, 0.95);
  state.counters["iterations_max"] = percentile(iterations, 1.0);
  std::printf("pick->place planning (%s%s, budget %.2f s): %d queries, success %.1f%%, median %.1f ms, "
              "p95 %.1f ms, max %.1f ms; pick poses without a free IK solution: %d\n",
              opt.planner.c_str(), try_direct ? "" : ", planner always", opt.time_limit, n, n ? 100.0 * ok / n : 0.0,
              percentile(times, 0.5), percentile(times, 0.95), percentile(times, 1.0),
              start_unreachable);
  std::printf("  of which: planner median %.1f ms / p95 %.1f ms, simplifier median %.1f ms; %d straight-line (no planner)\n",
              percentile(plan_times, 0.5), percentile(plan_times, 0.95),
              percentile(simplify_times, 0.5), direct);
  for (const auto& [k, v] : outcomes) std::printf("  %s: %d\n", k.c_str(), v);
}

// The building blocks: one collision check (arm vs world + other arm + self), FK, IK.
void BM_InCollision(benchmark::State& state) {
  auto model = sim::compile_mjcf(stand_in_cell_mjcf(), "cell.xml");
  CollisionModel cm(model.get());
  std::mt19937 rng(3);
  const auto& lim = cm.kinematics(0).limits();
  std::vector<ArmConfig> qs(256);
  for (auto& q : qs)
    for (int i = 0; i < kDof; ++i)
      q[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
  WorldCollisionState w;
  w.other_arm = cm.kinematics(1).home();
  std::size_t k = 0;
  int hits = 0;
  for (auto _ : state) hits += cm.in_collision(0, qs[k++ % qs.size()], w);
  state.counters["collision_fraction"] =
      benchmark::Counter(hits, benchmark::Counter::kAvgIterations);
}

void BM_SolveIk(benchmark::State& state) {
  ArmKinematics kin(0);
  const auto target = top_down_tcp_pose({L::kBinX, L::kBinY[4], L::kBinFloorZ + 0.15}, 0.3);
  int ok = 0;
  for (auto _ : state) ok += kin.solve_ik(target, kin.home()).ok();
  benchmark::DoNotOptimize(ok);
}

void BM_Fk(benchmark::State& state) {
  ArmKinematics kin(0);
  ArmConfig q = kin.home();
  for (auto _ : state) {
    q[1] += 1e-6;
    benchmark::DoNotOptimize(kin.tcp_pose(q));
  }
}

BENCHMARK(BM_InCollision);
BENCHMARK(BM_SolveIk);
BENCHMARK(BM_Fk);

// Budget 1000 ms per query. RRTConnect is the default planner; the others for comparison
// (select with --benchmark_filter=PickPlace/RRTConnect). "/planner" variants skip the straight-line
// shortcut, so the planner runs on every query.
const bool registered = [] {
  for (bool direct : {true, false})
    for (const char* p : {"RRTConnect", "KPIECE1", "BITstar"})
      benchmark::RegisterBenchmark(
          (std::string("BM_PickPlace/") + p + (direct ? "" : "/planner")).c_str(),
          pick_place_planning, std::string(p), direct)
          ->Arg(1000)
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
