#include "raekit/motion/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "raekit/common/pose.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::motion {
namespace L = sim::layout;
namespace {

constexpr double kPi = std::numbers::pi;

/// Standard DH link transform Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dh(double theta, int k) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(L::kDhAlpha[k]), sa = std::sin(L::kDhAlpha[k]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0, sa, ca;
  T.translation() << L::kDhA[k] * ct, L::kDhA[k] * st, L::kDhD[k];
  return T;
}

Eigen::Isometry3d rot_z(double theta) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
}

}  // namespace

const char* to_string(IkStatus s) {
  switch (s) {
    case IkStatus::Ok: return "ok";
    case IkStatus::Unreachable: return "unreachable";
    case IkStatus::OutOfLimits: return "out of joint limits";
  }
  return "?";
}

JointLimits JointLimits::defaults() {
  JointLimits l;
  const double tp = 2 * kPi;
  l.lower << -L::kRailTravel, -tp, -tp, -kPi, -tp, -tp, -tp;
  l.upper << L::kRailTravel, tp, tp, kPi, tp, tp, tp;
  return l;
}

bool JointLimits::contains(const ArmConfig& q, double tol) const {
  return ((q.array() >= lower.array() - tol) && (q.array() <= upper.array() + tol)).all();
}

void JointLimits::validate() const {
  for (int i = 0; i < kDof; ++i) {
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i])
      throw std::invalid_argument(
          fmt::format("JointLimits: joint {} has bad range [{}, {}]", i, lower[i], upper[i]));
  }
}

void IkOptions::validate() const {
  if (!(comfort_min >= 0 && comfort_max > comfort_min))
    throw std::invalid_argument("IkOptions: need 0 <= comfort_min < comfort_max");
  if (!(rail_step > 0) || rail_candidates < 0)
    throw std::invalid_argument("IkOptions: rail_step must be > 0 and rail_candidates >= 0");
  if (!(tolerance > 0)) throw std::invalid_argument("IkOptions: tolerance must be > 0");
  if (rail_weight < 0 || band_penalty < 0)
    throw std::invalid_argument("IkOptions: weights must be >= 0");
}

ArmKinematics::ArmKinematics(int arm, JointLimits limits) : arm_(arm), limits_(std::move(limits)) {
  if (arm < 0 || arm >= L::kNumArms)
    throw std::invalid_argument(fmt::format("ArmKinematics: no arm {} (0 or 1)", arm));
  limits_.validate();
}

std::string ArmKinematics::name() const { return L::arm_name(arm_); }

Eigen::Vector3d ArmKinematics::base_position(double rail) const {
  return {L::kArmBaseX, L::kArmBaseY[arm_] + rail, L::kArmBaseZ};
}

std::array<Eigen::Isometry3d, ArmKinematics::kNumBodies> ArmKinematics::body_poses(
    const ArmConfig& q) const {
  std::array<Eigen::Isometry3d, kNumBodies> out;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = base_position(q[0]);
  out[0] = T;
  for (int k = 0; k < 6; ++k) {
    out[k + 1] = T * rot_z(q[k + 1]);  // body link(k+1): frame k rotated by its hinge
    T = T * dh(q[k + 1], k);
  }
  out[7] = T;
  return out;
}

Eigen::Isometry3d ArmKinematics::flange_pose(const ArmConfig& q) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = base_position(q[0]);
  for (int k = 0; k < 6; ++k) T = T * dh(q[k + 1], k);
  return T;
}

Eigen::Isometry3d ArmKinematics::tcp_pose(const ArmConfig& q) const {
  return flange_pose(q) * Eigen::Translation3d(0, 0, L::kCupLength);
}

Eigen::Isometry3d ArmKinematics::flange_from_tcp(const Eigen::Isometry3d& tcp) {
  return tcp * Eigen::Translation3d(0, 0, -L::kCupLength);
}

// Derivation for this DH convention (alpha = [pi/2, 0, 0, pi/2, -pi/2, 0], a = [0, a2, a3, 0,
// 0, 0], d = [d1, 0, 0, d4, d5, d6]):
//  * Joints 2..4 rotate about parallel axes (z1 = z2 = z3), so the wrist centre p05 (frame 5
//    origin = p06 - d6 z6) has the constant component d4 along z1 = (sin q1, -cos q1, 0):
//    p05x sin q1 - p05y cos q1 = d4  ->  q1 = atan2(p05y, p05x) + {asin(d4/r), pi - asin(d4/r)}.
//  * z6 . z1 = cos q5 and p06 . z1 = d4 + d6 cos q5  ->  q5 = +-acos((p06x s1 - p06y c1 - d4)/d6).
//  * Row z1 of R16 = R01^T R06 is (s5 c6, -s5 s6, c5)  ->  q6 = atan2(-R16(2,1)/s5, R16(2,0)/s5).
//  * T14 = A1^-1 T06 A6^-1 A5^-1 = Rz(q2) Tx(a2) Rz(q3) Tx(a3) Rz(q4) Tz(d4) Rx(pi/2): a planar
//    2R chain to (x, y) = p14.xy, then q4 = atan2(R14(1,0), R14(0,0)) - q2 - q3.
std::vector<UrJoints> ArmKinematics::analytic_ik(const Eigen::Isometry3d& T06, double q6_hint) {
  std::vector<UrJoints> out;
  constexpr double eps = 1e-12;
  const Eigen::Vector3d p06 = T06.translation();
  const Eigen::Matrix3d R06 = T06.linear();
  const Eigen::Vector3d p05 = p06 - L::kD6 * R06.col(2);
  const double r = std::hypot(p05.x(), p05.y());
  if (r < L::kD4 - eps) return out;  // the wrist centre is inside the shoulder's offset cylinder
  const double psi = std::atan2(p05.y(), p05.x());
  const double s = std::asin(std::clamp(L::kD4 / r, -1.0, 1.0));
  for (double q1 : {psi + s, psi + kPi - s}) {
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    const double c5 = (p06.x() * s1 - p06.y() * c1 - L::kD4) / L::kD6;
    if (std::abs(c5) > 1 + 1e-9) continue;
    const double q5a = std::acos(std::clamp(c5, -1.0, 1.0));
    const Eigen::Matrix3d R16 = dh(q1, 0).linear().transpose() * R06;
    for (double q5 : {q5a, -q5a}) {
      const double s5 = std::sin(q5);
      const double q6 = std::abs(s5) < 1e-10
                            ? q6_hint
                            : std::atan2(-R16(2, 1) / s5, R16(2, 0) / s5);
      const Eigen::Isometry3d T14 =
          dh(q1, 0).inverse() * T06 * dh(q6, 5).inverse() * dh(q5, 4).inverse();
      const double x = T14.translation().x(), y = T14.translation().y();
      const double c3 =
          (x * x + y * y - L::kA2 * L::kA2 - L::kA3 * L::kA3) / (2 * L::kA2 * L::kA3);
      if (std::abs(c3) > 1 + 1e-9) continue;
      const double q3a = std::acos(std::clamp(c3, -1.0, 1.0));
      for (double q3 : {q3a, -q3a}) {
        const double q2 =
            std::atan2(y, x) - std::atan2(L::kA3 * std::sin(q3), L::kA2 + L::kA3 * std::cos(q3));
        const double phi = std::atan2(T14.linear()(1, 0), T14.linear()(0, 0));
        const double q4 = phi - q2 - q3;
        UrJoints j;
        j << q1, q2, q3, q4, q5, q6;
        for (int i = 0; i < 6; ++i) j[i] = wrap_angle(j[i]);
        out.push_back(j);
        if (q3a == 0) break;  // a double root: one elbow solution
      }
      if (q5a == 0) break;
    }
  }
  return out;
}

IkResult ArmKinematics::solve_ik(const Eigen::Isometry3d& tcp, const ArmConfig& seed,
                                 const IkOptions& opt) const {
  opt.validate();
  IkResult res;
  const double rail_lo = limits_.lower[0], rail_hi = limits_.upper[0];
  const double seed_rail = std::clamp(seed[0], rail_lo, rail_hi);
  std::vector<double> rails{seed_rail};
  if (!opt.fix_rail) {
    const double centre = tcp.translation().y() - L::kArmBaseY[arm_];
    for (int k = 0; k <= opt.rail_candidates; ++k) {
      for (int sgn : {1, -1}) {
        const double r = std::clamp(centre + sgn * k * opt.rail_step, rail_lo, rail_hi);
        if (std::none_of(rails.begin(), rails.end(), [&](double o) { return std::abs(o - r) < 1e-9; }))
          rails.push_back(r);
        if (k == 0) break;
      }
    }
  }
  const Eigen::Isometry3d flange_world = flange_from_tcp(tcp);
  bool any_analytic = false;
  std::vector<std::pair<double, ArmConfig>> found;
  for (double rail : rails) {
    Eigen::Isometry3d T06 = flange_world;
    T06.translation() -= base_position(rail);
    const auto sols = analytic_ik(T06, seed[6]);
    if (!sols.empty()) any_analytic = true;
    const Eigen::Vector3d wrist = T06.translation() - L::kD6 * T06.linear().col(2);
    const double reach = std::hypot(wrist.x(), wrist.y());
    const bool in_band = reach >= opt.comfort_min && reach <= opt.comfort_max;
    for (const auto& s : sols) {
      ArmConfig q;
      q[0] = rail;
      bool ok = true;
      for (int i = 0; i < 6 && ok; ++i) {
        // The 2-pi equivalent of the angle nearest the seed, within limits.
        const double lo = limits_.lower[i + 1], hi = limits_.upper[i + 1];
        const double ref = seed[i + 1];
        double best = 0, best_d = INFINITY;
        const double k0 = std::round((ref - s[i]) / (2 * kPi));
        for (double k = k0 - 2; k <= k0 + 2; k += 1) {
          const double a = s[i] + 2 * kPi * k;
          if (a < lo - 1e-12 || a > hi + 1e-12) continue;
          if (std::abs(a - ref) < best_d) best_d = std::abs(a - ref), best = std::clamp(a, lo, hi);
        }
        if (!std::isfinite(best_d)) ok = false;
        q[i + 1] = best;
      }
      if (!ok) continue;
      if (pose_error(tcp_pose(q), tcp) > opt.tolerance) continue;  // never return a wrong pose
      double cost = (q.tail<6>() - seed.tail<6>()).norm() + opt.rail_weight * std::abs(rail - seed[0]);
      if (!in_band && std::abs(rail - seed_rail) > 1e-9) cost += opt.band_penalty;
      if (opt.prefer_elbow_up) {
        const auto b = body_poses(q);
        if (b[3].translation().z() < b[4].translation().z()) cost += opt.band_penalty;
        // ... with the shoulder turned as the seed's: an elbow up reached by turning the shoulder
        // half round left the arm reaching back past its own carriage for the next place.
        if (std::abs(std::remainder(q[1] - seed[1], 2 * kPi)) > kPi / 2) cost += opt.band_penalty;
      }
      found.emplace_back(cost, q);
    }
  }
  if (found.empty()) {
    res.status = any_analytic ? IkStatus::OutOfLimits : IkStatus::Unreachable;
    return res;
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  res.status = IkStatus::Ok;
  res.q = found.front().second;
  for (auto& f : found) res.solutions.push_back(f.second);
  return res;
}

ArmConfig ArmKinematics::home() const {
  // Cup down 0.35 m toward the bins (-x) from the base, 1.3 m high, elbow up, wrist up: the IK
  // solution nearest the UR "tool down" posture.
  ArmConfig guess;
  guess << 0, 0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0;
  IkOptions o;
  o.fix_rail = true;
  const auto r = solve_ik(top_down_tcp_pose(base_position(0) + Eigen::Vector3d(-0.35, 0, 0.4)),
                          guess, o);
  return r.ok() ? r.q : guess;
}

Eigen::Isometry3d top_down_tcp_pose(const Eigen::Vector3d& point, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double c = std::cos(yaw), s = std::sin(yaw);
  T.linear() << c, s, 0, s, -c, 0, 0, 0, -1;
  T.translation() = point;
  return T;
}

double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double dp = (a.translation() - b.translation()).norm();
  const double ang = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return std::max(dp, std::abs(ang));
}

}  // namespace raekit::motion
