#pragma once
/// Pick and place motions as timed segments, the interface to execution (sim::World's tracker):
/// a transit (planned, collision-free) to the pre-grasp above the target, a straight Cartesian
/// approach down to it, the gripper action, and the Cartesian retreat back up. The executor plays
/// the segments in order and switches the suction on (pick) or off (place) between the approach
/// and the retreat.
#include <string>
#include <vector>

#include "raekit/motion/planner.hpp"
#include "raekit/motion/trajectory.hpp"

namespace raekit::motion {

/// One timed piece of a pick or place.
struct MotionSegment {
  enum class Kind { Transit, Approach, Retreat };
  Kind kind = Kind::Transit;
  Trajectory trajectory;
};
[[nodiscard]] const char* to_string(MotionSegment::Kind k);

/// Options of plan_pick / plan_place.
struct PickPlaceOptions {
  double approach_distance = 0.1;  ///< pre-grasp height above the target TCP pose (m)
  TrajectoryLimits limits = TrajectoryLimits::defaults();  ///< transit limits
  double cartesian_scale = 0.3;    ///< approach/retreat limits = limits.scaled(this)
  CartesianOptions cartesian;
  int max_goal_candidates = 8;     ///< pre-grasp IK solutions tried, nearest first
  void validate() const;
};

/// A planned pick or place: segments transit, approach, retreat (when ok()).
struct PickPlacePlan {
  PlanStatus status = PlanStatus::NoPath;
  std::string message;
  std::vector<MotionSegment> segments;
  ArmConfig grasp = ArmConfig::Zero();  ///< configuration at the target (end of the approach)
  ArmConfig end = ArmConfig::Zero();    ///< configuration after the retreat
  [[nodiscard]] bool ok() const { return status == PlanStatus::Success; }
  [[nodiscard]] double duration() const;
};

/// Plan a pick at `target_tcp` (the cup face on the part's top, usually top_down_tcp_pose) from
/// `current`. world.held must be empty; the part itself must not be among world.obstacles. The
/// retreat is the approach reversed, checked without the part (it rises straight out of where it
/// lay); pass the part as HeldObject to plan_place afterwards.
[[nodiscard]] PickPlacePlan plan_pick(const MotionPlanner& planner, int arm,
                                      const ArmConfig& current,
                                      const Eigen::Isometry3d& target_tcp,
                                      const WorldCollisionState& world,
                                      const PickPlaceOptions& options = {});

/// Plan a place at `target_tcp` holding world.held: transit and approach are checked with the held
/// part, the retreat (after release) without it.
[[nodiscard]] PickPlacePlan plan_place(const MotionPlanner& planner, int arm,
                                       const ArmConfig& current,
                                       const Eigen::Isometry3d& target_tcp,
                                       const WorldCollisionState& world,
                                       const PickPlaceOptions& options = {});

}  // namespace raekit::motion
