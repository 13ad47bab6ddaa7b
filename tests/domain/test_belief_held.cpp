// Where a held part sits under the cup, as the cameras see it (ArmBelief::held_offset/held_yaw).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

namespace {

/// Arm `arm`'s (1, 2) joints with its TCP at `T`.
std::array<double, 7> joints_at(int arm, const Eigen::Isometry3d& T) {
  const motion::ArmKinematics k(arm - 1);
  const auto r = k.solve_ik(T, k.home());
  EXPECT_TRUE(r.ok());
  std::array<double, 7> q{};
  for (int i = 0; i < 7; ++i) q[static_cast<std::size_t>(i)] = r.q(i);
  return q;
}

Eigen::Isometry3d tcp_of(int arm, const std::array<double, 7>& q) {
  return motion::ArmKinematics(arm - 1).tcp_pose(Eigen::Map<const motion::ArmConfig>(q.data()));
}

}  // namespace

// After a hand-over the receiver's belief says where the part will lie when its cup, pointing
// down at yaw phi, puts it down: upside down, yaw phi + held_yaw - grip_yaw, its origin offset
// by held_offset (what cup_for and mark_released use). Checked against the rigid grasp itself:
// the part as picked (yaw 0.4 under a cup at yaw 0.1, 1 cm off along the cup's x), carried by
// the giver's cup to the hand-over pose, then by the receiver's cup to a place pose.
TEST(BeliefHeld, AHandedOverPartIsHeldUpsideDownWithItsYawAndOffsetCarriedOver) {
  const double h = L::kPulleyHeight, m = L::kCupMargin;
  Belief b;
  const Pose part0 = in_bin(4, 0.0, 0.0, 0.4);
  const int id = b.add_part("pulley_part", part0, Where::Bin, 4);
  // The pick: cup at yaw 0.1, the part's origin 1 cm along the cup's x from the cup's axis.
  const double psi = 0.1;
  const Eigen::Vector3d off = Eigen::Vector3d(std::cos(psi), std::sin(psi), 0) * 0.01;
  const Eigen::Isometry3d pick = motion::top_down_tcp_pose(
      part0.xyz - off + Eigen::Vector3d(0, 0, h + m), psi);
  const Eigen::Isometry3d grasp = pick.inverse() * part0.isometry();  // rigid from here on
  b.set_arm(1, true, joints_at(1, pick), pick.translation());
  b.mark_held(1, id);
  b.arm(1).grip_yaw = psi;
  b.arm(1).held_yaw = 0.4;
  b.arm(1).held_offset = Eigen::Vector2d(0.01, 0.0);
  b.arm(1).offset_seen = true;
  // The hand-over over bin 4: arm1's cup along -y, arm2's along +y, a part's height apart.
  const Eigen::Vector3d mid(L::kBinX, L::kBinY[3], 1.25);
  Pose g, r;
  g.xyz = mid + Eigen::Vector3d(0, h / 2 + m, 0);
  g.rpy = Eigen::Vector3d(std::numbers::pi / 2, 0, 0);
  r.xyz = mid - Eigen::Vector3d(0, h / 2 + m, 0);
  r.rpy = Eigen::Vector3d(-std::numbers::pi / 2, 0, 0);
  const auto qg = joints_at(1, g.isometry()), qr = joints_at(2, r.isometry());
  b.set_arm(1, true, qg, g.xyz);
  b.set_arm(2, true, qr, r.xyz);
  const Eigen::Isometry3d at_handover = tcp_of(1, qg) * grasp;
  const Eigen::Isometry3d under_receiver = tcp_of(2, qr).inverse() * at_handover;

  b.arm(1).releasing = true;
  b.mark_handed_over(1, 2);
  const ArmBelief& a = b.arm(2);
  EXPECT_EQ(a.held, id);
  EXPECT_EQ(b.arm(1).held, 0);
  EXPECT_EQ(b.find(id)->arm, 2);
  EXPECT_TRUE(a.held_flipped);
  ASSERT_TRUE(a.offset_seen);
  for (double phi : {0.0, 1.0, -2.5}) {
    const Eigen::Isometry3d place =
        motion::top_down_tcp_pose(Eigen::Vector3d(0.3, -3.0, 0.9), phi);
    const Pose lies = Pose::from_isometry(place * under_receiver);
    EXPECT_TRUE(upside_down(lies)) << phi;
    EXPECT_NEAR(wrap_angle(lying_yaw(lies) - (phi + a.held_yaw - a.grip_yaw)), 0.0, 1e-6) << phi;
    const Eigen::Vector2d o(std::cos(phi) * a.held_offset.x() - std::sin(phi) * a.held_offset.y(),
                            std::sin(phi) * a.held_offset.x() + std::cos(phi) * a.held_offset.y());
    EXPECT_LT((lies.xyz.head<2>() - place.translation().head<2>() - o).norm(), 1e-6) << phi;
  }
}

// A part held by its underside is believed upside down where it is released: its origin (the
// old bottom face) a part's height above the tray, its z axis down. A camera's sighting of it
// there is the same part on the tray (its lowest point rests on the tray), not a part in the air.
TEST(BeliefHeld, APartReleasedUpsideDownIsSeenWhereItWasPut) {
  Belief b;
  const int id = b.add_part("pulley_part", in_bin(1), Where::Bin, 1);
  const Eigen::Vector3d tcp(L::kAgvX, L::kAgvY[1], L::kTrayZ + 0.09);
  b.set_arm(2, true, joints_at(2, motion::top_down_tcp_pose(tcp, 0.0)), tcp);
  b.mark_held(2, id);
  b.arm(2).held_flipped = true;
  b.arm(2).releasing = true;
  b.mark_released(2, at(L::kAgvX, L::kAgvY[1], L::kTrayZ, 0.5));
  const BeliefPart& p = *b.find(id);
  EXPECT_EQ(p.where, Where::Tray);
  EXPECT_TRUE(upside_down(p.pose));
  EXPECT_NEAR(lying_yaw(p.pose), 0.5, 1e-9);
  EXPECT_NEAR(p.pose.xyz.z(), L::kTrayZ + L::kPulleyHeight, 1e-9);
  Pose seen = p.pose;
  seen.xyz.x() += 0.005;
  for (double t = 0.1; t < 3.0; t += 0.1) b.observe({report("logical_camera_agv2", t, {{"pulley_part", seen}})});
  int on_tray = 0;
  for (const auto& q : b.parts()) on_tray += q.where == Where::Tray;
  EXPECT_EQ(on_tray, 1);
  ASSERT_NE(b.find(id), nullptr) << "the sighting is the released part";
  EXPECT_NEAR(b.find(id)->pose.xyz.x(), seen.xyz.x(), 1e-9);
  // Picked again, it is held by its underside (m_flip_relay picks it up at the hand-off spot).
  b.set_arm(2, true, joints_at(2, motion::top_down_tcp_pose(tcp, 0.0)), tcp);
  b.mark_held(2, id);
  EXPECT_TRUE(b.arm(2).held_flipped);
}
