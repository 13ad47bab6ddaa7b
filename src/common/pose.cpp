#include "raekit/common/pose.hpp"

#include <cmath>

namespace raekit {

Eigen::Matrix3d Pose::rotation() const {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d Pose::isometry() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation();
  T.translation() = xyz;
  return T;
}

Pose Pose::from_isometry(const Eigen::Isometry3d& T) {
  Pose p;
  p.xyz = T.translation();
  p.rpy = rpy_from_rotation(T.linear());
  return p;
}

Pose Pose::from_quaternion(const Eigen::Vector3d& pos, const Eigen::Quaterniond& q) {
  Pose p;
  p.xyz = pos;
  p.rpy = rpy_from_rotation(q.normalized().toRotationMatrix());
  return p;
}

bool upside_down(const Pose& p) { return p.rotation()(2, 2) < 0; }

double lying_yaw(const Pose& p) { return rpy_from_rotation(p.rotation()).z(); }

Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(R(2, 0)) < 1.0 - 1e-9) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: put everything in yaw
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return {roll, pitch, yaw};
}

double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace raekit
