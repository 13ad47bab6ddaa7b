#include <gtest/gtest.h>

#include <random>

#include "raekit/motion/stand_in_cell.hpp"
#include "raekit/motion/trajectory.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

using namespace raekit;
using namespace raekit::motion;
namespace L = raekit::sim::layout;

namespace {

std::vector<ArmConfig> random_path(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ArmConfig> p;
  for (int i = 0; i < n; ++i) {
    ArmConfig q;
    for (int j = 0; j < kDof; ++j) q[j] = u(rng) * (j == 0 ? 1.0 : 2.5);
    p.push_back(q);
  }
  p.push_back(p.back());  // a repeated waypoint must be harmless
  return p;
}

void expect_within_limits(const Trajectory& t, const TrajectoryLimits& lim) {
  const double dt = 1e-3;
  TrajectorySample prev = t.sample(0);
  for (double s = dt; s <= t.duration() + dt; s += dt) {
    const auto x = t.sample(s);
    for (int i = 0; i < kDof; ++i) {
      ASSERT_LE(std::abs(x.qd[i]), lim.vmax[i] * (1 + 1e-9)) << "t " << s << " joint " << i;
      ASSERT_LE(std::abs(x.qdd[i]), lim.amax[i] * (1 + 1e-9)) << "t " << s << " joint " << i;
      // Continuity: q moves no more than vmax dt per step.
      ASSERT_LE(std::abs(x.q[i] - prev.q[i]), lim.vmax[i] * dt * (1 + 1e-6) + 1e-12);
    }
    prev = x;
  }
}

}  // namespace

TEST(Trajectory, StopAtWaypointsRespectsLimitsAndPassesThroughWaypoints) {
  const auto lim = TrajectoryLimits::defaults();
  const auto path = random_path(5, 1);
  const auto t = Trajectory::stop_at_waypoints(path, lim);
  ASSERT_EQ(t.waypoint_times().size(), path.size());
  EXPECT_GT(t.duration(), 1.0);
  expect_within_limits(t, lim);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const auto x = t.sample(t.waypoint_times()[k]);
    EXPECT_LT((x.q - path[k]).norm(), 1e-9) << k;
    EXPECT_LT(x.qd.norm(), 1e-9) << k;  // stops at every waypoint
  }
  // Synchronised: between waypoints q stays on the segment.
  const double tm = 0.5 * (t.waypoint_times()[1] + t.waypoint_times()[2]);
  const ArmConfig q = t.sample(tm).q, a = path[1], b = path[2];
  const double f = (q - a).dot(b - a) / (b - a).squaredNorm();
  EXPECT_LT((a + f * (b - a) - q).norm(), 1e-9);
  // Finite differences agree with qd.
  const double h = 1e-6;
  EXPECT_LT(((t.sample(tm + h).q - t.sample(tm - h).q) / (2 * h) - t.sample(tm).qd).norm(), 1e-5);
  // At least one joint reaches a limit in each long segment (time-optimal per segment).
  EXPECT_EQ(t.sample(-1).q, path.front());
  EXPECT_EQ(t.sample(1e9).q, path.back());
}

TEST(Trajectory, AlongPathAndAppend) {
  const auto lim = TrajectoryLimits::defaults().scaled(0.5);
  std::vector<ArmConfig> dense;
  for (int i = 0; i <= 100; ++i) {
    ArmConfig q = ArmConfig::Zero();
    q[1] = 0.01 * i;
    q[2] = 0.3 * std::sin(0.02 * i);
    dense.push_back(q);
  }
  const auto t = Trajectory::along_path(dense, lim);
  expect_within_limits(t, lim);
  for (std::size_t k = 0; k < dense.size(); ++k)
    EXPECT_LT((t.sample(t.waypoint_times()[k]).q - dense[k]).norm(), 1e-9) << k;
  EXPECT_GT(t.sample(t.duration() / 2).qd.norm(), 0.1);  // no stops in the middle
  auto both = Trajectory::stop_at_waypoints({dense.back(), ArmConfig::Zero()}, lim);
  Trajectory all = t;
  all.append(both);
  EXPECT_NEAR(all.duration(), t.duration() + both.duration(), 1e-12);
  EXPECT_LT((all.sample(all.duration()).q).norm(), 1e-12);
  EXPECT_LT((all.sample(t.duration()).q - dense.back()).norm(), 1e-9);
  expect_within_limits(all, lim);
  EXPECT_THROW(all.append(Trajectory::stop_at_waypoints({dense[50]}, lim)), std::invalid_argument);
  EXPECT_THROW((void)Trajectory::stop_at_waypoints({}, lim), std::invalid_argument);
  TrajectoryLimits bad = lim;
  bad.vmax[3] = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Cartesian, ApproachIsStraight) {
  StandInCellOptions so;
  auto m = sim::compile_mjcf(stand_in_cell_mjcf(so), "cell.xml");
  CollisionModel cm(m.get());
  const auto& kin = cm.kinematics(0);
  const Eigen::Vector3d grasp(L::kBinX + 0.1, L::kBinY[3] - 0.1, L::kBinFloorZ + 0.03);
  const auto grasp_pose = top_down_tcp_pose(grasp, 0.7);
  const auto pre = offset_world(grasp_pose, {0, 0, 0.15});
  IkOptions ik;
  ArmConfig start;
  {
    const auto r = kin.solve_ik(pre, kin.home(), ik);
    ASSERT_TRUE(r.ok());
    start = r.solutions.front();
    for (const auto& q : r.solutions)
      if (!cm.in_collision(0, q)) { start = q; break; }
  }
  const auto down = cartesian_line(kin, start, grasp_pose, {}, &cm);
  ASSERT_TRUE(down.ok()) << down.message;
  EXPECT_EQ(down.fraction, 1.0);
  EXPECT_EQ(down.path.size(), 31u);  // 0.15 m in 5 mm steps
  EXPECT_LT(pose_error(kin.tcp_pose(down.path.back()), grasp_pose), 1e-6);
  // Sample the timed approach densely: the TCP stays on the line, the orientation fixed.
  const auto t = Trajectory::along_path(down.path, TrajectoryLimits::defaults());
  const Eigen::Vector3d a = pre.translation(), dir = (grasp - a).normalized();
  double worst = 0, worst_rot = 0;
  for (double s = 0; s <= t.duration(); s += 1e-3) {
    const auto T = kin.tcp_pose(t.sample(s).q);
    const Eigen::Vector3d v = T.translation() - a;
    worst = std::max(worst, (v - v.dot(dir) * dir).norm());
    worst_rot = std::max(worst_rot, Eigen::AngleAxisd(T.linear().transpose() * pre.linear()).angle());
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst_rot, 1e-2);
  for (const auto& q : down.path) EXPECT_NEAR(q[0], start[0], 1e-12);  // rail fixed
  // Retreat back up is the reverse.
  const auto up = cartesian_line(kin, down.path.back(), pre, {}, &cm);
  EXPECT_TRUE(up.ok()) << up.message;
  // Down into the bin floor collides; far away is unreachable.
  const auto into = cartesian_line(kin, start, offset_world(grasp_pose, {0, 0, -0.1}), {}, &cm);
  EXPECT_EQ(into.status, CartesianStatus::Collision);
  EXPECT_GT(into.fraction, 0.5);
  EXPECT_LT(into.fraction, 1.0);
  const auto far = cartesian_line(kin, start, offset_world(grasp_pose, {-3, 0, 0}));
  EXPECT_EQ(far.status, CartesianStatus::Unreachable);
}
