#include "raekit/motion/pick_place.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace raekit::motion {

const char* to_string(MotionSegment::Kind k) {
  switch (k) {
    case MotionSegment::Kind::Transit: return "transit";
    case MotionSegment::Kind::Approach: return "approach";
    case MotionSegment::Kind::Retreat: return "retreat";
  }
  return "?";
}

void PickPlaceOptions::validate() const {
  if (!(approach_distance > 0))
    throw std::invalid_argument("PickPlaceOptions: approach_distance must be > 0");
  if (!(cartesian_scale > 0 && cartesian_scale <= 1))
    throw std::invalid_argument("PickPlaceOptions: cartesian_scale must be in (0, 1]");
  if (max_goal_candidates < 1)
    throw std::invalid_argument("PickPlaceOptions: max_goal_candidates must be >= 1");
  limits.validate();
  cartesian.validate();
}

double PickPlacePlan::duration() const {
  double d = 0;
  for (const auto& s : segments) d += s.trajectory.duration();
  return d;
}

namespace {

PickPlacePlan plan_impl(const MotionPlanner& planner, int arm, const ArmConfig& current,
                        const Eigen::Isometry3d& target, const WorldCollisionState& world,
                        const WorldCollisionState& retreat_world, const PickPlaceOptions& o) {
  o.validate();
  PickPlacePlan out;
  const auto& cm = planner.model();
  const auto& kin = cm.kinematics(arm);
  const Eigen::Isometry3d pre = offset_world(target, {0, 0, o.approach_distance});
  const auto ik = kin.solve_ik(pre, current);
  if (!ik.ok()) {
    out.status = PlanStatus::Unreachable;
    out.message = fmt::format("pre-grasp: IK {}", to_string(ik.status));
    return out;
  }
  int tried = 0;
  std::string last;
  for (const auto& q_pre : ik.solutions) {
    if (tried >= o.max_goal_candidates) break;
    if (!planner.is_valid(arm, q_pre, world)) continue;
    ++tried;
    const auto down = cartesian_line(kin, q_pre, target, o.cartesian, &cm, world);
    if (!down.ok()) {
      last = "approach: " + down.message;
      continue;
    }
    std::vector<ArmConfig> back(down.path.rbegin(), down.path.rend());
    // The retreat happens after the gripper action: check it in that world.
    bool retreat_ok = true;
    for (const auto& q : back)
      if (cm.in_collision(arm, q, retreat_world)) retreat_ok = false;
    if (!retreat_ok) {
      last = "retreat in collision";
      continue;
    }
    PlanRequest req{arm, current, q_pre, world, std::nullopt};
    const auto transit = planner.plan(req);
    if (!transit.ok()) {
      out.status = transit.status;
      out.message = "transit: " + transit.message;
      if (transit.status == PlanStatus::InvalidStart) return out;
      last = out.message;
      continue;
    }
    const auto slow = o.limits.scaled(o.cartesian_scale);
    out.segments.push_back({MotionSegment::Kind::Transit,
                            Trajectory::stop_at_waypoints(transit.path, o.limits)});
    out.segments.push_back({MotionSegment::Kind::Approach, Trajectory::along_path(down.path, slow)});
    out.segments.push_back({MotionSegment::Kind::Retreat, Trajectory::along_path(back, slow)});
    out.grasp = down.path.back();
    out.end = back.back();
    out.status = PlanStatus::Success;
    out.message.clear();
    return out;
  }
  if (out.status == PlanStatus::NoPath || out.status == PlanStatus::Success)
    out.status = tried == 0 ? PlanStatus::InvalidGoal : PlanStatus::NoPath;
  if (out.message.empty())
    out.message = tried == 0 ? "every pre-grasp IK solution is in collision" : last;
  return out;
}

}  // namespace

PickPlacePlan plan_pick(const MotionPlanner& planner, int arm, const ArmConfig& current,
                        const Eigen::Isometry3d& target, const WorldCollisionState& world,
                        const PickPlaceOptions& o) {
  if (world.held) throw std::invalid_argument("plan_pick: the arm already holds a part");
  return plan_impl(planner, arm, current, target, world, world, o);
}

PickPlacePlan plan_place(const MotionPlanner& planner, int arm, const ArmConfig& current,
                         const Eigen::Isometry3d& target, const WorldCollisionState& world,
                         const PickPlaceOptions& o) {
  WorldCollisionState after = world;
  after.held.reset();
  return plan_impl(planner, arm, current, target, world, after, o);
}

}  // namespace raekit::motion
