// The two-arm hand-over in the physics: a pulley picked by its top face, presented sideways,
// taken by the other cup on its underside, and placed upside down.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "exec_helpers.hpp"

using namespace raekit;
using namespace raekit::exec;
using acting::Command;
using acting::CommandState;
namespace L = sim::layout;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The exec tests' cell with one pulley lying at `at`.
exectest::Cell pulley_cell(const Eigen::Vector3d& at) {
  sim::PartSpec p;
  p.name = "pulley_part_1";
  p.type = "pulley_part";
  p.pose.xyz = at;
  return exectest::Cell(sim::build_cell({p}), PlatformOptions{});
}

}  // namespace

struct HandOverCase {
  int giver;
  Eigen::Vector3d spot;
  double pick_yaw = 0.0;  ///< the giver's cup yaw at the pick (the part lies at yaw 0)
  double turn = 0.0;      ///< the receiver's cup turned about its axis (pitch)
};

class ExecHandOverSlow : public ::testing::TestWithParam<HandOverCase> {};

TEST_P(ExecHandOverSlow, APulleyHandedOverIsPlacedUpsideDown) {
  const int g = GetParam().giver, r = 3 - g;
  // The part in the giver's middle bin (bin 4 for arm1, bin 3 for arm2).
  const Eigen::Vector3d bin(L::kBinX, L::kBinY[g == 1 ? 3 : 2], L::kBinFloorZ);
  exectest::Cell c = pulley_cell(bin);
  const double h = L::kPulleyHeight, m = L::kCupMargin;
  // The hand-over: the part's axis along y; arm1 is at +y of arm2. y: from the giver towards
  // the receiver... reversed: the giver's cup points along -y (arm1) or +y (arm2).
  const Eigen::Vector3d mid = GetParam().spot;
  const Eigen::Vector3d y(0, g == 1 ? 1.0 : -1.0, 0);
  const double roll = g == 1 ? kPi / 2 : -kPi / 2;
  auto ok = [&](const Command& cmd) {
    const auto st = c.run(cmd);
    EXPECT_EQ(st.state, CommandState::done) << cmd.to_string() << ": " << st.reason;
    return st;
  };
  ok(cmd::move_above(g, {bin.x(), bin.y(), bin.z() + h + 0.1}, GetParam().pick_yaw));
  ok(cmd::suction(g, true));
  ok(cmd::approach(g, 0.15));
  ok(cmd::retreat(g, 0.2));
  ASSERT_TRUE(c.world->gripping(g - 1));
  // The giver's cup points to the receiver: the part's top face toward the giver.
  ok(cmd::move_tool(g, mid + (h / 2 + m) * y, {roll, 0, 0}));
  // The receiver's cup points back, 6 cm short of the underside, then advances.
  ok(cmd::move_tool(r, mid - (h / 2 + m + 0.06) * y, {-roll, GetParam().turn, 0}));
  ok(cmd::suction(r, true));
  const auto adv = ok(cmd::advance(r, 0.075));
  EXPECT_EQ(adv.result.at(0), acting::Value(1)) << "the cup touched the part";
  ok(cmd::suction(g, false));
  ok(cmd::withdraw(g, 0.3));
  (void)c.loop->run_until([] { return false; }, 0.5);
  EXPECT_FALSE(c.world->gripping(g - 1));
  ASSERT_TRUE(c.world->gripping(r - 1)) << "the receiver holds the part";
  // Where the part sits under the receiver's cup (ground truth: test only): it must not slide
  // while the receiver turns its cup down and carries it.
  auto under_cup = [&] {
    const Eigen::Isometry3d tcp = c.world->tcp_pose(r - 1).isometry();
    return Pose::from_isometry(tcp.inverse() * c.world->part_pose("pulley_part_1").isometry());
  };
  const Pose taken = under_cup();
  const Eigen::Vector3d tray = L::tray_origin(r);
  const double place_z = tray.z() + h + m + 0.003;
  ok(cmd::move_above(r, {tray.x(), tray.y(), place_z + 0.15}, 0.0));
  ok(cmd::descend_to(r, place_z));
  const Pose carried = under_cup();
  std::printf("under the receiver's cup: taken (%.4f %.4f %.4f), carried (%.4f %.4f %.4f)\n",
              taken.xyz.x(), taken.xyz.y(), taken.xyz.z(), carried.xyz.x(), carried.xyz.y(),
              carried.xyz.z());
  EXPECT_LT((taken.xyz - carried.xyz).norm(), 0.005) << "slid in the receiver's cup";
  ok(cmd::suction(r, false));
  ok(cmd::retreat(r, 0.15));
  ok(cmd::move_home(g));
  (void)c.loop->run_until([] { return false; }, 1.0);
  const Pose part = c.world->part_pose("pulley_part_1");  // ground truth: test only
  const Eigen::Vector3d z = part.rotation().col(2);
  std::printf("part at (%.3f %.3f %.3f) rpy (%.3f %.3f %.3f), z axis (%.2f %.2f %.2f), t %.1f s\n",
              part.xyz.x(), part.xyz.y(), part.xyz.z(), part.rpy.x(), part.rpy.y(), part.rpy.z(),
              z.x(), z.y(), z.z(), c.world->time());
  EXPECT_LT(z.z(), -0.99) << "upside down";
  EXPECT_LT((part.xyz - tray).head<2>().norm(), 0.02);
  EXPECT_NEAR(part.xyz.z(), tray.z() + h, 0.01) << "its origin (the old bottom) on top";
}

// The domain's hand-over point (domain::handover_point), both ways, and one over the floor.
INSTANTIATE_TEST_SUITE_P(Spots, ExecHandOverSlow,
                         ::testing::Values(HandOverCase{1, {-0.3, 0.0, 1.25}},
                                           HandOverCase{2, {-0.3, 0.0, 1.25}},
                                           HandOverCase{1, {0.75, 0.0, 1.3}},
                                           HandOverCase{2, {0.75, 0.0, 1.3}},
                                           HandOverCase{1, {-0.3, 0.0, 1.25}, 0.7, kPi / 2},
                                           HandOverCase{1, {-0.3, 0.0, 1.25}, 0.7, -kPi / 2},
                                           HandOverCase{1, {-0.3, 0.0, 1.25}, 0.7, 0.0},
                                           HandOverCase{2, {-0.3, 0.0, 1.25}, -1.2, -kPi / 2},
                                           HandOverCase{2, {-0.3, 0.0, 1.25}, -1.2, kPi / 2}));

// An arm stopped by an unexpected contact of one of its links can move away: a motion that
// starts touching may touch for its first second, until the contact clears. Before, every
// motion after such a stop failed at once, and the arm never moved again (ARIAC qual_b_1: a
// receiver's fourth link against the pulley it was to take). A new contact still stops it.
TEST(ExecContactSlow, AMotionThatStartsTouchingMayMoveAway) {
  const Eigen::Vector3d bin(L::kBinX, L::kBinY[3], L::kBinFloorZ);
  exectest::Cell c = pulley_cell(bin);
  // The cup sideways (pointing along -y) 0.2 m short of the pulley's centre, its wrist over the
  // pulley: going down, a link meets the pulley's top before the cup meets anything.
  const Eigen::Vector3d beside(bin.x(), bin.y() - 0.2, 1.0);
  auto st = c.run(cmd::move_tool(1, beside, {kPi / 2, 0, 0}));
  ASSERT_EQ(st.state, CommandState::done) << st.reason;
  st = c.run(cmd::descend_to(1, 0.8));
  ASSERT_EQ(st.state, CommandState::failed);
  EXPECT_NE(st.reason.find("unexpected contact: arm1_link"), std::string::npos) << st.reason;
  st = c.run(cmd::retreat(1, 0.15));
  EXPECT_EQ(st.state, CommandState::done) << st.reason;
  // Clear of it, the next touch stops the arm again.
  st = c.run(cmd::descend_to(1, 0.8));
  EXPECT_EQ(st.state, CommandState::failed);
  EXPECT_NE(st.reason.find("unexpected contact: arm1_link"), std::string::npos) << st.reason;
}
