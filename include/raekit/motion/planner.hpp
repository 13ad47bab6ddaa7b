#pragma once
/// Joint-space motion planning with OMPL for one arm (rail + six joints) among the static cell,
/// the other arm (at a given configuration) and obstacles, using the FCL collision model.
///
/// Determinism: OMPL draws every random seed from one process-wide generator. In deterministic
/// mode (the default) plan() holds a process-wide mutex and calls ompl::RNG::setSeed(seed) before
/// creating any OMPL object of the query (OMPL 1.5 re-seeds its seed generator; the "already
/// started" message this triggers is filtered by our OMPL log handler). So a query gives the same
/// path for the same seed, whatever ran before, as long as the planner finishes within its time
/// budget and is itself single-threaded (RRTConnect, RRT, KPIECE1, BITstar; PRM grows its roadmap
/// in a second thread, so its result depends on timing). Simplification is iteration-bounded for
/// the same reason. Other code creating OMPL RNGs concurrently (outside MotionPlanner) breaks the
/// guarantee. Non-deterministic mode plans in parallel threads without the mutex.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "raekit/motion/collision.hpp"
#include "raekit/motion/kinematics.hpp"

namespace raekit::motion {

/// Outcome of a planning query (expected failures are statuses, not exceptions).
enum class PlanStatus {
  Success,
  InvalidStart,  ///< start out of bounds or in collision
  InvalidGoal,   ///< goal out of bounds or in collision (or every IK goal is)
  Unreachable,   ///< plan_to_pose: the pose has no IK solution
  Timeout,       ///< no path within the time budget
  NoPath,        ///< the planner stopped without a path before the budget ran out
};
[[nodiscard]] const char* to_string(PlanStatus s);

/// Creates an OMPL planner for a space.
using PlannerAllocator =
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;

/// Planners by name. Built in: RRTConnect, RRT, PRM, LazyPRM, RRTstar, BITstar, KPIECE1,
/// BKPIECE1, EST. Thread-safe.
class PlannerRegistry {
 public:
  [[nodiscard]] static PlannerRegistry& instance();
  /// Add or replace a planner.
  void add(const std::string& name, PlannerAllocator alloc);
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> names() const;
  /// Throws std::invalid_argument naming the known planners for an unknown name.
  [[nodiscard]] ompl::base::PlannerPtr make(const std::string& name,
                                            const ompl::base::SpaceInformationPtr& si) const;

 private:
  PlannerRegistry();
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

/// Options of MotionPlanner.
struct PlannerOptions {
  std::string planner = "RRTConnect";  ///< a PlannerRegistry name
  /// The planner's budget: this many evaluations of its termination condition (RRTConnect
  /// evaluates it once per iteration, and per goal sample). Deterministic, whatever the machine
  /// load (a wall-clock budget made results depend on it). The cell's pick-to-place queries
  /// need at most 5 (bench_motion, planner always); an enclosed goal spends about 1 ms each.
  std::size_t max_iterations = 5000;
  /// A wall-clock safety cap (s) on top of max_iterations, for a pathological query only: a
  /// query that reaches it says so in PlanResult::message ("... s: the safety cap").
  double time_limit = 1.0;
  /// Shorten with ompl's PathSimplifier (reduceVertices, shortcutPath, collapseCloseVertices:
  /// iteration-bounded, so deterministic; no time-bounded smoothing).
  bool simplify = true;
  /// Before planning, try the straight joint-space motion start -> goal.
  bool try_direct = true;
  double range = 1.0;  ///< planner step in the joint-space metric (0: OMPL's default)
  /// Motion validation: no point of the arm (or held part) moves more than this (m) between two
  /// checked states, by a conservative bound on the joint-space step.
  double max_tcp_step = 0.005;
  /// Optimising planners (RRTstar, BITstar) return their first solution instead of using the
  /// whole budget.
  bool stop_at_first_solution = true;
  std::uint32_t seed = 1;    ///< OMPL seed of every query (must be > 0)
  bool deterministic = true;  ///< re-seed per query under a process-wide mutex (see above)
  /// Throws std::invalid_argument (unknown planner, non-positive budgets, seed 0).
  void validate() const;
};

/// A planning query between two configurations.
struct PlanRequest {
  int arm = 0;
  ArmConfig start = ArmConfig::Zero();
  ArmConfig goal = ArmConfig::Zero();
  WorldCollisionState world;          ///< other arm, held part, obstacles
  std::optional<JointLimits> bounds;  ///< planning bounds (default: the arm's joint limits)
};

/// A planned joint path (straight segments in joint space, each checked at max_tcp_step).
struct PlanResult {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<ArmConfig> path;  ///< start ... goal when status == Success
  double planning_time = 0;     ///< s, planner only
  double simplify_time = 0;     ///< s
  std::size_t iterations = 0;   ///< evaluations of the termination condition (max_iterations)
  bool direct = false;          ///< the straight motion was valid: no planner ran
  std::string planner;
  std::string message;          ///< why it failed, for logs
  [[nodiscard]] bool ok() const { return status == PlanStatus::Success; }
  /// Joint-space length of the path.
  [[nodiscard]] double length() const;
};

/// Plans for the arms of one CollisionModel. Immutable; plan() may be called from several
/// threads (serialised in deterministic mode).
class MotionPlanner {
 public:
  /// Throws std::invalid_argument for bad options or a null model.
  explicit MotionPlanner(std::shared_ptr<const CollisionModel> model, PlannerOptions options = {});

  [[nodiscard]] PlanResult plan(const PlanRequest& request) const;
  [[nodiscard]] PlanResult plan(const PlanRequest& request, const PlannerOptions& options) const;
  /// Plan to a TCP pose: IK solutions (rail chosen by solve_ik from the start) in order of
  /// closeness to the start; the first collision-free one is the goal.
  [[nodiscard]] PlanResult plan_to_pose(int arm, const ArmConfig& start,
                                        const Eigen::Isometry3d& tcp,
                                        const WorldCollisionState& world = {},
                                        const IkOptions& ik = {}) const;

  /// In bounds and collision-free (the planner's state validity).
  [[nodiscard]] bool is_valid(int arm, const ArmConfig& q, const WorldCollisionState& world) const;
  /// The straight joint-space motion a -> b is valid at max_tcp_step resolution.
  [[nodiscard]] bool motion_valid(int arm, const ArmConfig& a, const ArmConfig& b,
                                  const WorldCollisionState& world) const;
  /// Number of states the motion validator checks for a -> b (both ends excluded).
  [[nodiscard]] int motion_steps(const ArmConfig& a, const ArmConfig& b,
                                 const WorldCollisionState& world) const;

  [[nodiscard]] const PlannerOptions& options() const { return options_; }
  [[nodiscard]] const CollisionModel& model() const { return *model_; }

 private:
  std::shared_ptr<const CollisionModel> model_;
  PlannerOptions options_;
};

/// Conservative bound (m) on how far any point of the arm (and a held part) moves for a
/// straight joint-space motion a -> b.
[[nodiscard]] double max_point_displacement(const ArmConfig& a, const ArmConfig& b,
                                            const std::optional<HeldObject>& held = {});

/// Route OMPL's console output to spdlog (once per process; filters OMPL's warning about
/// re-seeding). Called by MotionPlanner.
void install_ompl_log_handler();

}  // namespace raekit::motion
