#pragma once
/// Time-parameterised joint trajectories for one arm, and straight-line Cartesian moves of the
/// TCP (approach and retreat for picking and placing).
///
/// A Trajectory is a sequence of pieces; each piece follows a joint-space polyline with one
/// scalar trapezoidal speed profile s(t) along its arc length, synchronised across the joints
/// (every joint starts and stops together and the path is followed exactly, so a collision-checked
/// path stays collision-free). Planned paths use one piece per segment (stop at every waypoint:
/// |qd| <= vmax and |qdd| <= amax hold exactly); dense Cartesian paths use one piece for the
/// whole polyline (no stops; the velocity direction turns at the waypoints, by tiny angles for a
/// smooth dense path, and those turns are not counted in qdd).
///
/// For execution (sim::World's tracker): sample(t) gives the reference (q, qd, qdd) at any t.
#include <string>
#include <vector>

#include "raekit/motion/collision.hpp"
#include "raekit/motion/kinematics.hpp"

namespace raekit::motion {

/// Per-joint velocity and acceleration limits (rail in m/s, m/s^2; joints in rad/s, rad/s^2).
struct TrajectoryLimits {
  ArmConfig vmax;
  ArmConfig amax;
  /// Rail kRailSpeed, 1.5 m/s^2; UR10: base and shoulder 2.0 rad/s, elbow and wrists 3.0 rad/s;
  /// accelerations 3.0 (base, shoulder, elbow) and 6.0 (wrists) rad/s^2.
  [[nodiscard]] static TrajectoryLimits defaults();
  /// These limits times `factor` (velocities) and factor^2 (accelerations).
  [[nodiscard]] TrajectoryLimits scaled(double factor) const;
  /// Throws std::invalid_argument unless every limit is finite and > 0.
  void validate() const;
};

/// The reference at one instant.
struct TrajectorySample {
  ArmConfig q = ArmConfig::Zero();
  ArmConfig qd = ArmConfig::Zero();
  ArmConfig qdd = ArmConfig::Zero();
};

/// A time-parameterised joint path, t in [0, duration()].
class Trajectory {
 public:
  Trajectory() = default;
  /// Stop at every waypoint; each segment a synchronised trapezoid. Throws std::invalid_argument
  /// for an empty path.
  [[nodiscard]] static Trajectory stop_at_waypoints(const std::vector<ArmConfig>& path,
                                                    const TrajectoryLimits& limits);
  /// One synchronised trapezoid over the whole polyline (dense paths: Cartesian moves).
  [[nodiscard]] static Trajectory along_path(const std::vector<ArmConfig>& path,
                                             const TrajectoryLimits& limits);

  [[nodiscard]] bool empty() const { return waypoints_.empty(); }
  [[nodiscard]] double duration() const;
  /// The reference at t (clamped to [0, duration()]).
  [[nodiscard]] TrajectorySample sample(double t) const;
  /// Waypoints and the times they are passed.
  [[nodiscard]] const std::vector<ArmConfig>& waypoints() const { return waypoints_; }
  [[nodiscard]] const std::vector<double>& waypoint_times() const { return times_; }
  /// Append `next` after this one; it must start where this one ends (within 1e-6), else
  /// std::invalid_argument.
  void append(const Trajectory& next);

 private:
  struct Piece {
    double t0 = 0, duration = 0;
    double length = 0, v = 0, a = 0, ta = 0, tc = 0;  // trapezoid
    int first = 0;                                   // index of its first waypoint
    std::vector<double> cum;                         // arc length at its waypoints
  };
  static Piece make_piece(const std::vector<ArmConfig>& wp, int first, int last,
                          const TrajectoryLimits& limits);
  static void profile(const Piece& p, double tau, double& s, double& sd, double& sdd);
  static double time_at(const Piece& p, double s);
  std::vector<ArmConfig> waypoints_;
  std::vector<double> times_;
  std::vector<Piece> pieces_;
};

/// Outcome of a Cartesian move.
enum class CartesianStatus {
  Ok,
  Unreachable,  ///< a point of the line has no IK solution (rail fixed)
  JointJump,    ///< consecutive IK solutions differ by more than max_joint_step
  Collision,    ///< a point of the line is in collision
};
[[nodiscard]] const char* to_string(CartesianStatus s);

/// Options of cartesian_line().
struct CartesianOptions {
  double step = 0.005;           ///< TCP step along the line (m)
  double max_joint_step = 0.1;   ///< max |delta q_i| between consecutive steps (rad)
  void validate() const;
};

/// A Cartesian move: joint waypoints with the TCP on the line at each.
struct CartesianPath {
  CartesianStatus status = CartesianStatus::Unreachable;
  std::vector<ArmConfig> path;  ///< start ... end (up to the failure point otherwise)
  double fraction = 0;          ///< fraction of the line achieved
  std::string message;
  [[nodiscard]] bool ok() const { return status == CartesianStatus::Ok; }
};

/// Move the TCP on the straight line from tcp_pose(start) to `goal` (orientation slerped), the
/// rail fixed, by IK every `step` seeded by the previous solution; optionally collision-checked
/// against `collision` (with `world`).
[[nodiscard]] CartesianPath cartesian_line(const ArmKinematics& kin, const ArmConfig& start,
                                           const Eigen::Isometry3d& goal,
                                           const CartesianOptions& options = {},
                                           const CollisionModel* collision = nullptr,
                                           const WorldCollisionState& world = {});

/// `pose` translated by `offset` in the world frame (e.g. a pre-grasp 0.1 m above a grasp).
[[nodiscard]] Eigen::Isometry3d offset_world(const Eigen::Isometry3d& pose,
                                             const Eigen::Vector3d& offset);

}  // namespace raekit::motion
