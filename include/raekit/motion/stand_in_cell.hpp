#pragma once
/// A stand-in cell MJCF built from the arm templates and layout.hpp, for the motion tests and the
/// benchmark until the full scene (scenes/cell.xml, sim's scene builder) is available. Geometry is
/// schematic but uses the layout's positions: floor, the arms' rail, six bins (floor + walls),
/// the belt, the two AGVs with their trays, and both arms.
#include <string>

namespace raekit::motion {

/// The arm body of arm i (0, 1) from scenes/arm.xml.in (@A@ -> armN, @Y@ -> its rail centre y).
/// Throws std::runtime_error if the template cannot be read.
[[nodiscard]] std::string arm_mjcf(int arm);
/// The actuators of arm i from scenes/arm_actuators.xml.in.
[[nodiscard]] std::string arm_actuators_mjcf(int arm);

/// Options of stand_in_cell_mjcf.
struct StandInCellOptions {
  bool with_arms = true;        ///< include both arms (and their actuators)
  bool with_cell = true;        ///< include bins, belt, AGVs, rail and floor
  double bin_wall_height = 0.1;  ///< bin walls above the bin floor (m)
  std::string extra_worldbody;  ///< extra MJCF appended inside <worldbody> (test obstacles)
  std::string extra_assets;     ///< extra MJCF inside <asset> (meshes for extra_worldbody)
};

/// A complete MJCF document (compile with sim::compile_mjcf). Static bodies: "rail", "bin1".."bin6",
/// "belt", "agv1", "agv2" (each welded to the world, i.e. without joints).
[[nodiscard]] std::string stand_in_cell_mjcf(const StandInCellOptions& options = {});

}  // namespace raekit::motion
