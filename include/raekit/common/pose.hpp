#pragma once
/// Rigid poses (position + roll/pitch/yaw) shared by every module.
#include <Eigen/Geometry>

namespace raekit {

/// A pose as ARIAC writes it: xyz in metres, rpy in radians (fixed-axis X-Y-Z, i.e. R = Rz*Ry*Rx).
struct Pose {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();

  /// Rotation matrix R = Rz(yaw) * Ry(pitch) * Rx(roll).
  [[nodiscard]] Eigen::Matrix3d rotation() const;
  [[nodiscard]] Eigen::Quaterniond quaternion() const { return Eigen::Quaterniond(rotation()); }
  [[nodiscard]] Eigen::Isometry3d isometry() const;
  /// Build from an isometry (rpy extracted with yaw-pitch-roll convention).
  [[nodiscard]] static Pose from_isometry(const Eigen::Isometry3d& T);
  [[nodiscard]] static Pose from_quaternion(const Eigen::Vector3d& p, const Eigen::Quaterniond& q);
};

/// The pose's z axis points down (roll or pitch about pi): a part lying upside down.
[[nodiscard]] bool upside_down(const Pose& p);
/// The yaw of a pose as a part lies: Rz(yaw) upright, Rz(yaw) Rx(pi) upside down (the Euler
/// yaw of rpy_from_rotation; (0, pi, 0) is (pi, 0, pi): yaw pi).
[[nodiscard]] double lying_yaw(const Pose& p);

/// rpy (R = Rz*Ry*Rx) of a rotation matrix.
[[nodiscard]] Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R);
/// Wrap an angle to (-pi, pi].
[[nodiscard]] double wrap_angle(double a);

}  // namespace raekit
