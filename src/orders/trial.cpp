#include "raekit/orders/trial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raekit/common/error.hpp"

namespace raekit::orders {

bool is_part_type(const std::string& type) {
  const auto& t = part_types();
  return std::find(t.begin(), t.end(), type) != t.end();
}

std::optional<PartKind> split_part_type(const std::string& name) {
  if (is_part_type(name)) return PartKind{name, ""};
  for (const auto& c : part_colours()) {
    const std::string suffix = "_" + c;
    if (name.size() > suffix.size() && name.ends_with(suffix)) {
      std::string base = name.substr(0, name.size() - suffix.size());
      if (is_part_type(base)) return PartKind{std::move(base), c};
    }
  }
  return std::nullopt;
}

std::string ariac_type(const std::string& type, const std::string& colour) {
  return colour.empty() ? type : type + "_" + colour;
}

bool Product::flipped() const {
  auto near_pi = [](double a) {
    return std::abs(std::abs(wrap_angle(a)) - std::numbers::pi) < 0.1;
  };
  return near_pi(pose.rpy.x()) || near_pi(pose.rpy.y());
}

std::vector<Pose> BinGrid::poses() const {
  std::vector<Pose> out;
  if (num_x <= 0 || num_y <= 0) return out;
  out.reserve(static_cast<std::size_t>(num_x) * static_cast<std::size_t>(num_y));
  const Eigen::Vector3d d = xyz_end - xyz_start;
  const double sx = d.x() / std::max(1, num_x - 1), sy = d.y() / std::max(1, num_y - 1);
  for (int ix = 0; ix < num_x; ++ix)
    for (int iy = 0; iy < num_y; ++iy) {
      Pose p;
      // As ARIAC's gear.py: the grid is planar at the start's z (xyz_end's z is not used).
      p.xyz = {xyz_start.x() + ix * sx, xyz_start.y() + iy * sy, xyz_start.z()};
      p.rpy = rpy;
      out.push_back(p);
    }
  return out;
}

std::string check_setting(const std::string& key, double v) {
  if (!std::isfinite(v)) return fmt::format("raekit.{} must be a finite number", key);
  if (key == "faulty_fraction" || key == "grip_slip_prob") {
    if (v < 0.0 || v > 1.0)
      return fmt::format("raekit.{} = {} is a probability and must be in [0, 1]", key, v);
  } else if (key == "sensor_pos_noise" || key == "sensor_rot_noise" || key == "belt_jitter") {
    if (v < 0.0) return fmt::format("raekit.{} = {} must be >= 0", key, v);
    const double cap = key == "belt_jitter" ? 60.0 : 1.0;
    if (v > cap) return fmt::format("raekit.{} = {} is absurd (at most {})", key, v, cap);
  } else if (key == "belt_speed") {
    if (v <= 0.0) return fmt::format("raekit.belt_speed = {} must be > 0", v);
    if (v > 10.0) return fmt::format("raekit.belt_speed = {} m/s is absurd (at most 10)", v);
  } else {
    return fmt::format("unknown setting raekit.{}", key);
  }
  return "";
}

void ExperimentSettings::validate(const std::string& file, int line) const {
  const std::pair<const char*, double> fields[] = {
      {"faulty_fraction", faulty_fraction},   {"grip_slip_prob", grip_slip_prob},
      {"sensor_pos_noise", sensor_pos_noise}, {"sensor_rot_noise", sensor_rot_noise},
      {"belt_speed", belt_speed},             {"belt_jitter", belt_jitter}};
  for (const auto& [k, v] : fields)
    if (auto msg = check_setting(k, v); !msg.empty()) throw InputError(file, line, msg);
  for (char c : default_engine)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_'))
      throw InputError(file, line,
                       fmt::format("raekit.default_engine '{}' is not a plain name ([a-z0-9_-])",
                                   default_engine));
}

double belt_cycle_period(const Trial& t) {
  double last = 0.0;
  for (const auto& a : t.belt) last = std::max(last, a.time);
  return std::max(last, kMinBeltPeriod);
}

const Order* find_order(const Trial& t, const std::string& id) {
  for (const auto& o : t.orders)
    if (o.id == id) return &o;
  return nullptr;
}

}  // namespace raekit::orders
