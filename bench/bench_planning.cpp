// RAE-Plan: rollouts per second on a toy domain (a nested acting::Engine over a cloned state and
// an in-memory platform), and the speed-up of one decision from 1 to 2 threads with a CPU-bound
// rollout (a fixed amount of arithmetic standing in for a simulation).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "raekit/acting/engine.hpp"
#include "raekit/acting/program.hpp"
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
    rng_ = planning::splitmix64(rng_);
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
    for (std::size_t i = 0; i < work; ++i) x = planning::splitmix64(x);
    benchmark::DoNotOptimize(x);
    return planning::RolloutOutcome{(x & 3) != 0, 1.0 + static_cast<double>(x % 5), 0.0};
  };
}

void BM_ToyDecision(benchmark::State& st) {
  const MethodLibrary lib = toy_library();
  planning::RaePlanOptions o;
  o.samples = 16;
  o.threads = static_cast<std::size_t>(st.range(0));
  planning::RaePlanSelector sel(toy_rollout(lib), o, 1);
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
BENCHMARK(BM_ToyDecision)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_BusyDecision(benchmark::State& st) {
  planning::RaePlanOptions o;
  o.samples = 16;
  o.threads = static_cast<std::size_t>(st.range(0));
  planning::RaePlanSelector sel(busy_rollout(200000), o, 1);
  const MethodLibrary lib = toy_library();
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
BENCHMARK(BM_BusyDecision)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
