#pragma once
// Hand-built sensor reports and beliefs for the domain's unit tests.
#include <string>
#include <utility>
#include <vector>

#include "raekit/domain/belief.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/sensors.hpp"

namespace raekit::domain::testing {

/// A report of sensor `name` (a default camera or QC sensor) at `t` seeing parts at world poses.
inline sim::SensorReport report(const std::string& name, double t,
                                const std::vector<std::pair<std::string, Pose>>& seen) {
  sim::SensorReport r;
  r.sensor = name;
  r.time = t;
  std::vector<sim::FrustumSensorSpec> specs = sim::default_cameras();
  r.kind = sim::SensorKind::LogicalCamera;
  for (const auto& q : sim::default_quality_sensors()) specs.push_back(q);
  for (const auto& s : specs) {
    if (s.name != name) continue;
    r.sensor_pose = s.pose;
    if (name.rfind("quality", 0) == 0) r.kind = sim::SensorKind::QualityControl;
  }
  const Eigen::Isometry3d inv = r.sensor_pose.isometry().inverse();
  for (const auto& [type, pose] : seen) {
    sim::Detection d;
    d.type = r.kind == sim::SensorKind::QualityControl ? "" : type;
    d.pose = Pose::from_isometry(inv * pose.isometry());
    r.detections.push_back(d);
  }
  return r;
}

inline Pose at(double x, double y, double z, double yaw = 0.0) {
  Pose p;
  p.xyz = Eigen::Vector3d(x, y, z);
  p.rpy = Eigen::Vector3d(0, 0, yaw);
  return p;
}

/// A pose on bin `b`'s floor, offset (dx, dy) from its centre.
inline Pose in_bin(int b, double dx = 0, double dy = 0, double yaw = 0.0) {
  namespace L = sim::layout;
  return at(L::kBinX + dx, L::kBinY[b - 1] + dy, L::kBinFloorZ, yaw);
}

}  // namespace raekit::domain::testing
