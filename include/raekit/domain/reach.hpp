#pragma once
/// Which arm reaches what: closed-form UR10 IK on the rail (motion::ArmKinematics), top-down cup,
/// cached on a 1 cm grid. Cell layout only: no belief, no ground truth.
#include <Eigen/Core>

namespace raekit::domain {

/// Whether arm 1..2 can put its cup, pointing down, at `point` and `above` metres over it (the
/// pre-grasp), within its joint and rail limits.
[[nodiscard]] bool can_reach(int arm, const Eigen::Vector3d& point, double above = 0.12);

/// The interval of world y over which arm 1..2 picks from the belt: where its cup reaches a belt
/// point at belt height (the IK) and at most 0.35 m beyond its rail's ends (a stretched-out arm
/// sweeps its forearm over the belt); [lo, hi], lo > hi when it cannot reach the belt.
struct BeltReach {
  double lo = 1.0, hi = 0.0;
};
[[nodiscard]] BeltReach belt_reach(int arm);

}  // namespace raekit::domain
