#pragma once
/// The cell's fixed geometry (ARIAC 2019 layout, world frame, metres). One source of truth for the
/// scene builder, the motion planner, the domain models and the tests.
#include <array>
#include <string>

#include <Eigen/Core>

namespace raekit::sim::layout {

// ---- Arms: UR10 DH parameters (standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha)) ----
inline constexpr double kD1 = 0.1273, kA2 = -0.612, kA3 = -0.5723, kD4 = 0.163941, kD5 = 0.1157,
                        kD6 = 0.0922;
inline constexpr std::array<double, 6> kDhD = {kD1, 0, 0, kD4, kD5, kD6};
inline constexpr std::array<double, 6> kDhA = {0, kA2, kA3, 0, 0, 0};
inline constexpr std::array<double, 6> kDhAlpha = {1.5707963267948966, 0, 0, 1.5707963267948966,
                                                   -1.5707963267948966, 0};
inline constexpr int kNumArms = 2;
/// Arm i (0 -> "arm1", 1 -> "arm2") base on its rail at rail position 0.
inline constexpr std::array<double, 2> kArmBaseY = {0.92, -0.92};
inline constexpr double kArmBaseX = 0.3, kArmBaseZ = 0.9;
inline constexpr double kRailTravel = 1.18;  ///< rail joint range [-travel, travel] along world y
inline constexpr double kRailSpeed = 1.0;    ///< m/s
/// Suction cup: a disc of radius kCupRadius, its face kCupLength beyond the flange along flange z.
inline constexpr double kCupRadius = 0.05, kCupLength = 0.06;
inline constexpr double kGripMaxAngleDeg = 18.0;

// ---- Bins: six 0.6 x 0.6 bins at x = -0.3; bin1 at y = -1.916 ... bin6 at y = +1.916 ----
inline constexpr int kNumBins = 6;
inline constexpr double kBinX = -0.3, kBinSize = 0.6, kBinFloorZ = 0.72;
inline constexpr std::array<double, 6> kBinY = {-1.916, -1.15, -0.383, 0.383, 1.15, 1.916};
/// The bin frame (what models_over_bins' xyz_start is relative to): the bin's corner at
/// (x - size/2, y - size/2, floor z), axes aligned with the world.
[[nodiscard]] inline Eigen::Vector3d bin_corner(int bin /*1..6*/) {
  return {kBinX - kBinSize / 2, kBinY[bin - 1] - kBinSize / 2, kBinFloorZ};
}

// ---- Conveyor belt: along y at x = 1.2, top at z = 0.91, 0.65 wide, moving toward -y ----
inline constexpr double kBeltX = 1.2, kBeltTopZ = 0.91, kBeltWidth = 0.65;
inline constexpr double kBeltYStart = 4.0, kBeltYEnd = -4.0;  ///< parts spawn at y start, removed past end
/// The belt camera's centre (it looks down on the belt).
inline constexpr double kBeltCameraY = 3.0;
inline constexpr double kBeltSpeed = 0.2;                     ///< m/s toward -y (default)
/// Belt frame (belt_models' poses): origin on the belt top at (kBeltX, kBeltYStart), world-aligned.
[[nodiscard]] inline Eigen::Vector3d belt_origin() { return {kBeltX, kBeltYStart, kBeltTopZ}; }

// ---- AGVs with kit trays: agv1 at (0.3, +3.0), agv2 at (0.3, -3.0); tray 0.5 x 0.7 at z 0.75 ----
inline constexpr int kNumAgvs = 2;
inline constexpr double kAgvX = 0.3;
/// The AGV stations sit 0.3 m nearer the rails than ARIAC 2019's (y = +-3.3): the rails end at
/// y = +-2.10 and a UR10 with its cup pointing down reaches about 1.28 m along the rail axis at
/// tray height, so at +-3.3 only the near half of a tray was reachable. At +-3.0 the whole tray
/// (y 2.65..3.35) is reachable by the arm on its side, and only by it; the gap between bins
/// 1/6 (|y| <= 2.22) and the trays stays free for the discard throws (domain).
inline constexpr std::array<double, 2> kAgvY = {3.0, -3.0};
inline constexpr double kTrayZ = 0.75, kTraySizeX = 0.5, kTraySizeY = 0.7;
inline constexpr double kAgvDriveOff = 8.0, kAgvReturn = 10.0;  ///< seconds
/// Kit tray frame (product poses, "agvN::kit_tray_N"): tray centre on its surface, world-aligned.
[[nodiscard]] inline Eigen::Vector3d tray_origin(int agv /*1..2*/) {
  return {kAgvX, kAgvY[agv - 1], kTrayZ};
}

// ---- Names (MJCF) ----
[[nodiscard]] inline std::string arm_name(int i /*0..1*/) { return i == 0 ? "arm1" : "arm2"; }
/// Joint names of arm "armN": armN_rail, armN_shoulder_pan, armN_shoulder_lift, armN_elbow,
/// armN_wrist_1, armN_wrist_2, armN_wrist_3. Bodies: armN_base (rail carriage), armN_link1..6,
/// armN_flange (DH frame 6), armN_cup (suction cup), site armN_tcp (cup face centre).
inline const std::array<const char*, 7> kJointSuffix = {"rail",    "shoulder_pan", "shoulder_lift",
                                                       "elbow",   "wrist_1",      "wrist_2",
                                                       "wrist_3"};


// ---- Added by the scene builder (sim/scene.hpp) ----
/// Parking (staging) area for parts not in the cell (belt parts before their arrival, parts
/// removed past the belt end, delivered parts): a grid on the floor far from the cell.
inline constexpr double kStagingX = -15.0, kStagingY = -6.0, kStagingSpacing = 0.5;
inline constexpr int kStagingColumns = 24;
/// How far an AGV drives away from its station along y (away from the cell) when delivering.
inline constexpr double kAgvDriveDistance = 4.0;
/// Belt carrier surface wrap period (m): the belt body's slide joint is kept in [-wrap, 0]. Two
/// of the carrier's 0.6 m boxes (scenes/cell.xml), so a wrap puts every seam back where it was.
inline constexpr double kBeltWrap = 1.2;
/// Contact margin of the suction cup geom: cup contacts (and the vacuum's pull) act from this
/// distance, so a held part's top face hangs about kCupMargin below the cup face (site armN_tcp).
inline constexpr double kCupMargin = 0.004;
/// Part sizes (collision geometry, metres). The part frame is at the bottom centre of the part,
/// z up: a part lying on a surface has its origin on it; its top face is at z = part height.
inline constexpr double kGearRadius = 0.039, kGearHeight = 0.012;
inline constexpr double kPistonRodX = 0.059, kPistonRodY = 0.161, kPistonRodHeight = 0.0075;
inline constexpr double kGasketX = 0.189, kGasketY = 0.094, kGasketHeight = 0.020;
inline constexpr double kPulleyRadius = 0.1125, kPulleyHubRadius = 0.07, kPulleyHeight = 0.07;
inline constexpr double kDiskRadius = 0.063, kDiskHeight = 0.023;
/// Height of a part type's top face above its origin (0 for an unknown type).
[[nodiscard]] inline double part_height(const std::string& type) {
  if (type == "gear_part") return kGearHeight;
  if (type == "piston_rod_part") return kPistonRodHeight;
  if (type == "gasket_part") return kGasketHeight;
  if (type == "pulley_part") return kPulleyHeight;
  if (type == "disk_part") return kDiskHeight;
  return 0.0;
}

}  // namespace raekit::sim::layout
