#include "raekit/motion/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "raekit/sim/layout.hpp"

namespace raekit::motion {

TrajectoryLimits TrajectoryLimits::defaults() {
  TrajectoryLimits l;
  l.vmax << sim::layout::kRailSpeed, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0;
  l.amax << 1.5, 3.0, 3.0, 3.0, 6.0, 6.0, 6.0;
  return l;
}

TrajectoryLimits TrajectoryLimits::scaled(double f) const {
  if (!(f > 0)) throw std::invalid_argument("TrajectoryLimits::scaled: factor must be > 0");
  TrajectoryLimits l = *this;
  l.vmax *= f;
  l.amax *= f * f;
  return l;
}

void TrajectoryLimits::validate() const {
  for (int i = 0; i < kDof; ++i)
    if (!(vmax[i] > 0) || !(amax[i] > 0) || !std::isfinite(vmax[i]) || !std::isfinite(amax[i]))
      throw std::invalid_argument(fmt::format("TrajectoryLimits: joint {} needs finite limits > 0", i));
}

Trajectory::Piece Trajectory::make_piece(const std::vector<ArmConfig>& wp, int first, int last,
                                         const TrajectoryLimits& lim) {
  Piece p;
  p.first = first;
  p.cum.push_back(0);
  double v = INFINITY, a = INFINITY;
  for (int k = first; k < last; ++k) {
    const ArmConfig d = wp[k + 1] - wp[k];
    const double len = d.norm();
    p.cum.push_back(p.cum.back() + len);
    if (len < 1e-12) continue;
    for (int i = 0; i < kDof; ++i) {
      const double u = std::abs(d[i]) / len;
      if (u > 1e-12) {
        v = std::min(v, lim.vmax[i] / u);
        a = std::min(a, lim.amax[i] / u);
      }
    }
  }
  p.length = p.cum.back();
  if (p.length < 1e-12) return p;  // a stop: zero duration
  p.a = a;
  if (p.length <= v * v / a) {  // triangular
    p.v = std::sqrt(p.length * a);
    p.ta = p.v / a;
    p.tc = 0;
  } else {
    p.v = v;
    p.ta = v / a;
    p.tc = (p.length - v * v / a) / v;
  }
  p.duration = 2 * p.ta + p.tc;
  return p;
}

void Trajectory::profile(const Piece& p, double tau, double& s, double& sd, double& sdd) {
  if (p.duration <= 0) {
    s = sd = sdd = 0;
    return;
  }
  tau = std::clamp(tau, 0.0, p.duration);
  if (tau < p.ta) {
    s = 0.5 * p.a * tau * tau, sd = p.a * tau, sdd = p.a;
  } else if (tau <= p.ta + p.tc) {
    s = 0.5 * p.a * p.ta * p.ta + p.v * (tau - p.ta), sd = p.v, sdd = 0;
  } else {
    const double r = p.duration - tau;
    s = p.length - 0.5 * p.a * r * r, sd = p.a * r, sdd = -p.a;
  }
  s = std::clamp(s, 0.0, p.length);
}

double Trajectory::time_at(const Piece& p, double s) {
  if (p.duration <= 0) return 0;
  const double s_acc = 0.5 * p.a * p.ta * p.ta;
  if (s <= s_acc) return std::sqrt(2 * std::max(s, 0.0) / p.a);
  if (s <= p.length - s_acc) return p.ta + (s - s_acc) / p.v;
  return p.duration - std::sqrt(2 * std::max(p.length - s, 0.0) / p.a);
}

Trajectory Trajectory::stop_at_waypoints(const std::vector<ArmConfig>& path,
                                         const TrajectoryLimits& lim) {
  lim.validate();
  if (path.empty()) throw std::invalid_argument("Trajectory: empty path");
  Trajectory t;
  t.waypoints_ = path;
  t.times_.push_back(0);
  double t0 = 0;
  for (int k = 0; k + 1 < static_cast<int>(path.size()); ++k) {
    Piece p = make_piece(path, k, k + 1, lim);
    p.t0 = t0;
    t0 += p.duration;
    t.times_.push_back(t0);
    t.pieces_.push_back(std::move(p));
  }
  return t;
}

Trajectory Trajectory::along_path(const std::vector<ArmConfig>& path, const TrajectoryLimits& lim) {
  lim.validate();
  if (path.empty()) throw std::invalid_argument("Trajectory: empty path");
  Trajectory t;
  t.waypoints_ = path;
  if (path.size() == 1) {
    t.times_ = {0};
    return t;
  }
  Piece p = make_piece(path, 0, static_cast<int>(path.size()) - 1, lim);
  for (double s : p.cum) t.times_.push_back(time_at(p, s));
  t.pieces_.push_back(std::move(p));
  return t;
}

double Trajectory::duration() const {
  return pieces_.empty() ? 0.0 : pieces_.back().t0 + pieces_.back().duration;
}

TrajectorySample Trajectory::sample(double t) const {
  TrajectorySample out;
  if (waypoints_.empty()) return out;
  if (pieces_.empty()) {
    out.q = waypoints_.front();
    return out;
  }
  t = std::clamp(t, 0.0, duration());
  // The last piece starting at or before t.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double x, const Piece& p) { return x < p.t0; });
  const Piece& p = *(it == pieces_.begin() ? it : std::prev(it));
  double s, sd, sdd;
  profile(p, t - p.t0, s, sd, sdd);
  const int nseg = static_cast<int>(p.cum.size()) - 1;
  int k = static_cast<int>(std::upper_bound(p.cum.begin(), p.cum.end(), s) - p.cum.begin()) - 1;
  k = std::clamp(k, 0, nseg - 1);
  while (k < nseg - 1 && p.cum[k + 1] - p.cum[k] < 1e-12) ++k;  // skip zero-length segments
  const ArmConfig& a = waypoints_[p.first + k];
  const ArmConfig& b = waypoints_[p.first + k + 1];
  const double len = p.cum[k + 1] - p.cum[k];
  if (len < 1e-12) {
    out.q = b;
    return out;
  }
  const ArmConfig u = (b - a) / len;
  out.q = a + u * (s - p.cum[k]);
  out.qd = u * sd;
  out.qdd = u * sdd;
  return out;
}

void Trajectory::append(const Trajectory& next) {
  if (next.empty()) return;
  if (empty()) {
    *this = next;
    return;
  }
  if ((next.waypoints_.front() - waypoints_.back()).norm() > 1e-6)
    throw std::invalid_argument("Trajectory::append: the next trajectory starts elsewhere");
  const double t_end = duration();
  const int offset = static_cast<int>(waypoints_.size()) - 1;
  for (std::size_t i = 1; i < next.waypoints_.size(); ++i) {
    waypoints_.push_back(next.waypoints_[i]);
    times_.push_back(next.times_[i] + t_end);
  }
  for (Piece p : next.pieces_) {
    p.t0 += t_end;
    p.first += offset;
    pieces_.push_back(std::move(p));
  }
}

// ---------------------------------------------------------------------------------------------

const char* to_string(CartesianStatus s) {
  switch (s) {
    case CartesianStatus::Ok: return "ok";
    case CartesianStatus::Unreachable: return "unreachable";
    case CartesianStatus::JointJump: return "joint jump";
    case CartesianStatus::Collision: return "collision";
  }
  return "?";
}

void CartesianOptions::validate() const {
  if (!(step > 0)) throw std::invalid_argument("CartesianOptions: step must be > 0");
  if (!(max_joint_step > 0))
    throw std::invalid_argument("CartesianOptions: max_joint_step must be > 0");
}

Eigen::Isometry3d offset_world(const Eigen::Isometry3d& pose, const Eigen::Vector3d& offset) {
  Eigen::Isometry3d T = pose;
  T.translation() += offset;
  return T;
}

CartesianPath cartesian_line(const ArmKinematics& kin, const ArmConfig& start,
                             const Eigen::Isometry3d& goal, const CartesianOptions& opt,
                             const CollisionModel* cm, const WorldCollisionState& world) {
  opt.validate();
  CartesianPath out;
  const Eigen::Isometry3d from = kin.tcp_pose(start);
  const Eigen::Quaterniond q0(from.linear()), q1(goal.linear());
  const Eigen::Vector3d p0 = from.translation(), p1 = goal.translation();
  // Steps bounded by the TCP step and, for pure rotations, ~step/0.1 m rad.
  const double ang = q0.angularDistance(q1);
  const int n = std::max(1, static_cast<int>(std::ceil(std::max((p1 - p0).norm(), ang * 0.1) / opt.step)));
  IkOptions ik;
  ik.fix_rail = true;
  out.path.push_back(start);
  if (cm && cm->in_collision(kin.arm(), start, world)) {
    out.status = CartesianStatus::Collision;
    out.message = "start in collision";
    return out;
  }
  ArmConfig prev = start;
  for (int j = 1; j <= n; ++j) {
    const double f = static_cast<double>(j) / n;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q0.slerp(f, q1).toRotationMatrix();
    T.translation() = p0 + f * (p1 - p0);
    const auto r = kin.solve_ik(T, prev, ik);
    if (!r.ok()) {
      out.status = CartesianStatus::Unreachable;
      out.message = fmt::format("IK {} at {:.0f}% of the line", to_string(r.status), 100 * f);
      return out;
    }
    const double jump = (r.q - prev).cwiseAbs().maxCoeff();
    if (jump > opt.max_joint_step) {
      out.status = CartesianStatus::JointJump;
      out.message = fmt::format("joint jump of {:.3f} rad at {:.0f}% of the line", jump, 100 * f);
      return out;
    }
    if (cm && cm->in_collision(kin.arm(), r.q, world)) {
      out.status = CartesianStatus::Collision;
      out.message = fmt::format("collision at {:.0f}% of the line", 100 * f);
      return out;
    }
    out.path.push_back(r.q);
    out.fraction = f;
    prev = r.q;
  }
  out.status = CartesianStatus::Ok;
  return out;
}

}  // namespace raekit::motion
