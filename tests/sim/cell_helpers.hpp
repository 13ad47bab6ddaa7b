#pragma once
// Helpers of the sim tests: hand-built trials and a small numeric IK on the MuJoCo model.
#include <Eigen/Dense>

#include <cmath>
#include <numbers>

#include "raekit/orders/trial.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::sim::simtest {

/// A trial like ARIAC 2019 final_01: six bins with 2x2 grids of gaskets, gears and piston rods,
/// one order of two shipments, no belt.
inline orders::Trial final01_trial() {
  orders::Trial t;
  t.file = "final01_by_hand";
  t.time_limit = 500;
  const double q = -std::numbers::pi / 4;
  auto grid = [&](int bin, const char* type, Eigen::Vector3d s, Eigen::Vector3d e, double yaw) {
    orders::BinGrid g;
    g.bin = bin;
    g.type = type;
    g.xyz_start = s;
    g.xyz_end = e;
    g.rpy = {0, 0, yaw};
    g.num_x = g.num_y = 2;
    t.bins.push_back(g);
  };
  grid(1, "gasket_part", {0.1, 0.1, 0}, {0.5, 0.5, 0}, q);
  grid(2, "gear_part", {0.2, 0.2, 0}, {0.3, 0.3, 0}, q);
  grid(3, "piston_rod_part", {0.1, 0.1, 0}, {0.5, 0.4, 0}, 0);
  grid(6, "gasket_part", {0.1, 0.1, 0}, {0.5, 0.5, 0}, q);
  grid(5, "gear_part", {0.2, 0.2, 0}, {0.3, 0.3, 0}, q);
  grid(4, "piston_rod_part", {0.1, 0.1, 0}, {0.5, 0.4, 0}, 0);
  orders::Order o;
  o.id = "order_0";
  o.shipment_count = 2;
  o.destinations = {"any", "any"};
  for (auto [n, type] : {std::pair{"part_0", "gasket_part"}, {"part_1", "gear_part"},
                         {"part_2", "piston_rod_part"}}) {
    orders::Product p;
    p.name = n;
    p.type = type;
    o.products.push_back(p);
  }
  t.orders.push_back(o);
  t.belt_cycles = 0;
  return t;
}

/// final01_trial() and its cell (seed 1), the fixture most sim tests start from.
struct Final01Cell {
  orders::Trial trial = final01_trial();
  Cell cell = build_cell(trial, 1);
  /// World options without sensors (tests that do not read them run faster).
  static WorldOptions quiet() {
    WorldOptions o;
    o.sensors = false;
    return o;
  }
};

/// Quintic (rest-to-rest) joint-space interpolation from a to b over T, at time t.
inline void quintic(const ArmVector& a, const ArmVector& b, double T, double t, ArmVector& q,
                    ArmVector& qd, ArmVector& qdd) {
  const double s = std::clamp(t / T, 0.0, 1.0);
  const double p = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
  const double v = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T;
  const double ac = (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
  for (int j = 0; j < 7; ++j) {
    const double d = b[j] - a[j];
    q[j] = a[j] + d * p;
    qd[j] = t < T ? d * v : 0.0;
    qdd[j] = t < T ? d * ac : 0.0;
  }
}

/// Drive `arm` from its current reference `from` to `to` in T seconds, then hold for `hold` s.
inline void move_arm(World& w, int arm, const ArmVector& from, const ArmVector& to, double T,
                     double hold = 0.3) {
  const double t0 = w.time();
  ArmVector q, qd, qdd;
  while (w.time() - t0 < T + hold) {
    quintic(from, to, T, w.time() - t0, q, qd, qdd);
    w.set_arm_reference(arm, q, qd, qdd);
    w.step();
  }
}

/// Damped least-squares IK: the arm's tcp site at `pos` with its z axis along `axis` (rail
/// fixed). Returns the position error reached (m).
inline double solve_ik(const mjModel* m, int arm, const Eigen::Vector3d& pos,
                       const Eigen::Vector3d& axis, ArmVector& q) {
  DataPtr d = make_data(m);
  const std::string n = layout::arm_name(arm);
  std::array<int, 7> qadr{}, dadr{};
  for (int j = 0; j < 7; ++j) {
    const int jid = id_of(m, mjOBJ_JOINT, n + "_" + layout::kJointSuffix[j]);
    qadr[j] = m->jnt_qposadr[jid];
    dadr[j] = m->jnt_dofadr[jid];
  }
  const int site = id_of(m, mjOBJ_SITE, n + "_tcp");
  std::vector<mjtNum> jp(3 * m->nv), jr(3 * m->nv);
  const Eigen::Vector3d target_axis = axis.normalized();
  double err = 1e9;
  for (int it = 0; it < 500; ++it) {
    for (int j = 0; j < 7; ++j) d->qpos[qadr[j]] = q[j];
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                            d->site_xpos[3 * site + 2]);
    const mjtNum* R = d->site_xmat + 9 * site;
    const Eigen::Vector3d z(R[2], R[5], R[8]);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = pos - p;
    e.tail<3>() = z.cross(target_axis);
    err = e.head<3>().norm();
    if (err < 1e-5 && e.tail<3>().norm() < 1e-5) break;
    mj_jacSite(m, d.get(), jp.data(), jr.data(), site);
    Eigen::Matrix<double, 6, 6> J;  // arm joints without the rail
    for (int r = 0; r < 3; ++r)
      for (int j = 1; j < 7; ++j) {
        J(r, j - 1) = jp[r * m->nv + dadr[j]];
        J(r + 3, j - 1) = jr[r * m->nv + dadr[j]];
      }
    const Eigen::Matrix<double, 6, 6> A =
        J * J.transpose() + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 6, 1> dq = J.transpose() * A.ldlt().solve(e);
    const double scale = std::min(1.0, 0.3 / dq.cwiseAbs().maxCoeff());
    for (int j = 1; j < 7; ++j) q[j] += scale * dq[j - 1];
  }
  return err;
}

}  // namespace raekit::sim::simtest
