#pragma once
/// The method selectors `raekit run --engine NAME` can use, by name: a small registry so that
/// another engine (e.g. "rae-plan") is added without touching the domain's code. "rae" (RAE's
/// arbitrary choice, planning::ArbitrarySelector(seed)), "rae-plan" (planning::RaePlanSelector
/// over domain::make_kitting_rollout, options from SelectorContext::plan) and "upom"
/// (planning::UpomSelector over the same rollouts, options from SelectorContext::upom) are built
/// in.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "raekit/acting/engine.hpp"
#include "raekit/acting/method.hpp"
#include "raekit/acting/selector.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/rollout.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/common/params.hpp"
#include "raekit/planning/rae_plan.hpp"
#include "raekit/planning/upom.hpp"
#include "raekit/sim/scene.hpp"

#include <nlohmann/json.hpp>

namespace raekit::domain {

/// What a selector factory may use.
struct SelectorContext {
  std::uint64_t seed = 1;
  const acting::MethodLibrary* library = nullptr;  ///< the operational models
  double time_limit = -1.0;                        ///< the trial's (public) time limit
  /// The static cell's scene options (scene files, the run's timestep). No engine is given the
  /// run's cell: its part registry is ground truth (the true parts, their poses, faulty flags
  /// and schedule). A planner builds its own cells from these and its belief
  /// (sim::build_pool_cell, as domain::make_kitting_rollout does).
  sim::SceneOptions scene = {};
  /// The trial as the agent knows it: sim::rollout_trial of the file (its settings; no parts,
  /// belt schedule, faulty list, drop regions, blackout or orders: ground truth or not yet
  /// announced).
  const orders::Trial* trial = nullptr;
  const MethodOptions* methods = nullptr;  ///< the tunables `library` was built with
  planning::RaePlanOptions plan = {};      ///< look-ahead options (--threads, --samples, ...)
  planning::UpomOptions upom = {};         ///< UPOM's options (--rollouts, --exploration, ...)
  bool rollout_arrivals = true;    ///< rollouts sample belt arrivals (RunOptions)
  bool sleep = false;              ///< rollout worlds let resting parts sleep (RunOptions)
  double drop_region_prior = 0.5;  ///< rollouts' drop-region prior (RunOptions)
  RolloutFidelity rollout_fidelity = {};  ///< rollouts' physics, and a shadow's (RunOptions)
  /// Writes a domain event to the run's trace ({"k":"event","event":name,...}); empty: no trace.
  std::function<void(const std::string& name, nlohmann::json fields)> trace;
};

/// A built selector, with optional counters the run reports.
struct EngineSelector {
  std::unique_ptr<acting::MethodSelector> selector;
  std::function<double()> planning_time;  ///< wall s spent planning (empty: 0)
  std::function<long()> rollouts;         ///< simulated rollouts (empty: 0)
  std::function<long()> planned_decisions;  ///< decisions that ran rollouts (empty: 0)
  /// Called once with the run's engine before its first step (empty: nothing), e.g. to add a
  /// listener that traces what became of the planned decisions.
  std::function<void(acting::Engine&)> attach;
};

using SelectorFactory = std::function<EngineSelector(const SelectorContext&)>;

/// Where an engine's parameters live: the run's options it may bind (RunOptions' fields).
struct EngineParamTargets {
  planning::RaePlanOptions* plan = nullptr;
  bool* rollout_arrivals = nullptr;
  double* drop_region_prior = nullptr;
  planning::UpomOptions* upom = nullptr;
  RolloutFidelity* rollout_fidelity = nullptr;
};
/// Declares an engine's parameters in a ParamSet, bound to `targets` (OMPL's ParamSet: each
/// planner declares its own; `raekit run --param NAME=VALUE` sets them, `raekit engines` lists).
using ParamDeclarer = std::function<void(ParamSet&, const EngineParamTargets&)>;

/// What `raekit engines` says of an engine.
struct EngineInfo {
  std::string description;
  ParamDeclarer params;  ///< empty: no parameters
};

/// Registers (or replaces) engine `name`. Call it from a static registrar
/// (RAEKIT_REGISTER_ENGINE) in the engine's own translation unit, linked into the binary.
void register_engine(const std::string& name, SelectorFactory factory, EngineInfo info = {});
/// The description and parameters of engine `name`; InputError when unknown.
[[nodiscard]] EngineInfo engine_info(const std::string& name);
/// Engine `name`'s parameters bound to `targets` (every target must be set); InputError when
/// the engine is unknown.
[[nodiscard]] ParamSet engine_params(const std::string& name, const EngineParamTargets& targets);
/// Is `name` a registered engine?
[[nodiscard]] bool engine_known(const std::string& name);
/// The registered engine names, sorted.
[[nodiscard]] std::vector<std::string> engine_names();
/// Builds engine `name`; throws InputError("engine", 0, "unknown engine ...") when unknown.
[[nodiscard]] EngineSelector make_selector(const std::string& name, const SelectorContext& ctx);

struct EngineRegistrar {
  EngineRegistrar(const std::string& name, SelectorFactory factory) {
    register_engine(name, std::move(factory));
  }
};

}  // namespace raekit::domain

#define RAEKIT_ENGINE_CONCAT2(a, b) a##b
#define RAEKIT_ENGINE_CONCAT(a, b) RAEKIT_ENGINE_CONCAT2(a, b)
/// RAEKIT_REGISTER_ENGINE("rae-plan", [](const raekit::domain::SelectorContext& c) {...});
#define RAEKIT_REGISTER_ENGINE(name, factory)                                        \
  static const ::raekit::domain::EngineRegistrar RAEKIT_ENGINE_CONCAT(raekit_engine_, \
                                                                      __LINE__){name, factory}
