// Where a held part sits under the cup, as the cameras see it (ArmBelief::held_offset/held_yaw).
#include <gtest/gtest.h>

#include <cmath>

#include "domain/helpers.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/motion/kinematics.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::at;
using raekit::domain::testing::in_bin;
using raekit::domain::testing::report;
namespace L = raekit::sim::layout;

namespace {

/// arm1's joints with the cup pointing down at `p` with yaw `yaw`.
std::array<double, 7> cup_down(const Eigen::Vector3d& p, double yaw) {
  const motion::ArmKinematics k(0);
  const auto r = k.solve_ik(motion::top_down_tcp_pose(p, yaw), k.home());
  EXPECT_TRUE(r.ok());
  std::array<double, 7> q{};
  for (int i = 0; i < 7; ++i) q[static_cast<std::size_t>(i)] = r.q(i);
  return q;
}

}  // namespace

// The cup turns during a transit (joint-space path, move_home): a part seen then must be
// measured against the cup's yaw at that instant, not the grasp's. Seen centred and unturned
// relative to the cup, it needs no correction whatever the cup's yaw (defect: a piston rod placed
// 2.45 rad off after a camera saw it during move_home).
TEST(BeliefHeld, OffsetAndYawAreMeasuredInTheCupFrameOfTheMoment) {
  for (double cup_yaw : {0.0, 1.2, -2.45}) {
    Belief b;
    const int id = b.add_part("piston_rod_part", in_bin(5), Where::Bin, 5);
    const Eigen::Vector3d tcp(0.0, 1.15, 1.1);
    b.set_arm(1, true, cup_down(tcp, cup_yaw), tcp);
    b.mark_held(1, id);
    b.arm(1).grip_yaw = 0.3;  // the cup's yaw when it gripped
    // The part hangs under the cup 2 cm along the cup's x axis, turned 0.1 rad from the cup.
    const Eigen::Vector3d off(0.02 * std::cos(cup_yaw), 0.02 * std::sin(cup_yaw), -0.012);
    b.observe({report("logical_camera_bin5", 0.1,
                      {{"piston_rod_part", at(tcp.x() + off.x(), tcp.y() + off.y(),
                                              tcp.z() + off.z(), cup_yaw + 0.1)}})});
    const ArmBelief& a = b.arm(1);
    ASSERT_TRUE(a.offset_seen) << cup_yaw;
    EXPECT_NEAR(a.held_offset.x(), 0.02, 1e-6) << cup_yaw;
    EXPECT_NEAR(a.held_offset.y(), 0.0, 1e-6) << cup_yaw;
    // held_yaw is the part's yaw with the cup at grip_yaw.
    EXPECT_NEAR(wrap_angle(a.held_yaw - (0.3 + 0.1)), 0.0, 1e-6) << cup_yaw;
  }
}

TEST(BeliefHeld, NotMeasuredWhileTheCupIsTilted) {
  Belief b;
  const int id = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  const Eigen::Vector3d tcp(0.0, 1.15, 1.1);
  const motion::ArmKinematics k(0);
  Eigen::Isometry3d T = motion::top_down_tcp_pose(tcp, 0.0);
  T.linear() = T.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto r = k.solve_ik(T, k.home());
  ASSERT_TRUE(r.ok());
  std::array<double, 7> q{};
  for (int i = 0; i < 7; ++i) q[static_cast<std::size_t>(i)] = r.q(i);
  b.set_arm(1, true, q, tcp);
  b.mark_held(1, id);
  b.observe({report("logical_camera_bin5", 0.1,
                    {{"gear_part", at(tcp.x(), tcp.y() + 0.01, tcp.z() - 0.02)}})});
  EXPECT_FALSE(b.arm(1).offset_seen);
}

// A placed part seen under the cup that is placing the next part of its type beside it (10 cm
// away, the cup 3 cm above the tray) is that placed part: not the held one (which would move
// the held offset by 10 cm), and not skipped near the cup (skipped for forget_after, it was
// forgotten, re-detected as a stranger on our tray and thrown away: ARIAC sample_not_enough
// lost three placed piston rods so).
TEST(BeliefHeld, APlacedNeighbourUnderTheCupStaysOurs) {
  Belief b;
  const Pose slot = at(L::kAgvX + 0.1, L::kAgvY[0], L::kTrayZ);
  const int placed = b.add_part("piston_rod_part", in_bin(5), Where::Bin, 5);
  const Eigen::Vector3d up(0.0, 1.15, 1.1);
  b.set_arm(1, true, cup_down(up, 0.0), up);
  b.mark_held(1, placed);
  b.arm(1).releasing = true;
  b.set_arm(1, false, cup_down(up, 0.0), up);
  b.mark_released(1, slot);
  ASSERT_TRUE(b.find(placed)->ours);

  const int next = b.add_part("piston_rod_part", in_bin(5, 0.1), Where::Bin, 5);
  const Eigen::Vector3d tcp(L::kAgvX + 0.0, L::kAgvY[0], L::kTrayZ + 0.03);
  b.set_arm(1, true, cup_down(tcp, 0.0), tcp);
  b.mark_held(1, next);
  for (double t = 0.1; t < 3.0; t += 0.1) {
    b.observe({report("logical_camera_agv1", t,
                      {{"piston_rod_part", slot},
                       {"piston_rod_part", at(tcp.x(), tcp.y(), tcp.z() - 0.012)}})});
  }
  ASSERT_NE(b.find(placed), nullptr) << "the placed neighbour was forgotten";
  EXPECT_TRUE(b.find(placed)->ours);
  EXPECT_EQ(b.find(placed)->where, Where::Tray);
  int on_tray = 0;
  for (const auto& p : b.parts()) on_tray += p.where == Where::Tray;
  EXPECT_EQ(on_tray, 1) << "no stranger re-detected in its place";
  // The held part's offset comes from the part under the cup, not from the neighbour.
  ASSERT_TRUE(b.arm(1).offset_seen);
  EXPECT_LT(b.arm(1).held_offset.norm(), 0.005);
}
