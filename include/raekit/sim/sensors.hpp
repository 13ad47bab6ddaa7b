#pragma once
/// Simulated ARIAC 2019 sensors on plain data: logical cameras, quality-control sensors, a break
/// beam, and the suite that runs them each step with sensor-blackout gating.
///
/// No MuJoCo here. The World gives the ground-truth part states each step; the reports returned
/// are ALL an agent may know about parts: no instance names, only types (cameras), poses in the
/// sensor frame with noise, the sensor's own world pose, and break-beam transitions.
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "raekit/common/pose.hpp"
#include "raekit/common/random.hpp"

namespace raekit::orders {
struct ExperimentSettings;
}

namespace raekit::sim {

/// Ground truth of one part at one instant, as the World knows it. Never shown to the agent.
struct PartState {
  std::string name;  ///< instance name (ground truth only: never reported)
  std::string type;  ///< "gear_part", ...
  Pose pose;         ///< world frame
  bool faulty = false;
  std::string colour;  ///< 2020's "red", "green", "blue", or "" (none)
};

/// A portable Gaussian generator: std::mt19937_64 (its output sequence is fixed by the standard)
/// and our own Box-Muller transform on its raw 64-bit output, so the same seed gives the same
/// numbers with every standard library (std::normal_distribution does not).
class GaussianRng {
 public:
  explicit GaussianRng(std::uint64_t seed = 0) : engine_(seed) {}
  /// Uniform in the open interval (0, 1), from the top 53 bits of one engine draw.
  [[nodiscard]] double uniform();
  /// Standard normal N(0, 1) (Box-Muller; the second value of each pair is kept for the next call).
  [[nodiscard]] double normal();
  /// N(0, std^2); std = 0 gives exactly 0 without consuming randomness.
  [[nodiscard]] double normal(double std_dev) { return std_dev > 0.0 ? std_dev * normal() : 0.0; }

 private:
  std::mt19937_64 engine_;
  std::optional<double> spare_;
};

/// Independent sub-seeds (one per sensor) of one seed: output `index` of the splitmix64 stream
/// whose state starts at `seed`.
[[nodiscard]] constexpr std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  return splitmix64(seed + kSplitMix64Gamma * index);
}

/// A view frustum like Gazebo's logical camera: the sensor looks along its +x axis; a point
/// p (sensor frame) is inside when near <= p.x <= far, |p.y| <= p.x tan(hfov/2) and
/// |p.z| <= p.x tan(hfov/2) / aspect (aspect = width / height of the image plane).
struct Frustum {
  double near = 0.2;    ///< m
  double far = 1.3;     ///< m
  double hfov = 0.8;    ///< horizontal field of view (rad), spans the sensor's y axis
  double aspect = 1.0;  ///< tan(hfov/2) / tan(vfov/2); the vertical span is the sensor's z axis

  /// Throws std::invalid_argument: near < 0, far <= near, hfov outside (0, pi), aspect <= 0.
  void validate() const;
  /// Whether the point `p_sensor` (sensor frame) is inside; boundaries count as inside.
  [[nodiscard]] bool contains(const Eigen::Vector3d& p_sensor) const;
};

/// Position/orientation noise of the reported poses.
struct NoiseOptions {
  double pos_std = 0.001;  ///< m, per axis
  double rot_std = 0.01;   ///< rad, per axis of a small rotation vector applied in the part frame

  /// Throws std::invalid_argument on negative or non-finite values.
  void validate() const;
};

/// A frustum sensor's placement and cadence (logical cameras and quality-control sensors).
struct FrustumSensorSpec {
  std::string name;      ///< "logical_camera_bin1", "quality_control_sensor_1", ...
  Pose pose;             ///< sensor frame in the world (+x is the viewing direction)
  Frustum frustum;
  double period = 0.1;   ///< s between reports (10 Hz)

  /// Throws std::invalid_argument: empty name, bad frustum, period <= 0.
  void validate() const;
  /// Whether the world point is inside this sensor's frustum.
  [[nodiscard]] bool sees(const Eigen::Vector3d& p_world) const;
};
using LogicalCameraSpec = FrustumSensorSpec;
using QualityControlSpec = FrustumSensorSpec;

/// A break beam across the belt: a part breaks it while its origin is within `half_width` of the
/// plane y = `y` and within the belt's x span and the z span above the belt.
struct BreakBeamSpec {
  std::string name = "break_beam_belt";
  double y = 2.4;             ///< world y of the beam
  double half_width = 0.03;   ///< m: a part's origin this close to the beam plane breaks it
  double x_min = 0.875, x_max = 1.525;  ///< the belt's width (layout::kBeltX -+ kBeltWidth / 2)
  double z_min = 0.85, z_max = 1.2;     ///< above the belt top (layout::kBeltTopZ = 0.91)

  /// Throws std::invalid_argument: empty name, half_width <= 0, empty x or z span.
  void validate() const;
  /// Whether a part origin at `p_world` breaks the beam.
  [[nodiscard]] bool broken_by(const Eigen::Vector3d& p_world) const;
};

/// One part seen by a frustum sensor.
struct Detection {
  std::string type;  ///< part type; always "" for quality-control sensors
  Pose pose;         ///< part pose in the sensor frame, with noise
  /// The part's colour as ARIAC 2020's logical camera reports it in the model type
  /// ("gear_part_red"); "" for an uncoloured part and always for quality-control sensors.
  std::string colour;
};

enum class SensorKind { LogicalCamera, QualityControl, BreakBeam };

/// What one sensor published at one instant.
struct SensorReport {
  std::string sensor;  ///< the sensor's name
  SensorKind kind = SensorKind::LogicalCamera;
  double time = 0.0;   ///< sim time of the report
  Pose sensor_pose;    ///< the sensor's world pose (world = sensor_pose * detection.pose)
  /// Cameras and QC sensors: the parts seen, sorted by (type, colour, noisy x, y, z) so the order
  /// reveals nothing about ground-truth instances. May be empty (a report that nothing is seen).
  std::vector<Detection> detections;
  bool object_detected = false;  ///< BreakBeam only: the new beam state (true = broken)
};

/// A detection's pose in the world: report.sensor_pose * detection.pose (what an agent does with
/// a report; it needs nothing else).
[[nodiscard]] Pose to_world(const SensorReport& report, const Detection& detection);

/// A frustum sensor: every part whose origin is in the frustum, with its noisy pose, once per
/// period (a report when sim time enters a new period, i.e. floor(t / period) changes; the first
/// tick always reports). LogicalCamera reports types; QualityControlSensor only faulty parts,
/// without type.
class FrustumSensor {
 public:
  /// Throws std::invalid_argument when the spec or noise is invalid.
  FrustumSensor(SensorKind kind, FrustumSensorSpec spec, NoiseOptions noise, std::uint64_t seed);
  /// The report for this instant, or nullopt when this period was already reported.
  [[nodiscard]] std::optional<SensorReport> tick(double sim_time,
                                                 const std::vector<PartState>& parts);
  [[nodiscard]] const FrustumSensorSpec& spec() const { return spec_; }
  [[nodiscard]] SensorKind kind() const { return kind_; }

 private:
  SensorKind kind_;
  FrustumSensorSpec spec_;
  NoiseOptions noise_;
  GaussianRng rng_;
  Eigen::Isometry3d world_to_sensor_;
  std::optional<long long> last_period_;
};

/// ARIAC's logical camera: type and noisy pose (sensor frame) of every part in its frustum.
class LogicalCamera : public FrustumSensor {
 public:
  LogicalCamera(FrustumSensorSpec spec, NoiseOptions noise, std::uint64_t seed)
      : FrustumSensor(SensorKind::LogicalCamera, std::move(spec), noise, seed) {}
};

/// ARIAC's quality-control sensor: only the faulty parts in its frustum, by noisy pose only
/// (Detection::type is always "").
class QualityControlSensor : public FrustumSensor {
 public:
  QualityControlSensor(FrustumSensorSpec spec, NoiseOptions noise, std::uint64_t seed)
      : FrustumSensor(SensorKind::QualityControl, std::move(spec), noise, seed) {}
};

/// A break beam: reports each change of state (part entered / left the beam) with its time.
/// Evaluated every tick. The first tick reports only when the beam starts broken.
class BreakBeam {
 public:
  /// Throws std::invalid_argument when the spec is invalid.
  explicit BreakBeam(BreakBeamSpec spec);
  /// A report when the state differs from the last reported one, else nullopt.
  [[nodiscard]] std::optional<SensorReport> tick(double sim_time,
                                                 const std::vector<PartState>& parts);
  [[nodiscard]] bool state() const { return state_; }
  [[nodiscard]] const BreakBeamSpec& spec() const { return spec_; }

 private:
  BreakBeamSpec spec_;
  bool state_ = false;
};

/// The default sensors of the cell, in layout terms (layout.hpp), all looking straight down
/// (rpy = (0, pi/2, 0): sensor +x = world -z, sensor y = world y, sensor z = world x):
/// one camera 1 m above each bin floor ("logical_camera_bin1".."6"), one over the upstream belt
/// ("logical_camera_belt", y = 3.0), one over each kit tray ("logical_camera_agv1", "_agv2").
[[nodiscard]] std::vector<LogicalCameraSpec> default_cameras();
/// One quality-control sensor over each kit tray ("quality_control_sensor_1", "_2").
[[nodiscard]] std::vector<QualityControlSpec> default_quality_sensors();
/// One break beam across the belt, upstream of the arms' reach (y = 2.4).
[[nodiscard]] std::vector<BreakBeamSpec> default_break_beams();

/// How to build a SensorSuite.
struct SensorSuiteOptions {
  std::vector<LogicalCameraSpec> cameras = default_cameras();
  std::vector<QualityControlSpec> quality = default_quality_sensors();
  std::vector<BreakBeamSpec> beams = default_break_beams();
  NoiseOptions noise;       ///< for cameras and QC sensors
  std::uint64_t seed = 0;   ///< each sensor gets mix_seed(seed, its index)

  /// Throws std::invalid_argument naming the first bad sensor (also on duplicate names).
  void validate() const;
  /// The defaults with the noise of the trial's `raekit:` settings.
  [[nodiscard]] static SensorSuiteOptions from_settings(const orders::ExperimentSettings& s,
                                                        std::uint64_t seed);
};

/// All the sensors of the cell. The World calls tick() every step.
class SensorSuite {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit SensorSuite(SensorSuiteOptions options = {});
  /// Reports of this instant: cameras, then QC sensors, then break beams, each in spec order.
  /// During a blackout nothing is returned and no sensor updates (cadence and beam state are
  /// frozen; when it ends, a beam whose state changed meanwhile reports the new state).
  [[nodiscard]] std::vector<SensorReport> tick(double sim_time,
                                               const std::vector<PartState>& parts,
                                               bool blackout);
  [[nodiscard]] const std::vector<LogicalCamera>& cameras() const { return cameras_; }
  [[nodiscard]] const std::vector<QualityControlSensor>& quality() const { return quality_; }
  [[nodiscard]] const std::vector<BreakBeam>& beams() const { return beams_; }

 private:
  std::vector<LogicalCamera> cameras_;
  std::vector<QualityControlSensor> quality_;
  std::vector<BreakBeam> beams_;
};

}  // namespace raekit::sim
