// Commands executed in the physics: pick and place per bin, two arms at once, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "exec_helpers.hpp"

using namespace raekit;
using namespace raekit::exec;
using acting::Command;
using acting::CommandState;
using exectest::Cell;
namespace L = sim::layout;

namespace {

std::vector<Command> pick_place_commands(int bin) {
  const int arm = exectest::arm_for_bin(bin) + 1;
  const Eigen::Vector3d p = exectest::part_xyz(bin);
  const double top = p.z() + L::kGasketHeight;
  const Eigen::Vector3d tray = L::tray_origin(arm);  // arm1 serves agv1, arm2 agv2
  const double place_z = tray.z() + L::kGasketHeight + L::kCupMargin + 0.003;
  return {
      cmd::move_above(arm, {p.x(), p.y(), top + 0.1}, 0.0),
      cmd::approach(arm, 0.15),
      cmd::suction(arm, true),
      cmd::retreat(arm, 0.15),
      cmd::move_above(arm, {tray.x(), tray.y(), place_z + 0.15}, 0.0),
      cmd::descend_to(arm, place_z),
      cmd::suction(arm, false),
      cmd::retreat(arm, 0.15),
  };
}

}  // namespace

class ExecPickPlaceSlow : public ::testing::TestWithParam<int> {};

TEST_P(ExecPickPlaceSlow, PartFromBinEndsOnTrayCentre) {
  const int bin = GetParam();
  Cell c;
  const int arm = exectest::arm_for_bin(bin);
  const auto cmds = pick_place_commands(bin);
  std::vector<acting::CommandStatus> st;
  for (const auto& cmd : cmds) {
    st.push_back(c.run(cmd));
    ASSERT_EQ(st.back().state, CommandState::done) << cmd.to_string() << ": " << st.back().reason;
  }
  EXPECT_EQ(st[1].result.at(0), acting::Value(1)) << "approach touched the part";
  EXPECT_EQ(st[2].result.at(1), acting::Value("gripping"));
  EXPECT_FALSE(c.world->gripping(arm));
  (void)c.loop->run_until([] { return false; }, 0.5);              // let it settle
  const Pose part = c.world->part_pose(exectest::part_name(bin));  // ground truth: test only
  const Eigen::Vector3d tray = L::tray_origin(arm + 1);
  const double dxy = (part.xyz - tray).head<2>().norm();
  std::printf(
      "bin %d: part %.4f m from the tray centre (xy), z %.4f; sim %.2f s, planning %.3f s\n", bin,
      dxy, part.xyz.z(), c.world->time(), c.platform->planning_time());
  EXPECT_LT(dxy, 0.01);
  EXPECT_NEAR(part.xyz.z(), tray.z(), 0.01);
  EXPECT_EQ(c.platform->planner_cap_hits(), 0);
}

INSTANTIATE_TEST_SUITE_P(EachBin, ExecPickPlaceSlow, ::testing::Values(1, 2, 3, 4, 5, 6));

TEST(ExecConcurrencySlow, TwoArmsMoveAtOnceAndKeepTheirDistance) {
  Cell c;
  auto& p = *c.platform;
  // The facing halves of the neighbouring bins 4 and 3: the targets are 0.41 m apart.
  const Eigen::Vector3d a = exectest::part_xyz(4) + Eigen::Vector3d(0.1, -0.18, 0);
  const Eigen::Vector3d b = exectest::part_xyz(3) + Eigen::Vector3d(0.1, 0.18, 0);
  const auto ia = p.start(cmd::move_above(1, a + Eigen::Vector3d(0, 0, 0.15), 0.3));
  const auto ib = p.start(cmd::move_above(2, b + Eigen::Vector3d(0, 0, 0.15), -0.3));
  ASSERT_EQ(p.status(ia).state, CommandState::running) << p.status(ia).reason;
  ASSERT_EQ(p.status(ib).state, CommandState::running) << p.status(ib).reason;
  double min_clear = 1e9;
  int both_moving = 0;
  while (p.running() > 0 && c.world->time() < 30) {
    (void)c.loop->step();
    const double cl =
        p.arm_geoms().clearance(measured_config(*c.world, 0), measured_config(*c.world, 1));
    min_clear = std::min(min_clear, cl);
    both_moving += p.arm_busy(0) && p.arm_busy(1);
  }
  EXPECT_EQ(p.status(ia).state, CommandState::done) << p.status(ia).reason;
  EXPECT_EQ(p.status(ib).state, CommandState::done) << p.status(ib).reason;
  EXPECT_GT(both_moving, 50) << "the two motions overlapped in time";
  EXPECT_GT(min_clear, p.options().arm_margin);
  EXPECT_NEAR(min_clear, p.min_arm_clearance(), 1e-9);
  std::printf("min inter-arm clearance %.3f m over %.2f s\n", min_clear, c.world->time());
  for (int arm = 0; arm < 2; ++arm) {
    const Eigen::Vector3d want = (arm == 0 ? a : b) + Eigen::Vector3d(0, 0, 0.15);
    EXPECT_LT((c.world->tcp_pose(arm).xyz - want).norm(), 0.005);
  }
}

TEST(ExecDeterminismSlow, SameSeedSameCommandsSameQpos) {
  auto once = [](std::vector<double>* qpos, double* planning) {
    Cell c;
    auto& p = *c.platform;
    const Eigen::Vector3d a = exectest::part_xyz(5), b = exectest::part_xyz(2);
    const auto ia = p.start(cmd::move_above(1, a + Eigen::Vector3d(0, 0, 0.12), 0.0));
    const auto ib = p.start(cmd::move_above(2, b + Eigen::Vector3d(0, 0, 0.12), 1.0));
    ASSERT_EQ(c.loop->wait_for(ia).state, CommandState::done);
    ASSERT_EQ(c.loop->wait_for(ib).state, CommandState::done);
    ASSERT_EQ(c.run(cmd::approach(1, 0.15)).state, CommandState::done);
    ASSERT_EQ(c.run(cmd::suction(1, true)).state, CommandState::done);
    ASSERT_EQ(c.run(cmd::retreat(1, 0.2)).state, CommandState::done);
    ASSERT_EQ(c.run(cmd::move_home(2)).state, CommandState::done);
    const mjData* d = c.world->data();
    qpos->assign(d->qpos, d->qpos + c.world->model()->nq);
    *planning = p.planning_time();
    EXPECT_EQ(p.planner_cap_hits(), 0) << "no query may depend on the wall-clock cap";
  };
  std::vector<double> q1, q2;
  double t1 = 0, t2 = 0;
  once(&q1, &t1);
  once(&q2, &t2);
  ASSERT_EQ(q1.size(), q2.size());
  ASSERT_FALSE(q1.empty());
  double worst = 0;
  for (std::size_t i = 0; i < q1.size(); ++i) worst = std::max(worst, std::abs(q1[i] - q2[i]));
  std::printf("max |qpos1 - qpos2| = %g (planning %.3f s / %.3f s)\n", worst, t1, t2);
  EXPECT_LT(worst, 1e-12);
}

TEST(ExecMonitorsSlow, ProximityMonitorStopsAnArmBeforeContact) {
  // Plan with a tiny margin but monitor with a large one: arm1's rail move toward arm2 passes
  // the planner and is stopped by the run-time monitor before it ends.
  PlatformOptions po;
  po.arm_margin = 0.001;
  Cell probe(po);
  motion::ArmConfig goal = measured_config(*probe.world, 0);
  goal[0] = -1.1;
  const double at_goal =
      probe.platform->arm_geoms().clearance(goal, measured_config(*probe.world, 1));
  ASSERT_GT(at_goal, po.arm_margin);
  po.stop_margin = at_goal + 0.15;
  Cell c(po);
  ASSERT_GT(c.platform->last_arm_clearance(), po.stop_margin);
  const auto id = c.platform->start(cmd::rail(1, -1.1));
  ASSERT_EQ(c.platform->status(id).state, CommandState::running) << c.platform->status(id).reason;
  const auto s = c.loop->wait_for(id, 20);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_NE(s.reason.find("arm proximity"), std::string::npos) << s.reason;
  EXPECT_GT(s.cost, kFailurePenalty);
  const double rail_stop = c.world->arm_state(0).q[0];
  (void)c.loop->run_until([] { return false; }, 1.0);
  EXPECT_GT(rail_stop, -1.1 + 0.05) << "stopped before the goal";
  EXPECT_NEAR(c.world->arm_state(0).q[0], rail_stop, 0.02) << "and holds there";
  EXPECT_GT(c.platform->min_arm_clearance(), at_goal + 0.05);
  std::printf("stopped at rail %.3f (goal -1.1), min clearance %.3f m, stop margin %.3f m\n",
              rail_stop, c.platform->min_arm_clearance(), po.stop_margin);
}

TEST(ExecMonitorsSlow, PressingIntoTheBinFloorFailsWithAMonitorReason) {
  // The cup is stopped by the floor: the tracking error grows, and the arm, deflected, may touch
  // the bin with a link first. Either monitor must fail the command.
  Cell c;
  const Eigen::Vector3d p = exectest::part_xyz(5) + Eigen::Vector3d(0.15, 0.15, 0);  // beside it
  ASSERT_EQ(c.run(cmd::move_above(1, p + Eigen::Vector3d(0, 0, 0.1), 0.0)).state,
            CommandState::done);
  const auto s = c.run(cmd::descend_to(1, p.z() - 0.1), 20);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(s.reason.find("tracking error") != std::string::npos ||
              s.reason.find("unexpected contact") != std::string::npos)
      << s.reason;
  std::printf("%s\n", s.reason.c_str());
  EXPECT_FALSE(c.platform->arm_busy(0));
  // It holds where it stopped: the TCP stays above the floor it was pushed against.
  (void)c.loop->run_until([] { return false; }, 0.5);
  EXPECT_GT(c.world->tcp_pose(0).xyz.z(), L::kBinFloorZ - 0.01);
}

// PlatformOptions::carry_limits: a transit while the cup grips runs at the carry limits, one
// with an empty cup at the transit limits. Halving the carry limits doubles (or more: the
// trapezoid's acceleration is scaled by the square) the loaded transit and leaves the empty one.
TEST(ExecCarrySlow, TransitsWithAPartRunAtTheCarryLimits) {
  auto durations = [](const PlatformOptions& po) {
    Cell c(po);
    std::vector<double> d;
    for (const auto& cmd : pick_place_commands(4)) {
      const double t0 = c.world->time();
      const auto st = c.run(cmd);
      EXPECT_EQ(st.state, CommandState::done) << cmd.to_string() << ": " << st.reason;
      d.push_back(c.world->time() - t0);
    }
    return d;
  };
  const PlatformOptions fast;
  PlatformOptions slow_carry;
  slow_carry.carry_limits = fast.carry_limits.scaled(0.5);
  const auto a = durations(fast), b = durations(slow_carry);
  ASSERT_EQ(a.size(), 8u);
  ASSERT_EQ(b.size(), 8u);
  EXPECT_NEAR(b[0], a[0], 0.02) << "the empty transit to the bin";
  EXPECT_GT(b[4], 1.8 * a[4]) << "the loaded transit to the tray";
  EXPECT_NEAR(b[7], a[7], 0.02) << "the Cartesian retreat after the release";
}
