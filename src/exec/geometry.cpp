#include "raekit/exec/geometry.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

namespace raekit::exec {

namespace L = sim::layout;

namespace {

const std::array<const char*, 9> kBodySuffix = {"base",  "link1", "link2",  "link3", "link4",
                                                "link5", "link6", "flange", "cup"};

std::string geom_label(const mjModel* m, int g) {
  const char* gn = mj_id2name(m, mjOBJ_GEOM, g);
  const char* bn = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return fmt::format("{}/{}", bn ? bn : "?", gn ? gn : fmt::format("geom#{}", g));
}

}  // namespace

ArmGeoms::ArmGeoms(const mjModel* m)
    : m_(m), kin_{motion::ArmKinematics(0), motion::ArmKinematics(1)} {
  for (int arm = 0; arm < 2; ++arm) {
    Arm& A = arms_[arm];
    const std::string n = L::arm_name(arm);
    for (int k = 0; k < static_cast<int>(kBodySuffix.size()); ++k) {
      const int b = sim::id_of(m, mjOBJ_BODY, n + "_" + kBodySuffix[k]);
      A.bodies.push_back(b);
      if (k == 8) A.cup = b;
      const int pose_index = std::min(k, 7);  // the cup's frame is the flange's
      Eigen::Isometry3d body_in_pose = Eigen::Isometry3d::Identity();
      if (k == 8) {
        body_in_pose.translation() =
            Eigen::Vector3d(m->body_pos[3 * b], m->body_pos[3 * b + 1], m->body_pos[3 * b + 2]);
        const mjtNum* bq = m->body_quat + 4 * b;
        body_in_pose.linear() = Eigen::Quaterniond(bq[0], bq[1], bq[2], bq[3]).toRotationMatrix();
      }
      for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
        if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual
        const mjtNum* gp = m->geom_pos + 3 * g;
        const mjtNum* gq = m->geom_quat + 4 * g;
        Eigen::Isometry3d G = Eigen::Isometry3d::Identity();
        G.translation() = Eigen::Vector3d(gp[0], gp[1], gp[2]);
        G.linear() = Eigen::Quaterniond(gq[0], gq[1], gq[2], gq[3]).toRotationMatrix();
        G = body_in_pose * G;
        const mjtNum* s = m->geom_size + 3 * g;
        Capsule c;
        c.body = pose_index;
        c.cup = k == 8;
        if (m->geom_type[g] == mjGEOM_CAPSULE || m->geom_type[g] == mjGEOM_CYLINDER) {
          c.a = G * Eigen::Vector3d(0, 0, -s[1]);
          c.b = G * Eigen::Vector3d(0, 0, s[1]);
          c.radius = s[0];  // a capsule contains the cylinder of the same radius
        } else {
          c.a = c.b = G.translation();
          c.radius = m->geom_rbound[g];
        }
        A.capsules.push_back(c);
      }
    }
  }
}

int ArmGeoms::arm_of_body(int body) const {
  for (int arm = 0; arm < 2; ++arm)
    if (std::find(arms_[arm].bodies.begin(), arms_[arm].bodies.end(), body) !=
        arms_[arm].bodies.end())
      return arm;
  return -1;
}

ArmContacts ArmGeoms::contacts(const mjData* d, int arm) const {
  ArmContacts out;
  const Arm& A = arms_.at(arm);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    const bool in1 = arm_of_body(b1) == arm, in2 = arm_of_body(b2) == arm;
    if (in1 == in2) continue;  // not this arm, or within the arm
    const int mine = in1 ? b1 : b2;
    const int other_geom = in1 ? c.geom2 : c.geom1;
    const int my_geom = in1 ? c.geom1 : c.geom2;
    if (mine == A.cup) {
      ++out.cup;
    } else {
      if (out.links == 0)
        out.link_other =
            fmt::format("{} touches {}", geom_label(m_, my_geom), geom_label(m_, other_geom));
      ++out.links;
    }
  }
  return out;
}

std::vector<std::array<Eigen::Vector3d, 2>> ArmGeoms::segments(int arm,
                                                               const motion::ArmConfig& q) const {
  const auto poses = kin_[arm].body_poses(q);
  std::vector<std::array<Eigen::Vector3d, 2>> out;
  out.reserve(arms_[arm].capsules.size());
  for (const auto& c : arms_[arm].capsules)
    out.push_back({poses[c.body] * c.a, poses[c.body] * c.b});
  return out;
}

double ArmGeoms::clearance(const motion::ArmConfig& q0, const motion::ArmConfig& q1,
                           const std::array<HeldSphere, 2>& held, bool cups) const {
  auto s0 = segments(0, q0), s1 = segments(1, q1);
  std::vector<double> r0, r1;
  r0.reserve(s0.size() + 1);
  r1.reserve(s1.size() + 1);
  for (const auto& c : arms_[0].capsules) r0.push_back(c.radius);
  for (const auto& c : arms_[1].capsules) r1.push_back(c.radius);
  // A held part: a sphere (a capsule of zero length) on the TCP's z axis.
  auto add_held = [&](int arm, const motion::ArmConfig& q, auto& segs, auto& radii) {
    if (held[arm].radius <= 0) return;
    const Eigen::Vector3d c = kin_[arm].tcp_pose(q) * Eigen::Vector3d(0, 0, held[arm].offset);
    segs.push_back({c, c});
    radii.push_back(held[arm].radius);
  };
  add_held(0, q0, s0, r0);
  add_held(1, q1, s1, r1);
  double best = std::numeric_limits<double>::infinity();
  const auto is_cup = [&](int arm, std::size_t i) {
    const auto& caps = arms_[arm].capsules;
    return i < caps.size() && caps[i].cup;
  };
  for (std::size_t i = 0; i < s0.size(); ++i)
    for (std::size_t j = 0; j < s1.size(); ++j) {
      if (!cups && (is_cup(0, i) || is_cup(1, j))) continue;
      const double dd =
          segment_distance(s0[i][0], s0[i][1], s1[j][0], s1[j][1]) - r0[i] - r1[j];
      best = std::min(best, dd);
    }
  return best;
}

double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // Ericson, Real-Time Collision Detection, 5.1.9 (closest points of two segments).
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double eps = 1e-12;
  double s = 0, t = 0;
  if (a <= eps && e <= eps) return r.norm();
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > eps ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + d1 * s) - (q0 + d2 * t)).norm();
}

}  // namespace raekit::exec
