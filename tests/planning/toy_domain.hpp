#pragma once
// The toy domain of the planning tests (no simulation): a counter state, commands whose cost and
// failure are configured per name, and a MemoryPlatform per rollout. Shared by the RAE-Plan and
// UPOM tests.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "acting/memory_platform.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/acting/program.hpp"
#include "raekit/common/random.hpp"
#include "raekit/planning/engine_rollout.hpp"

namespace raekit::planning::testing {

using namespace raekit::acting;
using acting::testing::MemoryPlatform;

struct Toy : CloneableState<Toy> {
  int parts = 1;      ///< consumed by "use"
  int delivered = 0;  ///< incremented by "deliver"
};

/// How the toy commands behave, on the real platform and in rollouts alike. "flaky<i>" fails
/// with probability p[i], drawn from `seed` (the rollout's stream, or the real run's).
struct ToyModel {
  std::map<std::string, double> cost;
  std::map<std::string, double> fail_p;
  std::set<std::string> always_fail;

  void configure(MemoryPlatform& p, std::uint64_t seed) const {
    for (const auto& [c, v] : cost) p.set_cost(c, v);
    for (const auto& c : always_fail) p.fail_always(c, "broken");
    auto rng = std::make_shared<std::uint64_t>(seed);
    for (const auto& [c, prob] : fail_p) {
      p.fail_when(c, [rng, prob](const Command&, const State&) -> std::optional<std::string> {
        *rng = splitmix64(*rng);
        const double u = to_unit(*rng);
        if (u < prob) return std::string("flaked");
        return std::nullopt;
      });
    }
    p.on_done("use", [](State& s, const Command&) { state_as<Toy>(s).parts -= 1; });
    p.on_done("deliver", [](State& s, const Command&) { state_as<Toy>(s).delivered += 1; });
  }

  [[nodiscard]] PlatformFactory factory() const {
    return [model = *this](State& state, const RolloutRequest& r) {
      SimulatedPlatform sim;
      auto p = std::make_unique<MemoryPlatform>(state);
      model.configure(*p, r.seed);
      sim.platform = std::move(p);
      return sim;
    };
  }
};

inline MethodTemplate method(const std::string& name, const std::string& task, std::vector<Stmt> body,
                      Applicability applicable = {}) {
  return MethodTemplate{.name = name, .task = task, .applicable = std::move(applicable),
                        .body = program(std::move(body))};
}

inline Applicability has_parts() {
  return [](const Task&, const Values&, const State& s) { return state_as<Toy>(s).parts > 0; };
}

/// Runs `tasks` posts of task t with `selector` on a real MemoryPlatform; returns the engine's
/// outcomes' success flags.
inline std::vector<bool> run_real(const MethodLibrary& lib, const ToyModel& model, MethodSelector& sel,
                           int tasks, Toy& state, std::vector<std::string>* trace = nullptr) {
  MemoryPlatform platform(state);
  model.configure(platform, 12345);
  TraceRecorder rec;
  Engine engine(lib, platform, sel, state);
  engine.add_listener(rec);
  for (int i = 0; i < tasks; ++i) engine.post_task({"t", {}});
  engine.run(10000);
  EXPECT_TRUE(engine.idle());
  std::vector<bool> ok;
  for (const auto& o : engine.outcomes()) ok.push_back(o.success);
  if (trace) *trace = rec.lines();
  return ok;
}

/// A stochastic domain with four methods of different reliability and cost, and nested choices.
struct Stochastic {
  MethodLibrary lib;
  ToyModel model;
  Stochastic() {
    for (int i = 0; i < 4; ++i) {
      const std::string c = "flaky" + std::to_string(i);
      lib.add(method("m" + std::to_string(i), "t", {cmd(c), subtask("u"), cmd("deliver")}));
      model.fail_p[c] = 0.2 * i + 0.1;
      model.cost[c] = 4.0 - i;
    }
    lib.add(method("u_a", "u", {cmd("flaky_ua")}));
    lib.add(method("u_b", "u", {cmd("ub")}));
    model.fail_p["flaky_ua"] = 0.3;
  }
};


}  // namespace raekit::planning::testing
