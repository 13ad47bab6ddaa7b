#pragma once
/// UR10-on-a-rail kinematics: forward kinematics of every link body, the flange and the TCP (the
/// suction cup face) in the world frame, and closed-form inverse kinematics (up to eight UR
/// solutions per rail position) with the rail position chosen from the target.
///
/// Conventions (scenes/arm.xml.in, include/raekit/sim/layout.hpp): a configuration is 7 values,
/// q = [rail, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]; the rail moves the
/// arm base along world y from (kArmBaseX, kArmBaseY[i], kArmBaseZ); the base frame (DH frame 0)
/// is axis-aligned with the world; links follow standard DH A_k = Rz(q_k) Tz(d_k) Tx(a_k)
/// Rx(alpha_k); the flange is DH frame 6 and the TCP is kCupLength beyond it along flange z.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace raekit::motion {

/// Degrees of freedom of one arm: the rail plus six revolute joints.
inline constexpr int kDof = 7;
/// An arm configuration [rail (m), six joint angles (rad)].
using ArmConfig = Eigen::Matrix<double, kDof, 1>;
/// Six UR joint angles.
using UrJoints = Eigen::Matrix<double, 6, 1>;

/// Position limits of one arm (from the MJCF templates by default).
struct JointLimits {
  ArmConfig lower;
  ArmConfig upper;
  /// The template's ranges: rail +-kRailTravel, elbow +-pi, the other joints +-2 pi.
  [[nodiscard]] static JointLimits defaults();
  [[nodiscard]] bool contains(const ArmConfig& q, double tol = 1e-9) const;
  /// Throws std::invalid_argument if lower > upper anywhere or a value is not finite.
  void validate() const;
};

/// Outcome of an IK query. Expected failures are status values, never a wrong pose.
enum class IkStatus {
  Ok,           ///< at least one solution, each verified by FK
  Unreachable,  ///< no solution: out of reach, inside the base, or no rail position works
  OutOfLimits,  ///< analytic solutions exist but none within the joint limits
};
[[nodiscard]] const char* to_string(IkStatus s);

/// Options of ArmKinematics::solve_ik.
struct IkOptions {
  /// Keep the rail at the seed's position (no rail search).
  bool fix_rail = false;
  /// Comfortable horizontal reach band: distance (m) from the base axis to the wrist centre
  /// (DH frame 5 origin). Rail positions other than the seed's that put the target outside the
  /// band are penalised by band_penalty; the seed's own rail is preferred whenever it reaches.
  double comfort_min = 0.35, comfort_max = 1.05;
  /// Rail candidates besides the seed's: the rail that puts the base at the target's y, and
  /// offsets from it in steps of rail_step (m), rail_candidates on each side.
  double rail_step = 0.25;
  int rail_candidates = 4;
  /// Cost weights: |delta rail| (per m) vs joint distance (per rad); penalty outside the band.
  double rail_weight = 1.0, band_penalty = 10.0;
  /// Prefer the elbow up with the shoulder turned as the seed's: a solution whose elbow joint
  /// (armN_link3's origin) is below its first wrist joint (armN_link4's) costs band_penalty more,
  /// and so does one whose shoulder pan is more than pi/2 from the seed's. Off by default; the platform sets it for targets over the
  /// belt, where an elbow-down forearm sweeps just over the belt and hits the parts riding on it.
  bool prefer_elbow_up = false;
  /// Every returned solution satisfies |FK(q) - target| <= tolerance (m, and rad for rotation).
  double tolerance = 1e-6;
  void validate() const;
};

/// Result of an IK query: the best solution (closest to the seed) and all verified ones.
struct IkResult {
  IkStatus status = IkStatus::Unreachable;
  ArmConfig q = ArmConfig::Zero();     ///< best solution (valid when status == Ok)
  std::vector<ArmConfig> solutions;    ///< all verified in-limit solutions, best first
  [[nodiscard]] bool ok() const { return status == IkStatus::Ok; }
};

/// Kinematics of arm i (0 -> "arm1", 1 -> "arm2"). Cheap to copy; thread-safe (const).
class ArmKinematics {
 public:
  /// Number of link bodies posed by body_poses(): armN_base, armN_link1..6, armN_flange.
  static constexpr int kNumBodies = 8;

  /// Throws std::invalid_argument for an arm index other than 0 or 1.
  explicit ArmKinematics(int arm, JointLimits limits = JointLimits::defaults());

  [[nodiscard]] int arm() const { return arm_; }
  /// "arm1" or "arm2".
  [[nodiscard]] std::string name() const;
  [[nodiscard]] const JointLimits& limits() const { return limits_; }

  /// World position of the base (DH frame 0) at a rail position.
  [[nodiscard]] Eigen::Vector3d base_position(double rail) const;
  /// World poses of the bodies armN_base, armN_link1..armN_link6, armN_flange (the MJCF body
  /// frames: link k's frame is DH frame k-1 rotated by q_k about its z).
  [[nodiscard]] std::array<Eigen::Isometry3d, kNumBodies> body_poses(const ArmConfig& q) const;
  /// World pose of the flange (DH frame 6).
  [[nodiscard]] Eigen::Isometry3d flange_pose(const ArmConfig& q) const;
  /// World pose of the TCP (site armN_tcp, the cup face; z along the flange z).
  [[nodiscard]] Eigen::Isometry3d tcp_pose(const ArmConfig& q) const;
  /// Flange pose that puts the TCP at `tcp` (tcp * Tz(-kCupLength)).
  [[nodiscard]] static Eigen::Isometry3d flange_from_tcp(const Eigen::Isometry3d& tcp);

  /// The raw analytic UR solutions (angles in (-pi, pi]) for a flange pose in the base frame:
  /// up to eight (shoulder left/right x wrist up/down x elbow up/down), unverified and without
  /// limits. At a wrist singularity (sin q5 ~ 0) q6 is taken as `q6_hint`.
  [[nodiscard]] static std::vector<UrJoints> analytic_ik(const Eigen::Isometry3d& flange_in_base,
                                                         double q6_hint = 0.0);

  /// IK for a TCP pose in the world: tries rail candidates (see IkOptions), the analytic
  /// solutions with their 2-pi equivalents within limits, verifies each by FK, and orders them by
  /// distance from `seed` (plus rail and reach-band costs).
  [[nodiscard]] IkResult solve_ik(const Eigen::Isometry3d& tcp_world, const ArmConfig& seed,
                                  const IkOptions& options = {}) const;

  /// A comfortable home configuration: cup down above the arm's base, elbow up, rail centred.
  [[nodiscard]] ArmConfig home() const;

 private:
  int arm_;
  JointLimits limits_;
};

/// TCP pose pointing down (-z world) at `point`, rotated by `yaw` about the world z (the TCP x
/// axis at yaw 0 is world +x). Used for picking and placing from above.
[[nodiscard]] Eigen::Isometry3d top_down_tcp_pose(const Eigen::Vector3d& point, double yaw = 0.0);

/// Position and rotation error between two poses: max(|dp|, rotation angle).
[[nodiscard]] double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace raekit::motion
