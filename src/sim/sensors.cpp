#include "raekit/sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include <Eigen/Geometry>

#include "raekit/orders/trial.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

bool finite(double v) { return std::isfinite(v); }

/// A sensor looking straight down from `height` above `target`.
FrustumSensorSpec looking_down(std::string name, const Eigen::Vector3d& target, double height,
                               double hfov, double aspect) {
  FrustumSensorSpec s;
  s.name = std::move(name);
  s.pose.xyz = target + Eigen::Vector3d(0, 0, height);
  s.pose.rpy = {0.0, kPi / 2, 0.0};
  s.frustum.near = 0.2;
  s.frustum.far = 1.3;
  s.frustum.hfov = hfov;
  s.frustum.aspect = aspect;
  return s;
}

}  // namespace

// ---- GaussianRng ----

double GaussianRng::uniform() {
  // 53 random bits -> (0, 1): (k + 0.5) / 2^53 never hits 0 or 1.
  const std::uint64_t k = engine_() >> 11;
  return (static_cast<double>(k) + 0.5) * (1.0 / 9007199254740992.0);
}

double GaussianRng::normal() {
  if (spare_) {
    const double v = *spare_;
    spare_.reset();
    return v;
  }
  const double u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * kPi * u2;
  spare_ = r * std::sin(a);
  return r * std::cos(a);
}

// ---- specs ----

void Frustum::validate() const {
  if (!finite(near) || near < 0.0) bad(fmt::format("frustum near {} must be >= 0", near));
  if (!finite(far) || far <= near) bad(fmt::format("frustum far {} must be > near {}", far, near));
  if (!finite(hfov) || hfov <= 0.0 || hfov >= kPi)
    bad(fmt::format("frustum hfov {} must be in (0, pi)", hfov));
  if (!finite(aspect) || aspect <= 0.0) bad(fmt::format("frustum aspect {} must be > 0", aspect));
}

bool Frustum::contains(const Eigen::Vector3d& p) const {
  if (p.x() < near || p.x() > far) return false;
  const double th = std::tan(hfov / 2);
  return std::abs(p.y()) <= p.x() * th && std::abs(p.z()) <= p.x() * th / aspect;
}

void NoiseOptions::validate() const {
  if (!finite(pos_std) || pos_std < 0.0) bad(fmt::format("pos_std {} must be >= 0", pos_std));
  if (!finite(rot_std) || rot_std < 0.0) bad(fmt::format("rot_std {} must be >= 0", rot_std));
}

void FrustumSensorSpec::validate() const {
  if (name.empty()) bad("sensor with an empty name");
  try {
    frustum.validate();
  } catch (const std::invalid_argument& e) {
    bad(fmt::format("sensor '{}': {}", name, e.what()));
  }
  if (!finite(period) || period <= 0.0)
    bad(fmt::format("sensor '{}': period {} must be > 0", name, period));
}

bool FrustumSensorSpec::sees(const Eigen::Vector3d& p_world) const {
  return frustum.contains(pose.isometry().inverse() * p_world);
}

void BreakBeamSpec::validate() const {
  if (name.empty()) bad("break beam with an empty name");
  if (!finite(y) || !finite(half_width) || half_width <= 0.0)
    bad(fmt::format("break beam '{}': half_width {} must be > 0", name, half_width));
  if (!(x_min < x_max) || !(z_min < z_max))
    bad(fmt::format("break beam '{}': empty x or z span", name));
}

bool BreakBeamSpec::broken_by(const Eigen::Vector3d& p) const {
  return std::abs(p.y() - y) <= half_width && p.x() >= x_min && p.x() <= x_max &&
         p.z() >= z_min && p.z() <= z_max;
}

Pose to_world(const SensorReport& report, const Detection& detection) {
  return Pose::from_isometry(report.sensor_pose.isometry() * detection.pose.isometry());
}

// ---- FrustumSensor ----

FrustumSensor::FrustumSensor(SensorKind kind, FrustumSensorSpec spec, NoiseOptions noise,
                             std::uint64_t seed)
    : kind_(kind), spec_(std::move(spec)), noise_(noise), rng_(seed) {
  spec_.validate();
  noise_.validate();
  if (kind_ == SensorKind::BreakBeam) bad("a frustum sensor cannot be a break beam");
  world_to_sensor_ = spec_.pose.isometry().inverse();
}

std::optional<SensorReport> FrustumSensor::tick(double sim_time,
                                                const std::vector<PartState>& parts) {
  const auto period = static_cast<long long>(std::floor(sim_time / spec_.period + 1e-9));
  if (last_period_ && *last_period_ == period) return std::nullopt;
  last_period_ = period;

  SensorReport r;
  r.sensor = spec_.name;
  r.kind = kind_;
  r.time = sim_time;
  r.sensor_pose = spec_.pose;
  const bool qc = kind_ == SensorKind::QualityControl;
  for (const auto& p : parts) {
    if (qc && !p.faulty) continue;
    const Eigen::Isometry3d T = world_to_sensor_ * p.pose.isometry();
    if (!spec_.frustum.contains(T.translation())) continue;
    Eigen::Vector3d pos = T.translation();
    for (int i = 0; i < 3; ++i) pos[i] += rng_.normal(noise_.pos_std);
    Eigen::Vector3d w;
    for (int i = 0; i < 3; ++i) w[i] = rng_.normal(noise_.rot_std);
    Eigen::Matrix3d R = T.linear();
    if (w.norm() > 0.0) R = R * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    Detection d;
    if (!qc) {
      d.type = p.type;
      d.colour = p.colour;
    }
    d.pose.xyz = pos;
    d.pose.rpy = rpy_from_rotation(R);
    r.detections.push_back(std::move(d));
  }
  std::sort(r.detections.begin(), r.detections.end(), [](const Detection& a, const Detection& b) {
    return std::tie(a.type, a.colour, a.pose.xyz.x(), a.pose.xyz.y(), a.pose.xyz.z()) <
           std::tie(b.type, b.colour, b.pose.xyz.x(), b.pose.xyz.y(), b.pose.xyz.z());
  });
  return r;
}

// ---- BreakBeam ----

BreakBeam::BreakBeam(BreakBeamSpec spec) : spec_(std::move(spec)) { spec_.validate(); }

std::optional<SensorReport> BreakBeam::tick(double sim_time, const std::vector<PartState>& parts) {
  const bool now = std::any_of(parts.begin(), parts.end(),
                               [&](const PartState& p) { return spec_.broken_by(p.pose.xyz); });
  if (now == state_) return std::nullopt;
  state_ = now;
  SensorReport r;
  r.sensor = spec_.name;
  r.kind = SensorKind::BreakBeam;
  r.time = sim_time;
  r.sensor_pose.xyz = {(spec_.x_min + spec_.x_max) / 2, spec_.y, (spec_.z_min + spec_.z_max) / 2};
  r.object_detected = now;
  return r;
}

// ---- defaults ----

std::vector<LogicalCameraSpec> default_cameras() {
  std::vector<LogicalCameraSpec> v;
  for (int b = 1; b <= layout::kNumBins; ++b) {
    const Eigen::Vector3d centre(layout::kBinX, layout::kBinY[b - 1], layout::kBinFloorZ);
    v.push_back(looking_down(fmt::format("logical_camera_bin{}", b), centre, 1.0, 0.8, 1.0));
  }
  const Eigen::Vector3d belt(layout::kBeltX, layout::kBeltCameraY, layout::kBeltTopZ);
  v.push_back(looking_down("logical_camera_belt", belt, 1.0, 0.8, 1.0));
  for (int a = 1; a <= layout::kNumAgvs; ++a) {
    // Tray 0.5 (world x = sensor z) x 0.7 (world y = sensor y): aspect 1.4.
    v.push_back(looking_down(fmt::format("logical_camera_agv{}", a), layout::tray_origin(a), 1.0,
                             0.9, 1.4));
  }
  return v;
}

std::vector<QualityControlSpec> default_quality_sensors() {
  std::vector<QualityControlSpec> v;
  for (int a = 1; a <= layout::kNumAgvs; ++a) {
    v.push_back(looking_down(fmt::format("quality_control_sensor_{}", a), layout::tray_origin(a),
                             0.9, 0.9, 1.4));
  }
  return v;
}

std::vector<BreakBeamSpec> default_break_beams() {
  BreakBeamSpec b;
  b.x_min = layout::kBeltX - layout::kBeltWidth / 2;
  b.x_max = layout::kBeltX + layout::kBeltWidth / 2;
  b.z_min = layout::kBeltTopZ - 0.06;
  b.z_max = layout::kBeltTopZ + 0.3;
  return {b};
}

void SensorSuiteOptions::validate() const {
  noise.validate();
  std::set<std::string> names;
  auto unique = [&](const std::string& n) {
    if (!names.insert(n).second) bad(fmt::format("duplicate sensor name '{}'", n));
  };
  for (const auto& c : cameras) c.validate(), unique(c.name);
  for (const auto& q : quality) q.validate(), unique(q.name);
  for (const auto& b : beams) b.validate(), unique(b.name);
}

SensorSuiteOptions SensorSuiteOptions::from_settings(const orders::ExperimentSettings& s,
                                                     std::uint64_t seed) {
  SensorSuiteOptions o;
  o.noise.pos_std = s.sensor_pos_noise;
  o.noise.rot_std = s.sensor_rot_noise;
  o.seed = seed;
  return o;
}

// ---- SensorSuite ----

SensorSuite::SensorSuite(SensorSuiteOptions o) {
  o.validate();
  std::uint64_t i = 0;
  for (auto& c : o.cameras) cameras_.emplace_back(std::move(c), o.noise, mix_seed(o.seed, i++));
  for (auto& q : o.quality) quality_.emplace_back(std::move(q), o.noise, mix_seed(o.seed, i++));
  for (auto& b : o.beams) beams_.emplace_back(std::move(b));
}

std::vector<SensorReport> SensorSuite::tick(double sim_time, const std::vector<PartState>& parts,
                                            bool blackout) {
  std::vector<SensorReport> out;
  if (blackout) return out;
  for (auto& c : cameras_)
    if (auto r = c.tick(sim_time, parts)) out.push_back(std::move(*r));
  for (auto& q : quality_)
    if (auto r = q.tick(sim_time, parts)) out.push_back(std::move(*r));
  for (auto& b : beams_)
    if (auto r = b.tick(sim_time, parts)) out.push_back(std::move(*r));
  return out;
}

}  // namespace raekit::sim
