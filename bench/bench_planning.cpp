// RAE-Plan: rollouts per second on a toy domain (a nested acting::Engine over a cloned state and
// an in-memory platform), and the speed-up of one decision from 1 to 2 threads with a CPU-bound
// rollout (a fixed amount of arithmetic standing in for a simulation). Then the real thing:
// kitting rollouts (get_part in a reset belief world of orders/default.yaml: MuJoCo, motion
// planning, the nested engine) per second, and one kitting decision on 1 and 2 threads (the
// speed-up is the ratio of their times), each with full and with kinematic rollout physics. The kitting setup (cell, worker Worlds) is built once,
// outside the timings.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "raekit/acting/engine.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/rollout.hpp"
#include "raekit/exec/platform.hpp"
#include "raekit/exec/run_loop.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/acting/program.hpp"
#include "raekit/common/random.hpp"
#include "raekit/planning/engine_rollout.hpp"
#include "raekit/planning/rae_plan.hpp"

using namespace raekit;
using namespace raekit::acting;

namespace {

struct Toy : CloneableState<Toy> {
  int done = 0;
};

/// Commands finish at their first poll; "flaky" fails with probability 0.3 from the seed.
class ToyPlatform final : public Platform {
 public:
  explicit ToyPlatform(std::uint64_t seed) : rng_(seed) {}
  CommandId start(const Command& c) override {
    rng_ = raekit::splitmix64(rng_);
    const bool fail = c.name == "flaky" && (rng_ >> 11) * 0x1.0p-53 < 0.3;
    runs_.push_back(fail);
    return runs_.size();
  }
  CommandStatus status(CommandId id) override {
    if (runs_.at(id - 1)) return {CommandState::failed, "flaked", 1.0};
    return {CommandState::done, "", 1.0};
  }

 private:
  std::uint64_t rng_;
  std::vector<bool> runs_;
};

MethodLibrary toy_library() {
  MethodLibrary lib;
  for (int i = 0; i < 4; ++i) {
    lib.add(MethodTemplate{.name = "m" + std::to_string(i), .task = "t",
                           .body = program({cmd("flaky"), subtask("u"), cmd("x"), cmd("x")})});
  }
  lib.add(MethodTemplate{.name = "u0", .task = "u", .body = program({cmd("flaky")})});
  lib.add(MethodTemplate{.name = "u1", .task = "u", .body = program({cmd("x")})});
  return lib;
}

planning::RolloutFn toy_rollout(const MethodLibrary& lib) {
  return planning::make_engine_rollout(lib, [](State&, const planning::RolloutRequest& r) {
    planning::SimulatedPlatform sim;
    sim.platform = std::make_unique<ToyPlatform>(r.seed);
    return sim;
  });
}

/// ~`work` splitmix64 rounds of CPU per rollout, then an outcome from the seed.
planning::RolloutFn busy_rollout(std::size_t work) {
  return [work](const planning::RolloutRequest& r) {
    std::uint64_t x = r.seed;
    for (std::size_t i = 0; i < work; ++i) x = raekit::splitmix64(x);
    benchmark::DoNotOptimize(x);
    planning::RolloutOutcome out;
    out.success = (x & 3) != 0;
    out.cost = 1.0 + static_cast<double>(x % 5);
    return out;
  };
}

/// Decisions of the toy task ("t") with `rollout`, 16 samples, st.range(0) threads.
void run_toy_decisions(benchmark::State& st, planning::RolloutFn rollout) {
  const MethodLibrary lib = toy_library();
  planning::RaePlanOptions o;
  o.samples = 16;
  o.threads = static_cast<std::size_t>(st.range(0));
  planning::RaePlanSelector sel(std::move(rollout), o, 1);
  Toy state;
  const auto cands = lib.instances({"t", {}}, state);
  std::uint64_t d = 0;
  for (auto _ : st) {
    ChoiceContext ctx;
    ctx.decision = d++;
    benchmark::DoNotOptimize(sel.choose({"t", {}}, cands, state, ctx));
  }
  st.counters["rollouts/s"] =
      benchmark::Counter(static_cast<double>(sel.stats().rollouts), benchmark::Counter::kIsRate);
}

void BM_ToyDecision(benchmark::State& st) {
  const MethodLibrary lib = toy_library();  // toy_rollout keeps a reference: outlives the run
  run_toy_decisions(st, toy_rollout(lib));
}
BENCHMARK(BM_ToyDecision)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_BusyDecision(benchmark::State& st) { run_toy_decisions(st, busy_rollout(200000)); }
BENCHMARK(BM_BusyDecision)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

/// default.yaml watched for 1 s by the agent: the belief a first get_part decision sees.
struct Kitting {
  orders::Trial trial = orders::load_trial(RAEKIT_SOURCE_DIR "/orders/default.yaml");
  sim::Cell cell = sim::build_cell(trial, 1);
  acting::MethodLibrary lib = domain::make_library();
  domain::Belief belief;
  acting::Task task{"get_part", {1, std::string("gear_part")}};
  std::vector<acting::MethodInstance> cands;
  Kitting() {
    sim::World world(cell.model, cell.parts, trial);
    exec::CellPlatform platform(world);
    exec::RunLoop loop(world, platform);
    loop.subscribe([this](const std::vector<sim::SensorReport>& r) { belief.observe(r); });
    for (int i = 0; i < 100; ++i) (void)loop.step();
    belief.set_time(world.time());
    for (int a = 0; a < 2; ++a)
      belief.set_arm(a + 1, world.gripping(a), world.arm_state(a).q, world.tcp_pose(a).xyz);
    cands = lib.instances(task, belief);
  }
  static Kitting& get() {
    static Kitting k;
    return k;
  }
};

/// Kitting rollouts of the first gear candidate, with the rollout physics st.range(0) (0 full,
/// 1 kinematic: docs/rae_plan.md, "Rollout physics").
domain::KittingRolloutOptions rollout_options(std::int64_t physics) {
  domain::KittingRolloutOptions o;
  o.physics = physics ? domain::RolloutPhysics::kinematic : domain::RolloutPhysics::full;
  return o;
}

void BM_KittingRollout(benchmark::State& st) {
  Kitting& k = Kitting::get();
  const planning::RolloutFn fn =
      domain::make_kitting_rollout(k.trial, k.lib, rollout_options(st.range(0)));
  auto request = [&](std::uint64_t seed) {
    planning::RolloutRequest r;
    r.task = k.task;
    r.method = k.cands.at(0);
    r.state = k.belief.clone();
    r.seed = seed;
    r.depth = 16;
    return r;
  };
  (void)fn(request(0));  // builds the worker's World (seconds): not a rollout's cost
  double sim = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : st) sim += fn(request(seed++)).sim_time;
  st.counters["rollouts/s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["sim_s/rollout"] = sim / static_cast<double>(st.iterations());
}
BENCHMARK(BM_KittingRollout)
    ->ArgName("kinematic")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(6)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

/// One get_part decision (4 candidate gears x 2 samples = 8 rollouts) on st.range(0) threads,
/// with full (st.range(1) = 0) or kinematic rollouts.
void BM_KittingDecision(benchmark::State& st) {
  Kitting& k = Kitting::get();
  planning::RaePlanOptions o;
  o.samples = 2;
  o.threads = static_cast<std::size_t>(st.range(0));
  planning::RaePlanSelector sel(
      domain::make_kitting_rollout(k.trial, k.lib, rollout_options(st.range(1))), o, 1);
  acting::ChoiceContext warm;
  warm.decision = 1000;
  (void)sel.choose(k.task, k.cands, k.belief, warm);  // builds the workers' Worlds
  const auto before = sel.stats().rollouts;
  std::uint64_t d = 0;
  for (auto _ : st) {
    ChoiceContext ctx;
    ctx.decision = d++ % 2;  // the same decisions on 1 and 2 threads
    benchmark::DoNotOptimize(sel.choose(k.task, k.cands, k.belief, ctx));
  }
  st.counters["rollouts/s"] = benchmark::Counter(
      static_cast<double>(sel.stats().rollouts - before), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KittingDecision)
    ->ArgNames({"threads", "kinematic"})
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
