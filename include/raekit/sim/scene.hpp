#pragma once
/// The scene builder: the static cell (scenes/cell.xml) + two arms (scenes/arm*.xml.in) + the
/// parts of one trial, as ONE self-contained MJCF text compiled through the VFS (no temp files).
///
/// Every part of the trial is a free body from the start. Parts that are not in the cell at time
/// 0 (belt arrivals) start parked in the staging area (layout::kStagingX...) and the World moves
/// them onto the belt at their spawn time; parts removed past the belt end or delivered on an
/// AGV are parked again.
#include <cstdint>
#include <string>
#include <vector>

#include "raekit/common/pose.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/mujoco.hpp"

namespace raekit::sim {

/// One part to put in the scene, in world terms.
struct PartSpec {
  std::string name;            ///< instance name ("gear_part_0"): also the MJCF body name
  std::string type;            ///< one of orders::part_types()
  Pose pose;                   ///< world pose where it appears (origin = bottom centre)
  double spawn_time = 0.0;     ///< seconds; parts with from_belt && spawn_time > 0 start parked
  bool from_belt = false;      ///< a belt arrival (spawned onto the moving belt)
  bool faulty = false;         ///< hidden ground truth
  /// 2020's "red", "green", "blue", or "" (the type's own colour). Last, so that positional
  /// initialisers of the fields above stay valid.
  std::string colour;
};

/// One part of a built scene (what the World needs to know about it).
struct PartEntry {
  std::string name, type;
  Pose spawn_pose;             ///< world pose at its spawn time
  Pose park_pose;              ///< its own staging spot (world)
  double spawn_time = 0.0;
  bool from_belt = false;
  bool starts_parked = false;  ///< in the staging area at t = 0 (spawned later)
  bool faulty = false;
  std::string colour;          ///< "" = none (PartSpec::colour)
};

/// The parts of a built scene, in body order.
struct PartRegistry {
  std::vector<PartEntry> parts;
  /// Index of the part named `name`, or -1.
  [[nodiscard]] int find(const std::string& name) const;
};

/// Options of the scene builder.
struct SceneOptions {
  /// Directory of cell.xml, arm.xml.in and arm_actuators.xml.in.
  std::string scene_dir = RAEKIT_SOURCE_DIR "/scenes";
  double timestep = 0.002;  ///< s
  /// Contact and constraint buffers and the mjtNum stack per mjData; 0 sizes them from the
  /// number of parts (auto_sizes()). mj_makeData and mj_resetData touch all of it, and the
  /// constraint buffer grows with njmax squared, so oversizing costs seconds per World.
  int nconmax = 0;
  int njmax = 0;
  int nstack = 0;
  /// These options with every 0 size replaced by its value for a scene of n_parts parts.
  [[nodiscard]] SceneOptions auto_sizes(std::size_t n_parts) const;
  /// Throws std::invalid_argument on negative sizes or a bad timestep.
  void validate() const;
};

/// A scene: the MJCF text and its part registry.
struct Scene {
  std::string xml;
  PartRegistry parts;
};

/// A compiled scene.
struct Cell {
  ModelPtr model;
  PartRegistry parts;
  std::string xml;
};

/// The world pose of `pose` given in a trial frame: "binN" (bin corner), "belt" (belt origin),
/// "world", "agvN::kit_tray_N" / "kit_tray_N" (tray at its station). Throws InputError for an
/// unknown frame.
[[nodiscard]] Pose frame_to_world(const std::string& frame, const Pose& pose);
/// A bin part's pose (bin-corner frame) moved, where needed, so that its centre lies at least its
/// footprint radius (at most 0.1 m) inside the 0.6 m bin: 2017/2018 grids written for other bins
/// can start on the wall. 2019's grids are all inside already and do not move.
[[nodiscard]] Pose in_bin(const std::string& type, const Pose& pose);
/// The world-frame specs of orders::plan_parts() instances; bin parts kept inside by in_bin().
[[nodiscard]] std::vector<PartSpec> parts_from_instances(
    const std::vector<orders::PartInstance>& instances);
/// Staging spot number `index` (world, on the floor).
[[nodiscard]] Pose park_pose(int index);
/// The MJCF body text of one part (used by build_scene; exposed for tests). A colour ("red",
/// "green", "blue") overrides the type's material colour; "" keeps it.
/// Throws std::invalid_argument for an unknown type or colour.
[[nodiscard]] std::string part_body_xml(const std::string& name, const std::string& type,
                                        const Pose& pose, const std::string& colour = "");
/// The RGBA MJCF text of a part colour ("0.8 0.1 0.1 1" for red); throws for an unknown one.
[[nodiscard]] std::string colour_rgba(const std::string& colour);

/// The populated cell. Throws std::invalid_argument (bad options, unknown part type, duplicate
/// names) or std::runtime_error (scene files unreadable).
[[nodiscard]] Scene build_scene(const std::vector<PartSpec>& parts, const SceneOptions& opts = {});
/// The populated cell of a trial: build_scene(parts_from_instances(plan_parts(trial, seed))).
[[nodiscard]] Scene build_scene(const orders::Trial& trial, std::uint64_t seed,
                                const SceneOptions& opts = {});
/// build_scene + compile_mjcf. Throws MujocoError when MuJoCo rejects the model.
[[nodiscard]] Cell build_cell(const std::vector<PartSpec>& parts, const SceneOptions& opts = {});
[[nodiscard]] Cell build_cell(const orders::Trial& trial, std::uint64_t seed,
                              const SceneOptions& opts = {});

}  // namespace raekit::sim
