#pragma once
/// One run of an order file: build the cell, step the World, feed the Belief, post the announced
/// orders to RAE, score the deliveries at the end (the ONLY ground-truth read, by the scorer).
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "raekit/acting/engine.hpp"
#include "raekit/common/params.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/rollout.hpp"
#include "raekit/metrics/result.hpp"
#include "raekit/planning/rae_plan.hpp"
#include "raekit/planning/upom.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::domain {

/// How the cell is simulated: "fast" (the default: resting parts asleep, about 2.5x cheaper) or
/// "full" (every part integrated, the reference that DomainPhysicsSlow compares fast against:
/// same scores, final poses within ARIAC's tolerance). A coarser timestep was measured and
/// rejected (docs/physics.md, "Physics settings").
struct PhysicsOptions {
  /// MuJoCo's timestep (s); the 10 ms control period must be a whole number of them.
  double timestep = kSceneTimestep;
  /// Parts at rest sleep in the World and in rollouts (sim::WorldOptions::sleep).
  bool sleep = true;

  static constexpr double kSceneTimestep = 0.002;  ///< the scene file's own (scenes/cell.xml)
  /// The reference physics: the scene's timestep, every part integrated.
  [[nodiscard]] static PhysicsOptions full() { return {kSceneTimestep, false}; }
  /// Resting parts asleep (sim::WorldOptions::sleep), the scene's timestep (the default).
  [[nodiscard]] static PhysicsOptions fast() { return {kSceneTimestep, true}; }
  /// Throws InputError unless 0 < timestep <= 10 ms and 10 ms is a whole number of timesteps.
  void validate() const;
  /// {"timestep": s, "sleep": bool}, for the result JSON.
  [[nodiscard]] nlohmann::json to_json() const;
};

/// Options of a run.
struct RunOptions {
  std::string order;          ///< trial YAML path
  std::string engine = "rae"; ///< a registered engine (engines.hpp)
  std::uint64_t seed = 1;     ///< world, sensors, planner and selector seed
  std::string trace;          ///< trace.jsonl path ("" = none)
  bool quiet = false;         ///< no progress on stderr
  double max_time = 0.0;      ///< max simulated seconds (0: time limit + 5 s, or 1500 s)
  /// Max wall-clock seconds of the run loop (0: none); checked between control steps, so one
  /// long planning decision can overrun it by its own length. RunResult::stopped says so.
  double max_wall = 0.0;
  int order_retries = 2;      ///< fulfil_order re-posted this many times after a failure
  MethodOptions methods;      ///< tunables of the operational models
  planning::RaePlanOptions plan;  ///< look-ahead options (engines that plan, e.g. "rae-plan")
  planning::UpomOptions upom;     ///< UPOM's options ("upom"; docs/upom.md)
  /// rae-plan's rollouts sample future belt arrivals from the belief's belt prior (false: nothing
  /// arrives in a rollout; an ablation).
  bool rollout_arrivals = true;
  /// rae-plan: probability that a spot where a grip was lost is a drop region in a rollout.
  double drop_region_prior = 0.5;
  /// rae-plan/upom: the rollouts' fidelity (full: as the cell; kinematic: quiet arm transits
  /// followed kinematically), and a shadow look-ahead's. The run's own World is always full.
  RolloutFidelity rollout_fidelity;
  /// The physics the run's World and its rollouts step (docs/physics.md, "Physics settings").
  PhysicsOptions physics;
  /// The chosen engine's declared parameters, bound to these options' fields (engines.hpp:
  /// engine_params); InputError when the engine is unknown.
  [[nodiscard]] ParamSet engine_params();
  /// Throws InputError for an empty order path, negative max_time, max_wall or order_retries, a
  /// drop_region_prior outside [0, 1], or invalid look-ahead options.
  void validate() const;
};

/// What one arm is doing, from the agenda: the refinement that runs a command on it.
struct ArmActivity {
  std::string task;     ///< "get_part(1, gear_part)" ("" = idle)
  std::string method;   ///< the method instance refining it
  std::string command;  ///< the running command, "move_above(1, ...)"
  /// When nothing runs for the arm (task ""): the command its stack (one that commanded this arm
  /// before) runs now for no arm, e.g. "deliver(2)": the arm waits for it. "" = truly idle.
  std::string waits_for = {};
};

/// A kit (one shipment) as the agent holds it, for viewers (render::ShipmentView).
struct KitStatus {
  std::string order;        ///< the order id (an update's id once it replaced the original)
  int shipment = 0;
  std::string destination;  ///< "agv1", "agv2", "any"
  int agv = 0;              ///< the tray it is built on; 0 = not chosen yet
  bool delivered = false;   ///< its AGV is back from the delivery
  bool cancelled = false;   ///< replaced by an update
};

/// What each arm is doing, from the agenda, tick after tick (the overlay's arm lines). An arm
/// command (move_above(1, ...)) names its arm. A command without one (sense, wait) runs for the
/// arm of its refinement: the nearest element whose task or method names an arm (get_part(2, ..),
/// m_direct(1), ...), or, for a sense, the arm its stack commanded last (the QC check of a part
/// just placed: the arm waits over the tray). deliver(agv) drives no arm: an arm that its stack
/// commanded before waits for it (ArmActivity::waits_for). An arm is idle only when nothing in the
/// agenda runs for it.
class ArmActivityTracker {
 public:
  /// Call once per tick with the engine's agenda.
  std::array<ArmActivity, 2> update(const std::vector<acting::RefinementStack>& agenda);

 private:
  std::map<acting::StackId, int> last_arm_;  ///< per live stack: the arm it commanded last
  std::map<acting::StackId, std::array<bool, 2>> commanded_;  ///< per live stack: arms it drove
};

/// The run as a viewer sees it after a tick (for overlays; never fed back to the agent).
struct RunStatus {
  double time = 0.0;                ///< sim time (s)
  std::string summary;              ///< one line: "t=12.3 fulfil_order(order_0) / ..."
  std::string order;                ///< the order being fulfilled ("" = idle)
  std::array<ArmActivity, 2> arms;  ///< arm 1, arm 2
  int score = 0;       ///< score of the shipments delivered so far (scorer, ground truth)
  int max_score = 0;   ///< the announced orders' maximum score so far
  int deliveries = 0;  ///< shipments delivered so far
  std::vector<KitStatus> kits;  ///< the belief's kits, in its order
  int year = 2019;              ///< the trial's ARIAC year (its scorer's rules)
};

/// Callbacks for renderers and tools (they must not change results).
struct RunHooks {
  /// Called after every tick with the World and the run's status.
  std::function<void(const sim::World&, const RunStatus& status)> on_tick;
};

/// Runs the order. Throws InputError for a bad order file or option (exit 2) and
/// std::runtime_error / std::exception for internal failures (exit 1).
[[nodiscard]] metrics::RunResult run_order(const RunOptions& options, const RunHooks& hooks = {});

/// Which of the agent's delivery records each World delivery belongs to (`delivered`: its AGV
/// and time, in the World's order): the latest record on that AGV made at or before it and after
/// the previous match. A record whose deliver command failed at its start (no AGV at the
/// station) is so superseded by the next on that AGV and shifts no credit. nullptr: none.
[[nodiscard]] std::vector<const DeliveryRecord*> match_deliveries(
    const std::vector<DeliveryRecord>& records,
    const std::vector<std::pair<int, double>>& delivered);

}  // namespace raekit::domain
