#pragma once
/// A generic RAE-Plan rollout: a second acting::Engine over the cloned state, with the domain's
/// MethodLibrary, a simulated Platform built per rollout, and ArbitrarySelector(rollout seed) for
/// the nested choices (the fallback selector), or the request's NestedPolicy when it has one
/// (UPOM), which may also cut the rollout short. The first choice for the task is forced to the
/// candidate being evaluated; the rollout runs it to its end, its failure, the depth limit or the
/// horizon.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include "raekit/acting/method.hpp"
#include "raekit/acting/platform.hpp"
#include "raekit/acting/state.hpp"
#include "raekit/planning/rae_plan.hpp"

namespace raekit::planning {

/// A platform simulating commands for one rollout.
struct SimulatedPlatform {
  /// Receives the nested engine's commands (owned by the rollout).
  std::unique_ptr<acting::Platform> platform;
  /// Simulated seconds elapsed since the rollout started (empty: engine steps are the clock).
  std::function<double()> sim_time = {};
  /// Called after every nested engine step, e.g. to advance a physics world (empty: nothing).
  std::function<void()> advance = {};
  /// Why the simulated platform cannot go on, checked after every step (e.g. its physics went
  /// unstable): the rollout ends at once as a failure with that reason ("" or empty: it goes
  /// on). Without it an unstable World froze its clock and the rollout ran to max_steps.
  std::function<std::string()> broken = {};
  /// Keeps whatever the platform refers to alive for the rollout (e.g. a World).
  std::shared_ptr<void> keep_alive = {};
};

/// Builds the platform of one rollout over its cloned `state`, seeded with the rollout's seed;
/// `worker` identifies the pool thread (per-worker resources), not the result.
using PlatformFactory =
    std::function<SimulatedPlatform(acting::State& state, const RolloutRequest& request)>;

/// Options of make_engine_rollout.
struct EngineRolloutOptions {
  /// Nested engine steps at most (then the rollout is truncated, unsuccessful).
  std::size_t max_steps = 100000;
  /// When false (default), the candidate failing (a Retry of the task) ends the rollout as a
  /// failure: the candidate itself is evaluated. When true, the nested engine retries the task
  /// with other methods (chosen by the fallback selector), estimating "this method first".
  bool retry_candidate = false;
  /// A domain estimate of the cost still to go for `task` (the rollout's root task) in `state`,
  /// called only when a nested policy cuts the rollout (UPOM's heuristic at the depth cut).
  /// Empty: 0.
  std::function<double(const acting::Task& task, const acting::State& state)> cost_to_go = {};

  /// Throws std::invalid_argument when max_steps is 0.
  void validate() const;
};

/// A RolloutFn over a nested engine. `library` must outlive the function and be safe to read from
/// several threads (MethodLibrary::instances is const); `factory` is called concurrently.
/// Throws std::invalid_argument for invalid options or an empty factory.
[[nodiscard]] RolloutFn make_engine_rollout(const acting::MethodLibrary& library,
                                            PlatformFactory factory,
                                            EngineRolloutOptions options = {});

}  // namespace raekit::planning
