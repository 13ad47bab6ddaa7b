#pragma once
/// RAE-Plan rollouts for kitting: each rollout sets up a belief world (sim/belief_world.hpp) from
/// the cloned Belief over a rollout cell built from the static cell and the belief alone (never
/// from ground truth: make_kitting_rollout is not given the true parts), runs the candidate method to its end (or the
/// horizon) through an exec::CellPlatform and a nested acting::Engine with the domain's
/// MethodLibrary (nested choices: ArbitrarySelector(rollout seed)), and returns success and cost.
#include <memory>
#include <optional>
#include <string>

#include "raekit/acting/method.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/exec/platform.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/planning/engine_rollout.hpp"
#include "raekit/planning/rae_plan.hpp"
#include "raekit/sim/belief_world.hpp"
#include "raekit/sim/scene.hpp"

namespace raekit::domain {

/// How a rollout's World is simulated (`--rollout-physics`, engine parameter rollout_physics).
enum class RolloutPhysics {
  /// Every period integrated, as in the cell.
  full,
  /// Quiet periods advanced kinematically (sim::WorldOptions::kinematic): arm transits and
  /// retreats follow their planned trajectory with the held part under the cup while nothing
  /// else can move or be touched; grasps, places, drops, the belt and anything near a moving
  /// arm stay physics. Never the cell's own.
  kinematic,
};
/// "full" / "kinematic".
[[nodiscard]] const char* to_string(RolloutPhysics p);
/// Inverse of to_string; throws std::invalid_argument for another name.
[[nodiscard]] RolloutPhysics rollout_physics_from_string(const std::string& name);

/// The fidelity of a planning engine's rollouts (engine parameters rollout_physics and
/// shadow_physics), and another one to measure it against.
struct RolloutFidelity {
  RolloutPhysics physics = RolloutPhysics::full;
  /// When set, a second look-ahead with rollouts of this physics (same options and seeds)
  /// evaluates every decision the engine plans, and the trace says where it would have chosen
  /// otherwise ("plan_shadow" events). The run follows the engine's own choices, so it is the
  /// run without a shadow, bit for bit; only its wall time grows. A measurement of how often a
  /// cheaper fidelity changes the choice (scripts/compare_fidelity), never a mode to run in.
  std::optional<RolloutPhysics> shadow;
};

/// Options of the kitting rollouts.
struct KittingRolloutOptions {
  /// Seed replaced by the rollout's. The sensors run, so that `sense` commands complete on their
  /// reports as in the cell; the QC, belt camera and break beam reports reach the rollout's
  /// belief, the bin and tray cameras' do not (without sensors
  /// every sense timed out, failing each rollout of a belt pick by arm1, which shows the part to
  /// the belt camera, and of any method that runs QC).
  sim::BeliefWorldOptions world = [] {
    sim::BeliefWorldOptions w;
    w.sensors = true;
    return w;
  }();
  exec::PlatformOptions platform = {};     ///< seed replaced by the rollout's
  planning::EngineRolloutOptions engine = {};
  /// Simulated seconds a rollout may run at most (also when RaePlanOptions::horizon_s is 0).
  double max_sim_s = 90.0;
  /// One belief World per pool worker, built once and reset per rollout (World::reset), instead
  /// of a new World per rollout. Same results either way (tested); much cheaper. A worker builds
  /// a new World when a rollout needs another rollout cell (sim::pool_capacity changed).
  bool reuse_worlds = true;
  /// UPOM's cost-to-go at a depth cut (kitting_cost_to_go): the mean command cost of one
  /// transfer, pick to place. 30: the m_direct rollouts measured in docs/rae_plan.md cost
  /// 20-40.
  double transfer_cost = 30.0;
  /// The static cell's scene options (scene files, timestep: the run's), for the rollout cells.
  /// Their part counts are sim::pool_capacity's, never the trial's.
  sim::SceneOptions scene = {};
  /// The rollout Worlds' fidelity (sets world.world.kinematic for each rollout).
  RolloutPhysics physics = RolloutPhysics::full;

  /// Throws std::invalid_argument for invalid nested options or a non-positive max_sim_s.
  void validate() const;
};

/// The belief as the belief world needs it: believed parts (belt parts predicted to now; held
/// parts under their arm; QC-reported faulty parts as known faulty, the others unknown), the
/// arms' measured configurations, the belt prior's arrivals expected within `horizon_s`
/// (Belief::belt_prior) and the drop spots not refuted (Belief::drop_sightings).
[[nodiscard]] sim::BeliefSnapshot snapshot_of(const Belief& belief, double horizon_s = 90.0);

/// UPOM's heuristic at a depth cut of a rollout whose root task is `task`: the slots `task` still
/// has to fill in `belief` times `transfer_cost`, a pending slot whose product type an arm holds
/// counting half (picked, not placed). A task naming a slot (transfer, fill_slot, place_part:
/// order, shipment, slot) counts that slot; one naming a kit (build_kit: order, shipment) its
/// pending slots; fulfil_order(order) those of its live kits; any other task (get_part,
/// recover_part, ...) 0: nothing of a kit is known to remain for it.
[[nodiscard]] double kitting_cost_to_go(const acting::Task& task, const Belief& belief,
                                        double transfer_cost);

/// A RolloutFn for RaePlanSelector over the kitting cell. `trial` is the public trial (only
/// what sim::rollout_trial keeps is used); `library` must outlive the function. The state of
/// each request must be a Belief. Each rollout's World is built over the rollout cell
/// sim::build_pool_cell(sim::pool_capacity(snapshot_of(belief))) with options.scene: the static
/// cell and the belief, nothing of the true parts (the cells are compiled once per capacity and
/// kept for the function's life; each worker keeps its World over the cell it used last).
/// Thread-safe: each pool worker has its own World (reset per rollout, or built per rollout
/// without reuse_worlds) and each rollout its own platform. Throws std::invalid_argument for
/// invalid options.
[[nodiscard]] planning::RolloutFn make_kitting_rollout(orders::Trial trial,
                                                       const acting::MethodLibrary& library,
                                                       KittingRolloutOptions options = {});

}  // namespace raekit::domain
