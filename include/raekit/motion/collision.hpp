#pragma once
/// The collision model of the cell in FCL: static world geometry taken from the compiled mjModel,
/// the arms' links posed by forward kinematics, held parts and optional extra obstacles.
///
/// What is static: geoms of the world body and of bodies welded to it (no joint on the way to the
/// world), plus the bodies named in CollisionOptions::static_bodies (and their subtrees), e.g.
/// AGV trays or sensors on joints, taken at their pose in the mjData given. Geoms of the arms are
/// the arms; every other geom (free parts, moving bodies) is ignored unless passed as an Obstacle
/// (see free_body_obstacles()). Visual-only geoms (contype = conaffinity = 0) are skipped by
/// default.
///
/// Thread safety: a CollisionModel is immutable after construction; queries are const and create
/// their own FCL objects, so one model can be shared by threads.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fcl/fcl.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "raekit/motion/kinematics.hpp"

namespace raekit::motion {

/// A collision shape (an FCL geometry, shared, immutable).
class Shape {
 public:
  enum class Type { Box, Sphere, Cylinder, Capsule, Mesh };
  /// A box with half extents `half`.
  [[nodiscard]] static Shape box(const Eigen::Vector3d& half);
  [[nodiscard]] static Shape sphere(double radius);
  /// A cylinder / capsule along its local z, centred, of `half_length` (excluding caps).
  [[nodiscard]] static Shape cylinder(double radius, double half_length);
  [[nodiscard]] static Shape capsule(double radius, double half_length);
  /// A triangle mesh (fcl::BVHModel<OBBRSS>).
  [[nodiscard]] static Shape mesh(const std::vector<Eigen::Vector3d>& vertices,
                                  const std::vector<Eigen::Vector3i>& triangles);
  /// A triangle mesh loaded from a file with assimp (STL, OBJ, DAE, ...), all meshes of the file
  /// merged with their node transforms applied, vertices multiplied by `scale`. Used for geometry
  /// that is not in the compiled mjModel, e.g. the mesh of a part held by the gripper. Throws
  /// std::runtime_error if the file cannot be read or holds no triangles.
  [[nodiscard]] static Shape mesh_from_file(const std::string& path, double scale = 1.0);

  [[nodiscard]] Type type() const { return type_; }
  /// Primitive dimensions: box half extents; (radius, half length, 0) for cylinders and
  /// capsules; (radius, 0, 0) for spheres; zero for meshes.
  [[nodiscard]] const Eigen::Vector3d& size() const { return size_; }
  /// This shape grown by `pad` in every direction (primitives; a mesh is returned unchanged).
  [[nodiscard]] Shape padded(double pad) const;
  [[nodiscard]] const std::shared_ptr<fcl::CollisionGeometryd>& geometry() const { return geom_; }

 private:
  Type type_ = Type::Sphere;
  Eigen::Vector3d size_ = Eigen::Vector3d::Zero();
  std::shared_ptr<fcl::CollisionGeometryd> geom_;
};

/// A part held by the gripper: its shape and its pose in the TCP frame.
struct HeldObject {
  Shape shape;
  Eigen::Isometry3d tcp_T_object = Eigen::Isometry3d::Identity();
};

/// An extra obstacle at a world pose (a part lying in a bin, a test box).
struct Obstacle {
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string name;
};

/// What else is in the world at a query besides the static geometry.
struct WorldCollisionState {
  std::optional<ArmConfig> other_arm;     ///< the other arm's configuration (nullopt: ignore it)
  std::optional<HeldObject> held;         ///< held by the queried arm
  std::optional<HeldObject> other_held;   ///< held by the other arm (needs other_arm)
  std::vector<Obstacle> obstacles;        ///< extra obstacles
};

/// Options of CollisionModel.
struct CollisionOptions {
  /// Bodies (with their subtrees) treated as static at their pose in the mjData given, although
  /// they are on joints (e.g. "agv1", "agv2", "bin3" if bins were on joints).
  std::vector<std::string> static_bodies;
  /// Arm links (and held parts) are grown by this margin (m) against the world, obstacles and
  /// the other arm.
  double padding = 0.01;
  /// Margin for self-collision between non-adjacent links of one arm.
  double self_padding = 0.0;
  /// Include visual-only geoms (contype = conaffinity = 0) in the static world.
  bool include_visual_geoms = false;
  /// The arms' geoms are their shape for planning: visual-only ones are included (the cup body is
  /// visual in the template; its contacts come from small pads inside it), and geoms with a
  /// bounding radius below arm_min_geom_radius (those contact pads) are skipped.
  bool arm_visual_geoms = true;
  double arm_min_geom_radius = 0.01;
  /// Arm bodies, by suffix ("base" -> armN_base), not checked against the static world: the
  /// carriage rides on its rail.
  std::vector<std::string> world_ignored_arm_bodies = {"base"};
  /// Random configurations sampled (fixed seed) to find link pairs of one arm in collision in
  /// every sample (structural contact): those pairs are not checked for self-collision.
  int self_collision_samples = 1000;
  void validate() const;
};

/// The first colliding pair found (names of the two geoms / objects).
struct CollisionReport {
  bool collision = false;
  std::string first, second;
};

/// The collision model of the cell. Needs the bodies armN_base.. of each arm queried.
class CollisionModel {
 public:
  /// `d` gives the poses of the static bodies (nullptr: the model's qpos0 pose). Throws
  /// std::invalid_argument for bad options or an unknown static body name.
  CollisionModel(const mjModel* m, const mjData* d = nullptr, CollisionOptions options = {});

  /// True if arm `arm` at `q` touches the static world, the obstacles, the other arm (at
  /// state.other_arm, with what it holds), itself (non-adjacent links), or if its held part does.
  [[nodiscard]] bool in_collision(int arm, const ArmConfig& q,
                                  const WorldCollisionState& state = {}) const;
  /// Like in_collision() but names the first pair found.
  [[nodiscard]] CollisionReport check(int arm, const ArmConfig& q,
                                      const WorldCollisionState& state = {}) const;
  /// Smallest distance (m) between arm `arm` (padded links and held part) and everything
  /// in_collision() checks it against; 0 when in collision. Self-distance is not included.
  [[nodiscard]] double distance(int arm, const ArmConfig& q,
                                const WorldCollisionState& state = {}) const;

  [[nodiscard]] bool has_arm(int arm) const;
  /// The arm's kinematics, with the joint limits of the model (joint_limits_from_model).
  [[nodiscard]] const ArmKinematics& kinematics(int arm) const;
  [[nodiscard]] const CollisionOptions& options() const { return options_; }
  /// Names of the static world objects (geom names, or "body/geom#i" when unnamed).
  [[nodiscard]] std::vector<std::string> static_object_names() const;
  /// Number of arm geoms of arm `arm` and the self-collision pairs checked (geom indices).
  [[nodiscard]] std::size_t num_arm_geoms(int arm) const;
  [[nodiscard]] const std::vector<std::pair<int, int>>& self_pairs(int arm) const;

  struct ArmGeom;    // implementation detail (public for the .cpp's helpers)
  struct StaticObj;  // implementation detail

 private:
  CollisionOptions options_;
  std::vector<std::shared_ptr<StaticObj>> statics_;
  std::shared_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
  struct ArmData;
  std::vector<std::shared_ptr<ArmData>> arms_;  // index = arm, null if absent

  [[nodiscard]] CollisionReport check_impl(int arm, const ArmConfig& q,
                                           const WorldCollisionState& state, bool self) const;
};

/// The position limits of arm `arm` from its joints' ranges in `m` (unlimited joints keep
/// JointLimits::defaults()). CollisionModel's kinematics use these. Throws std::invalid_argument if
/// a joint is missing.
[[nodiscard]] JointLimits joint_limits_from_model(const mjModel* m, int arm);

/// Obstacles for the geoms of free bodies (parts) at their poses in `d`, optionally only bodies
/// whose name starts with `prefix`. Meshes become their vertex meshes, other geoms primitives.
[[nodiscard]] std::vector<Obstacle> free_body_obstacles(const mjModel* m, const mjData* d,
                                                        const std::string& prefix = "");

/// The shape of MuJoCo geom `g` (planes become a 100 m x 100 m x 1 m slab under the plane, with
/// the offset returned in `plane_offset` if non-null; height fields are not supported: throws).
[[nodiscard]] Shape shape_of_geom(const mjModel* m, int g,
                                  Eigen::Isometry3d* local_offset = nullptr);

}  // namespace raekit::motion
