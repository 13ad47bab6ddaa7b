#include "raekit/sim/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "raekit/sim/layout.hpp"

namespace raekit::sim {

namespace L = layout;

Footprint footprint(const std::string& type) {
  if (type == "gear_part") return {L::kGearRadius, 0, 0};
  if (type == "disk_part") return {L::kDiskRadius, 0, 0};
  if (type == "pulley_part") return {L::kPulleyRadius, 0, 0};
  if (type == "piston_rod_part") return {0, L::kPistonRodX / 2, L::kPistonRodY / 2};
  if (type == "gasket_part") return {0, L::kGasketX / 2, L::kGasketY / 2};
  throw std::invalid_argument("no footprint for part type '" + type + "'");
}

Eigen::Vector2d half_extents(const Footprint& f, double yaw) {
  if (f.disc()) return {f.radius, f.radius};
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return {c * f.hx + s * f.hy, s * f.hx + c * f.hy};
}

namespace {

/// The unit axes of a box turned by yaw.
struct Axes {
  Eigen::Vector2d u, v;
};
Axes axes(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {{c, s}, {-s, c}};
}

/// Half length of the box's projection on unit axis `n`.
double project(const Footprint& f, const Axes& a, const Eigen::Vector2d& n) {
  return f.hx * std::abs(a.u.dot(n)) + f.hy * std::abs(a.v.dot(n));
}

bool disc_box(const Placed& disc, const Placed& box, double gap) {
  const Axes a = axes(box.yaw);
  const Eigen::Vector2d d(disc.x - box.x, disc.y - box.y);
  // The disc centre in the box frame, clamped to the box: the box's nearest point.
  const double lu = std::clamp(d.dot(a.u), -box.f.hx, box.f.hx);
  const double lv = std::clamp(d.dot(a.v), -box.f.hy, box.f.hy);
  const Eigen::Vector2d nearest = lu * a.u + lv * a.v;
  return (d - nearest).norm() < disc.f.radius + gap;
}

}  // namespace

bool overlap(const Placed& a, const Placed& b, double gap) {
  const Eigen::Vector2d d(b.x - a.x, b.y - a.y);
  if (a.f.disc() && b.f.disc()) return d.norm() < a.f.radius + b.f.radius + gap;
  if (a.f.disc()) return disc_box(a, b, gap);
  if (b.f.disc()) return disc_box(b, a, gap);
  const Axes aa = axes(a.yaw), ab = axes(b.yaw);
  for (const Eigen::Vector2d& n : {aa.u, aa.v, ab.u, ab.v})
    if (std::abs(d.dot(n)) >= project(a.f, aa, n) + project(b.f, ab, n) + gap) return false;
  return true;
}

double clearance(const Placed& disc, const Placed& other) {
  const Eigen::Vector2d d(disc.x - other.x, disc.y - other.y);
  if (other.f.disc()) return d.norm() - disc.f.radius - other.f.radius;
  // The disc's centre in the box frame, folded into its first quadrant: q < 0 inside on an axis.
  const Axes a = axes(other.yaw);
  const Eigen::Vector2d q(std::abs(d.dot(a.u)) - other.f.hx, std::abs(d.dot(a.v)) - other.f.hy);
  const double outside = q.cwiseMax(0.0).norm();
  const double inside_depth = std::min(std::max(q.x(), q.y()), 0.0);
  return outside + inside_depth - disc.f.radius;
}

bool inside(const Placed& p, double x0, double x1, double y0, double y1, double margin) {
  const Eigen::Vector2d h = half_extents(p.f, p.yaw);
  return p.x - h.x() >= x0 + margin && p.x + h.x() <= x1 - margin && p.y - h.y() >= y0 + margin &&
         p.y + h.y() <= y1 - margin;
}

}  // namespace raekit::sim
