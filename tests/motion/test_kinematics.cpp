#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raekit/motion/kinematics.hpp"
#include "raekit/motion/stand_in_cell.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

using namespace raekit;
using namespace raekit::motion;
namespace L = raekit::sim::layout;

namespace {

ArmConfig random_config(std::mt19937& rng, const JointLimits& lim) {
  ArmConfig q;
  for (int i = 0; i < kDof; ++i)
    q[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
  return q;
}

Eigen::Isometry3d from_mujoco(const double* pos, const double* mat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << pos[0], pos[1], pos[2];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = mat[3 * r + c];
  return T;
}

}  // namespace

TEST(Kinematics, ForwardMatchesMujocoForBothArms) {
  StandInCellOptions o;
  o.with_cell = false;
  auto m = sim::compile_mjcf(stand_in_cell_mjcf(o), "arms.xml");
  auto d = sim::make_data(m.get());
  std::mt19937 rng(1);
  for (int arm = 0; arm < 2; ++arm) {
    ArmKinematics kin(arm);
    const std::string a = kin.name();
    std::array<int, 7> qadr{};
    for (int j = 0; j < 7; ++j)
      qadr[j] = m->jnt_qposadr[sim::id_of(m.get(), mjOBJ_JOINT, a + "_" + L::kJointSuffix[j])];
    const int flange = sim::id_of(m.get(), mjOBJ_BODY, a + "_flange");
    const int tcp = sim::id_of(m.get(), mjOBJ_SITE, a + "_tcp");
    std::array<int, 8> bodies{};
    bodies[0] = sim::id_of(m.get(), mjOBJ_BODY, a + "_base");
    for (int k = 1; k <= 6; ++k)
      bodies[k] = sim::id_of(m.get(), mjOBJ_BODY, a + "_link" + std::to_string(k));
    bodies[7] = flange;
    double worst = 0;
    for (int n = 0; n < 200; ++n) {
      const ArmConfig q = random_config(rng, kin.limits());
      for (int j = 0; j < 7; ++j) d->qpos[qadr[j]] = q[j];
      mj_kinematics(m.get(), d.get());
      const auto fl = from_mujoco(d->xpos + 3 * flange, d->xmat + 9 * flange);
      const auto tc = from_mujoco(d->site_xpos + 3 * tcp, d->site_xmat + 9 * tcp);
      worst = std::max({worst, pose_error(fl, kin.flange_pose(q)), pose_error(tc, kin.tcp_pose(q))});
      const auto bp = kin.body_poses(q);
      for (int k = 0; k < 8; ++k)
        worst = std::max(worst, pose_error(from_mujoco(d->xpos + 3 * bodies[k],
                                                       d->xmat + 9 * bodies[k]),
                                           bp[k]));
    }
    EXPECT_LT(worst, 1e-6) << a;
  }
}

TEST(Kinematics, AnalyticIkRoundTripsAndFindsTheOriginal) {
  std::mt19937 rng(2);
  for (int arm = 0; arm < 2; ++arm) {
    ArmKinematics kin(arm);
    int tested = 0, found_original = 0;
    for (int n = 0; n < 300; ++n) {
      ArmConfig q = random_config(rng, kin.limits());
      // Stay away from the wrist singularity (sin q5 = 0), where q6 is arbitrary.
      if (std::abs(std::sin(q[5])) < 0.05) continue;
      const auto target = kin.tcp_pose(q);
      IkOptions o;
      const auto res = kin.solve_ik(target, q, o);
      ASSERT_EQ(res.status, IkStatus::Ok) << "arm " << arm << " q " << q.transpose();
      for (const auto& s : res.solutions) EXPECT_LT(pose_error(kin.tcp_pose(s), target), 1e-6);
      EXPECT_GE(res.solutions.size(), 1u);
      ++tested;
      if ((res.q - q).norm() < 1e-6) ++found_original;
      else ADD_FAILURE() << "closest solution is not the seed: " << res.q.transpose() << " vs "
                         << q.transpose();
      // From an unrelated seed the best solution is still a valid one.
      const auto res2 = kin.solve_ik(target, kin.home());
      ASSERT_TRUE(res2.ok());
      EXPECT_LT(pose_error(kin.tcp_pose(res2.q), target), 1e-6);
      EXPECT_TRUE(kin.limits().contains(res2.q));
    }
    EXPECT_GT(tested, 200);
    EXPECT_EQ(found_original, tested);
  }
}

TEST(Kinematics, UpToEightDistinctSolutions) {
  ArmKinematics kin(0);
  std::mt19937 rng(3);
  int with_eight = 0;
  for (int n = 0; n < 100; ++n) {
    ArmConfig q = random_config(rng, kin.limits());
    q[0] = 0;
    Eigen::Isometry3d T06 = kin.flange_pose(q);
    T06.translation() -= kin.base_position(0);
    const auto sols = ArmKinematics::analytic_ik(T06, q[6]);
    EXPECT_GE(sols.size(), 1u);  // the configuration it came from
    EXPECT_LE(sols.size(), 8u);
    if (sols.size() == 8) ++with_eight;
    for (const auto& s : sols) {
      ArmConfig c;
      c << 0, s;
      EXPECT_LT(pose_error(kin.flange_pose(c), kin.flange_pose(q)), 1e-9);
    }
  }
  EXPECT_GT(with_eight, 10);
}

TEST(Kinematics, ReportsUnreachableTargets) {
  for (int arm = 0; arm < 2; ++arm) {
    ArmKinematics kin(arm);
    const Eigen::Vector3d base = kin.base_position(0);
    // 3 m away (beyond any rail position and the 1.3 m reach).
    auto far = kin.solve_ik(top_down_tcp_pose(base + Eigen::Vector3d(3, 0, 0)), kin.home());
    EXPECT_EQ(far.status, IkStatus::Unreachable);
    EXPECT_TRUE(far.solutions.empty());
    // Inside the base: the wrist centre within the shoulder offset d4 of the base axis.
    IkOptions fixed;
    fixed.fix_rail = true;
    auto inside = kin.solve_ik(top_down_tcp_pose(base + Eigen::Vector3d(0.02, 0, 0.05)),
                               kin.home(), fixed);
    EXPECT_EQ(inside.status, IkStatus::Unreachable);
  }
}

TEST(Kinematics, RailFollowsTheTargetAndPrefersTheCurrentPosition) {
  ArmKinematics kin(0);
  ArmConfig seed = kin.home();
  // A bin far along the rail: the rail must move.
  // The far edge of bin 6, 1.37 m from the base at rail 0 (beyond reach).
  const Eigen::Vector3d p(L::kBinX, L::kBinY[5] + 0.23, L::kBinFloorZ + 0.2);
  auto res = kin.solve_ik(top_down_tcp_pose(p, 0.3), seed);
  ASSERT_TRUE(res.ok());
  EXPECT_GT(res.q[0], 0.5);
  EXPECT_LT(pose_error(kin.tcp_pose(res.q), top_down_tcp_pose(p, 0.3)), 1e-6);
  // Seeded from there, a nearby target keeps the rail.
  auto res2 = kin.solve_ik(top_down_tcp_pose(p + Eigen::Vector3d(0.05, 0.05, 0), 0.3), res.q);
  ASSERT_TRUE(res2.ok());
  EXPECT_NEAR(res2.q[0], res.q[0], 1e-12);
  // With the rail fixed at 0, the far bin is out of reach.
  IkOptions fixed;
  fixed.fix_rail = true;
  EXPECT_FALSE(kin.solve_ik(top_down_tcp_pose(p), seed, fixed).ok());
}

TEST(Kinematics, TopDownPoseAndHome) {
  const auto T = top_down_tcp_pose({1, 2, 3}, 0.5);
  EXPECT_NEAR((T.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_NEAR((T.linear().col(0) - Eigen::Vector3d(std::cos(0.5), std::sin(0.5), 0)).norm(), 0,
              1e-12);
  for (int arm = 0; arm < 2; ++arm) {
    ArmKinematics kin(arm);
    const auto tcp = kin.tcp_pose(kin.home());
    EXPECT_NEAR(tcp.linear().col(2).z(), -1.0, 1e-3);  // cup down
    EXPECT_GT(tcp.translation().z(), 1.1);
    EXPECT_TRUE(kin.limits().contains(kin.home()));
  }
  EXPECT_THROW(ArmKinematics(2), std::invalid_argument);
  IkOptions bad;
  bad.tolerance = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// Over the belt at arm2's rail end the solution nearest home has the elbow down (its forearm
// passes a few cm over the belt); prefer_elbow_up puts the elbow above the wrist at the same pose.
TEST(Kinematics, PreferElbowUpPutsTheElbowAboveTheWrist) {
  const ArmKinematics k(1);
  const auto tcp = top_down_tcp_pose({L::kBeltX, 0.51, 1.04}, 1.57);
  const auto elbow_up = [&](const ArmConfig& q) {
    const auto b = k.body_poses(q);
    return b[3].translation().z() > b[4].translation().z();
  };
  const IkResult plain = k.solve_ik(tcp, k.home());
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(elbow_up(plain.q));
  IkOptions o;
  o.prefer_elbow_up = true;
  const IkResult up = k.solve_ik(tcp, k.home(), o);
  ASSERT_TRUE(up.ok());
  EXPECT_TRUE(elbow_up(up.q));
  EXPECT_LT((k.tcp_pose(up.q).translation() - tcp.translation()).norm(), 1e-6);
  // The shoulder stays turned as the seed's (a half-turned shoulder reached back past the
  // carriage on the next place: orders/belt_pulley.yaml).
  EXPECT_LT(std::abs(std::remainder(up.q[1] - k.home()[1], 2 * M_PI)), M_PI / 2);
  EXPECT_EQ(up.solutions.size(), plain.solutions.size());  // the same set, ordered differently
}
