#pragma once
/// Read-only geometric helpers of the execution platform, computed from the mjModel/mjData
/// without touching them: which geoms the suction cup and the arm links touch (from mjData
/// contacts), and the clearance between the two arms (capsules of the arm geoms posed by forward
/// kinematics, independent of the physics: MuJoCo does not collide the arms with each other).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "raekit/motion/kinematics.hpp"

namespace raekit::exec {

/// What the geoms of one arm touch at one instant.
struct ArmContacts {
  int cup = 0;             ///< contacts between the cup and anything outside the arm
  int links = 0;           ///< contacts between another arm body (link, carriage) and the outside
  std::string link_other;  ///< "armN_linkK/geom" touching what (first link contact), for reasons
};

/// A part held under an arm's cup, as a sphere on the TCP's z axis (radius 0: none).
struct HeldSphere {
  double offset = 0;  ///< m from the TCP along its z (into the part) to the sphere's centre
  double radius = 0;
};

/// Geoms of the two arms of a model, by arm body; build once per model.
class ArmGeoms {
 public:
  /// Throws std::out_of_range (via sim::id_of) when the model lacks an arm body.
  explicit ArmGeoms(const mjModel* m);
  /// The contacts of arm `arm` (0, 1) in `d` (contacts closer than their margin count).
  [[nodiscard]] ArmContacts contacts(const mjData* d, int arm) const;
  /// Smallest distance (m) between the arm geoms (capsule hulls) of arm 0 at q0 and arm 1 at q1,
  /// each with its held part when `held` gives one; negative when they overlap. Cylinders count
  /// as capsules, other geoms as bounding spheres. The held parts count because two arms that
  /// pick side by side in the middle bins keep their links apart while the parts under their
  /// cups touch (the planner then finds its start in collision: armN_held x armM_held).
  /// `cups` false leaves the suction cups out (a hand-over: two cups on the two faces of one
  /// part, a part's thickness apart).
  [[nodiscard]] double clearance(const motion::ArmConfig& q0, const motion::ArmConfig& q1,
                                 const std::array<HeldSphere, 2>& held = {},
                                 bool cups = true) const;

 private:
  struct Capsule {
    int body = 0;          ///< index in ArmKinematics::body_poses (the cup rides on the flange)
    Eigen::Vector3d a, b;  ///< segment ends in the body frame
    double radius = 0;
    bool cup = false;  ///< a geom of the suction cup
  };
  struct Arm {
    std::vector<int> bodies;  ///< mj body ids of the arm
    int cup = -1;
    std::vector<Capsule> capsules;
  };
  [[nodiscard]] std::vector<std::array<Eigen::Vector3d, 2>> segments(
      int arm, const motion::ArmConfig& q) const;
  [[nodiscard]] int arm_of_body(int body) const;
  const mjModel* m_;
  std::array<Arm, 2> arms_;
  std::array<motion::ArmKinematics, 2> kin_;
};

/// Distance between the segments [p0, p1] and [q0, q1].
[[nodiscard]] double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                      const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

}  // namespace raekit::exec
