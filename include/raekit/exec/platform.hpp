#pragma once
/// CellPlatform: the acting::Platform of the simulated kitting cell. It executes the commands of
/// exec/commands.hpp on a sim::World without ever stepping it: the run loop (exec/run_loop.hpp)
/// steps the World and calls update() once per period, so the two arms' commands run
/// concurrently and nothing blocks the simulation loop.
///
/// The platform sees only what the agent may see: the World's proprioception (arm_state,
/// gripping, tcp_pose, agv_phase), the contacts of the arms (read-only, exec/geometry.hpp) and the
/// sensor reports forwarded by the run loop. It never reads or exposes ground_truth().
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "raekit/acting/platform.hpp"
#include "raekit/exec/commands.hpp"
#include "raekit/exec/geometry.hpp"
#include "raekit/motion/collision.hpp"
#include "raekit/motion/planner.hpp"
#include "raekit/motion/trajectory.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::exec {

/// Options of CellPlatform.
struct PlatformOptions {
  /// Seed of the planning queries: query k is seeded from (seed, k) (see docs/commands.md).
  std::uint64_t seed = 1;
  /// Planner options. RRTConnect stops at its first exact solution or after max_iterations,
  /// so the result does not depend on the machine's speed; time_limit is only a safety cap. A
  /// query that exhausts either fails with "planning cap hit" and is counted in
  /// planner_cap_hits().
  motion::PlannerOptions planner = default_planner();
  /// Planned transits (move_above, move_home, rail) with an empty cup: the UR10's limits. With
  /// grasp_scale 0.8, a bin transfer's median fell from 18.7 s to 15.6 s (17 ARIAC 2019 trials,
  /// seed 1; docs/commands.md). Half of them before: at x 1.0 links once brushed parts on the
  /// trays when leaving them (tracking error max 11 mm against 5.6 mm), an agent since mended.
  motion::TrajectoryLimits transit_limits = motion::TrajectoryLimits::defaults();
  /// Planned transits while the cup grips a part (measured at the start of the command), which
  /// includes the transit of a discard, whose part is let go on the way and flies on with the
  /// cup's velocity: at the UR10's limits held parts were lost in transit and thrown parts
  /// landed on the trays.
  motion::TrajectoryLimits carry_limits = motion::TrajectoryLimits::defaults().scaled(0.5);
  /// The reference of the Cartesian moves below (was also the transit limits).
  motion::TrajectoryLimits limits = motion::TrajectoryLimits::defaults().scaled(0.5);
  /// descend_to (the place: down to the release height) uses limits.scaled(cartesian_scale):
  /// slow, so the part is put down where it was aimed. At 0.6 a gear was put down 3 cm off its
  /// target (ARIAC sample.yaml); at 0.5 (the place 2.9 -> 1.7 s) gears landed off their targets
  /// on generated trials and were lost (docs/commands.md).
  double cartesian_scale = 0.3;
  /// approach and retreat (the grasp: down to the first contact, and straight up after a grasp
  /// or a release) use limits.scaled(grasp_scale). A part on the moving belt slides under a
  /// waiting cup and is dragged by the belt until it is lifted clear: at 0.3 the belt towed the
  /// arm into a tracking error, or the part slid off-centre and fell in transit, with every
  /// pulley (0.6 kg) gripped there. 0.8 since the faster transits (0.6 before: the lift took
  /// 2.0 s, now 1.5 s).
  double grasp_scale = 0.8;
  motion::CartesianOptions cartesian;
  /// Tracking monitor: fail when the TCP error exceeds tcp_error (m) or a joint error exceeds
  /// joint_error (rad) for longer than error_duration (s).
  double tcp_error = 0.05, joint_error = 0.2, error_duration = 0.2;
  /// Timeout of a motion: duration x timeout_factor + timeout_extra (s).
  double timeout_factor = 2.0, timeout_extra = 2.0;
  /// Minimum clearance (m) between the arms' geoms of a planned motion: a motion (or goal)
  /// closer to the other arm's committed motion is refused ("arm conflict").
  double arm_margin = 0.05;
  /// Run-time proximity monitor: an arm whose measured or look-ahead configuration comes closer
  /// than this to the other arm (while getting closer) is stopped, holding its measured
  /// configuration, and its command fails ("arm proximity"). Below arm_margin, so tracking
  /// deviations of a planned motion do not trigger it.
  double stop_margin = 0.03;
  double proximity_lookahead = 0.3;  ///< s of reference look-ahead of the proximity monitor
  double conflict_sample = 0.05;     ///< s between sampled configurations in conflict checks
  /// Suction settle time (s) before suction on/off is done.
  double suction_settle = 0.2;
  /// A sense command fails when no report of its camera arrives within this time (s).
  double sense_timeout = 2.0;
  /// A deliver command fails when the AGV is not back at its station within this time (s).
  double deliver_timeout = 40.0;
  /// Conservative stand-in for a held part in transit planning (box half extents, hanging
  /// below the cup): the platform does not know which part it holds.
  Eigen::Vector3d held_half_extents = Eigen::Vector3d(0.115, 0.115, 0.036);
  /// Bodies on joints treated as static obstacles at their initial pose (the AGVs at station).
  std::vector<std::string> static_bodies = {"agv1", "agv2"};

  [[nodiscard]] static motion::PlannerOptions default_planner();
  /// Throws std::invalid_argument for non-positive or non-finite values.
  void validate() const;
};

/// The execution platform of the simulated cell.
class CellPlatform : public acting::Platform {
 public:
  /// Builds the collision model from the World's model (static bodies at their current pose).
  /// Throws std::invalid_argument for bad options.
  explicit CellPlatform(sim::World& world, PlatformOptions options = {});
  /// The same over `collision`, a model built by collision_model_for(world.model(), options):
  /// it is immutable, so the platforms of many Worlds over one model (a rollout each) share it
  /// instead of building it each (a few % of a kinematic rollout). Throws std::invalid_argument
  /// for bad options or a null model.
  CellPlatform(sim::World& world, PlatformOptions options,
               std::shared_ptr<const motion::CollisionModel> collision);
  ~CellPlatform() override;
  CellPlatform(const CellPlatform&) = delete;
  CellPlatform& operator=(const CellPlatform&) = delete;

  /// Validates the arguments and starts the command: arm motions are planned here (synchronous,
  /// wall time accumulated in planning_time(), no simulated time passes). Never throws for bad
  /// commands: they report failed with a reason.
  [[nodiscard]] acting::CommandId start(const acting::Command& command) override;
  /// running / done / failed, reason, cost, result (see docs/commands.md). Unknown id: failed.
  [[nodiscard]] acting::CommandStatus status(acting::CommandId id) override;
  /// Stops the command (an arm holds its current configuration); it reports failed "cancelled".
  void cancel(acting::CommandId id) override;

  /// Advance every running command by one period: call once after each World::step().
  void update();
  /// Sensor reports of the last step (the run loop takes them from the World and forwards them).
  void on_reports(const std::vector<sim::SensorReport>& reports);

  /// Whether a command is running on arm `arm` (0, 1).
  [[nodiscard]] bool arm_busy(int arm) const;
  /// Number of commands still running.
  [[nodiscard]] int running() const;
  /// Wall time (s) spent planning, and planning queries that hit the safety cap.
  [[nodiscard]] double planning_time() const { return planning_time_; }
  [[nodiscard]] int planner_cap_hits() const { return cap_hits_; }
  [[nodiscard]] int planning_queries() const { return queries_; }
  /// Clearance between the arms measured at the last update() (m).
  [[nodiscard]] double last_arm_clearance() const { return last_clearance_; }
  /// The smallest clearance measured by update() so far (m).
  [[nodiscard]] double min_arm_clearance() const { return min_clearance_; }
  /// TCP tracking error (m) of every period an arm followed a trajectory (for benchmarks).
  [[nodiscard]] const std::vector<double>& tracking_errors() const { return tracking_errors_; }
  [[nodiscard]] const PlatformOptions& options() const { return opts_; }
  [[nodiscard]] const ArmGeoms& arm_geoms() const { return geoms_; }
  [[nodiscard]] const motion::CollisionModel& collision_model() const { return *collision_; }

  struct Process;  // implementation detail

 private:
  struct CommandDef;  // a row of the command table (platform.cpp): spec + handlers
  [[nodiscard]] static const std::vector<CommandDef>& commands();
  friend const std::vector<CommandSpec>& command_specs();

  [[nodiscard]] acting::CommandId add_failed(const acting::Command& c, std::string reason);
  /// Starts `traj` (a planned transit or a Cartesian line) on the arm of `p`.
  void start_arm_motion(Process& p, motion::Trajectory traj);
  /// The limits of a planned transit of arm 0..1 now: carry_limits while its cup grips.
  [[nodiscard]] const motion::TrajectoryLimits& transit_limits(int arm) const;
  [[nodiscard]] std::optional<std::string> plan_transit(Process& p,
                                                        const motion::ArmConfig& goal_or_none,
                                                        const Eigen::Isometry3d* tcp);
  /// A straight vertical line of the TCP to height z (approach, descend_to, retreat).
  [[nodiscard]] std::optional<std::string> start_line(Process& p, double z, double scale);
  /// A straight line of the TCP by d along the cup's axis (advance; withdraw with d < 0).
  [[nodiscard]] std::optional<std::string> start_axis_line(Process& p, double d, double scale);
  /// A straight line of the TCP to `goal` (orientation kept on the way).
  [[nodiscard]] std::optional<std::string> start_line(Process& p, const Eigen::Isometry3d& goal,
                                                      double scale);
  [[nodiscard]] double tcp_z(int arm) const;  ///< of the held configuration
  [[nodiscard]] double elapsed(const Process& p) const;
  /// `whole` false: the links alone, without cups and held parts. without cups and held parts (a hand-over motion).
  [[nodiscard]] std::optional<std::string> check_conflict(int arm, const motion::Trajectory& traj,
                                                          bool whole = true) const;
  [[nodiscard]] motion::WorldCollisionState collision_state(int arm) const;
  [[nodiscard]] std::vector<motion::ArmConfig> committed(int arm) const;
  /// ArmGeoms::clearance of arm 0 at q0 and arm 1 at q1 with the parts the arms grip now (the
  /// held box of collision_state as its bounding sphere).
  /// `whole` false: the links alone, without cups and held parts.
  [[nodiscard]] double arm_clearance(const motion::ArmConfig& q0, const motion::ArmConfig& q1,
                                     bool whole = true) const;
  /// The smallest arm_clearance of arm 0..1 at q to any of the other arm's configurations.
  [[nodiscard]] double clearance_to(int arm, const motion::ArmConfig& q,
                                    const std::vector<motion::ArmConfig>& other,
                                    bool whole = true) const;
  void finish(Process& p, bool ok, std::string reason = {});
  void hold(int arm, const motion::ArmConfig& q);
  void step_motion(Process& p);
  [[nodiscard]] std::uint32_t next_seed();

  sim::World& world_;
  PlatformOptions opts_;
  std::shared_ptr<const motion::CollisionModel> collision_;
  std::unique_ptr<motion::MotionPlanner> planner_;
  ArmGeoms geoms_;
  std::map<acting::CommandId, std::unique_ptr<Process>> procs_;
  acting::CommandId next_id_ = 1;
  std::uint64_t query_counter_ = 0;
  std::array<motion::ArmConfig, 2> hold_{};         ///< reference of an idle arm
  std::array<acting::CommandId, 2> arm_cmd_{0, 0};  ///< running command per arm (0: none)
  double planning_time_ = 0;
  int cap_hits_ = 0, queries_ = 0;
  double last_clearance_ = 0, min_clearance_ = 1e9;
  std::vector<double> tracking_errors_;
};

/// The collision model a CellPlatform over a World of `model` uses: the static cell, with
/// options.static_bodies at the model's initial pose (where a World starts them: the AGVs at
/// their stations).
[[nodiscard]] std::shared_ptr<const motion::CollisionModel> collision_model_for(
    const mjModel* model, const PlatformOptions& options);

/// The configuration of arm `arm` of a World as a motion::ArmConfig (measured).
[[nodiscard]] motion::ArmConfig measured_config(const sim::World& world, int arm);

}  // namespace raekit::exec
