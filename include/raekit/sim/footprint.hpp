#pragma once
/// Part footprints in the plane (what a part covers lying flat): for laying out bin grids and
/// tray targets that do not overlap. Sizes: sim/layout.hpp (the collision geometry the scene
/// builds, src/sim/scene.cpp): gear, disk and pulley are discs, piston rod and gasket boxes.
#include <Eigen/Core>
#include <string>

namespace raekit::sim {

struct Footprint {
  double radius = 0.0;        ///< > 0: a disc
  double hx = 0.0, hy = 0.0;  ///< else a box of half sizes hx (part x) by hy (part y)
  [[nodiscard]] bool disc() const { return radius > 0.0; }
};

/// The footprint of one of orders::part_types(); throws std::invalid_argument for another name.
[[nodiscard]] Footprint footprint(const std::string& type);

/// A footprint at (x, y) turned by `yaw` about z (a flipped part covers the same box).
struct Placed {
  Footprint f;
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// Half sizes of the axis-aligned box around `f` turned by `yaw`.
[[nodiscard]] Eigen::Vector2d half_extents(const Footprint& f, double yaw);

/// Whether a and b come closer than `gap` (separating-axis test; exact for discs and boxes).
[[nodiscard]] bool overlap(const Placed& a, const Placed& b, double gap);

/// The gap between disc `disc` and `other` (a disc or a box): the distance between their
/// footprints, negative by how deep they overlap (exact for a disc and a box; the signed
/// distance from the disc's centre to the box, less the radius). `disc` must be a disc.
[[nodiscard]] double clearance(const Placed& disc, const Placed& other);

/// Whether `p` lies inside [x0, x1] x [y0, y1] with at least `margin` to spare on each side.
[[nodiscard]] bool inside(const Placed& p, double x0, double x1, double y0, double y1,
                          double margin);

}  // namespace raekit::sim
