// Pose tolerance, flipped targets, exact (non-greedy) assignment.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

using namespace raekit;
using namespace raekit::metrics;
using namespace raekit::metrics::testing;

namespace {

orders::Order one_gear(const Pose& target) {
  orders::Order o;
  o.id = "order_0";
  o.destinations = {"any"};
  o.products = {product("gear_part", target)};
  return o;
}

int pose_points(const Pose& target, const Pose& part) {
  const auto o = one_gear(target);
  Delivery d;
  d.parts = {on_tray("gear_part", part)};
  return score_shipment(o, 0, d).pose;
}

}  // namespace

TEST(ScorerPose, JustInsideTheTolerance) {
  const Pose t = pose_xy_yaw(0.1, -0.05, 0.4);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1 + 0.029, -0.05, 0.4)), 1);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1, -0.05 - 0.029, 0.4)), 1);
  const double d = 0.029 / std::sqrt(2.0);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1 + d, -0.05 + d, 0.4)), 1);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1, -0.05, 0.4 + 0.099)), 1);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1, -0.05, 0.4 - 0.099)), 1);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1 + 0.029, -0.05, 0.4 + 0.099)), 1);
}

TEST(ScorerPose, JustOutsideTheTolerance) {
  const Pose t = pose_xy_yaw(0.1, -0.05, 0.4);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1 + 0.031, -0.05, 0.4)), 0);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1, -0.05 + 0.031, 0.4)), 0);
  const double d = 0.031 / std::sqrt(2.0);  // each axis within, the distance not
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1 + d, -0.05 - d, 0.4)), 0);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1, -0.05, 0.4 + 0.101)), 0);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.1, -0.05, 0.4 - 0.101)), 0);
}

TEST(ScorerPose, HeightDoesNotMatterButOutOfPoseKeepsPresence) {
  const Pose t = pose_xy_yaw(0.0, 0.0, 0.0);
  Pose high = t;
  high.xyz.z() = 0.2;
  EXPECT_EQ(pose_points(t, high), 1);
  const auto o = one_gear(t);
  Delivery d;
  d.parts = {on_tray("gear_part", pose_xy_yaw(0.2, 0.0, 0.0))};
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.presence, 1);
  EXPECT_EQ(s.bonus, 1);  // nothing missing or extra: the bonus does not need poses
  EXPECT_EQ(s.pose, 0);
  EXPECT_EQ(s.misplaced, 1);
}

TEST(ScorerPose, YawDifferenceIsWrapped) {
  const Pose t = pose_xy_yaw(0.0, 0.0, M_PI - 0.03);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.0, 0.0, -M_PI + 0.03)), 1);  // 0.06 apart across pi
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.0, 0.0, M_PI - 0.03 + 2 * M_PI)), 1);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.0, 0.0, 0.0)), 0);
}

TEST(ScorerPose, FlippedTargetNeedsAFlippedPart) {
  const Pose flipped = pose_xy_yaw(0.0, 0.0, 0.3, /*roll=*/M_PI);
  EXPECT_EQ(pose_points(flipped, pose_xy_yaw(0.0, 0.0, 0.3)), 0);            // upright
  EXPECT_EQ(pose_points(flipped, pose_xy_yaw(0.0, 0.0, 0.3, M_PI)), 1);      // flipped
  EXPECT_EQ(pose_points(flipped, pose_xy_yaw(0.0, 0.0, 0.3, -M_PI)), 1);     // roll -pi = pi
  EXPECT_EQ(pose_points(flipped, pose_xy_yaw(0.0, 0.0, 0.3 + 0.099, M_PI)), 1);
  EXPECT_EQ(pose_points(flipped, pose_xy_yaw(0.0, 0.0, 0.3 + 0.101, M_PI)), 0);
  // Pitch pi with yaw y is the same orientation as roll pi with yaw y + pi.
  EXPECT_EQ(pose_points(flipped, pose_xy_yaw(0.0, 0.0, 0.3 + M_PI, 0.0, M_PI)), 1);
  // And an upright target refuses a flipped part.
  EXPECT_EQ(pose_points(pose_xy_yaw(0.0, 0.0, 0.3), pose_xy_yaw(0.0, 0.0, 0.3, M_PI)), 0);
}

TEST(ScorerPose, TiltIsToleratedWhileTheQuaternionDotHolds) {
  // |q_t . q_p| = cos(angle / 2) >= 0.95: up to 2 acos(0.95) = 0.6351 rad of relative rotation.
  const Pose t = pose_xy_yaw(0.0, 0.0, 0.5);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.0, 0.0, 0.5, 0.1, -0.1)), 1);
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.0, 0.0, 0.5, 0.63, 0.0)), 1);  // cos(0.315) = 0.9508
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.0, 0.0, 0.5, 0.64, 0.0)), 0);  // cos(0.32) = 0.9492
  EXPECT_EQ(pose_points(t, pose_xy_yaw(0.0, 0.0, 0.5, 0.0, -0.64)), 0);
}

TEST(ScorerPose, DotAndYawAreArIacsNumbers) {
  const PoseMiss e = pose_error(pose_xy_yaw(0, 0, 0.0), pose_xy_yaw(0, 0, 0.2, 0.3, 0.0));
  EXPECT_NEAR(e.dot, std::cos(0.1) * std::cos(0.15), 1e-12);  // q = Rz(0.2) Rx(0.3)
  EXPECT_NEAR(e.yaw_error, 0.2, 1e-12);
  EXPECT_NEAR(e.tilt_error, 0.3, 1e-12);
  // ignition's Yaw(): 0 at exact gimbal lock (pitch pi/2), the raw atan2 otherwise.
  Pose g = pose_xy_yaw(0, 0, 0.7, 0.0, M_PI / 2);
  EXPECT_EQ(ariac_yaw(ariac_quaternion(g), ScoreRules::Ariac2019), 0.0);
  EXPECT_NEAR(ariac_yaw(ariac_quaternion(pose_xy_yaw(0, 0, -2.5)), ScoreRules::Ariac2019), -2.5,
              1e-12);
  EXPECT_NEAR(ariac_yaw(ariac_quaternion(pose_xy_yaw(0, 0, 5.0)), ScoreRules::Ariac2019),
              5.0 - 2 * M_PI, 1e-12);
}

TEST(ScorerPose, YawToleranceIsStrictIn2019AndNotIn2017) {
  // 2019: |dyaw| < tol; 2017/2018: a yaw fails only when |dyaw| > tol. Exactly 0.1 apart:
  const Pose t = pose_xy_yaw(0.0, 0.0, 0.0);
  const Pose p = pose_xy_yaw(0.0, 0.0, 0.1);
  ScoreOptions o19, o17;
  o17.rules = ScoreRules::Ariac2017;
  o19.yaw_tolerance = o17.yaw_tolerance = std::abs(ariac_yaw(ariac_quaternion(p), o19.rules));
  EXPECT_FALSE(pose_matches(t, p, o19));
  EXPECT_TRUE(pose_matches(t, p, o17));
}

TEST(ScorerPose, BestAssignmentBeatsGreedy) {
  // Targets A (0, 0) and B (0.04, 0); part p1 at (0.02, 0) fits both, p2 at (-0.01, 0) only A.
  // Greedy (p1 -> A first) matches one; the optimal assignment p1 -> B, p2 -> A matches two.
  orders::Order o;
  o.id = "order_0";
  o.products = {product("gear_part", pose_xy_yaw(0.0, 0.0, 0.0), "A"),
                product("gear_part", pose_xy_yaw(0.04, 0.0, 0.0), "B")};
  const std::vector<TrayPart> parts = {on_tray("gear_part", pose_xy_yaw(0.02, 0.0, 0.0)),
                                       on_tray("gear_part", pose_xy_yaw(-0.01, 0.0, 0.0))};
  EXPECT_EQ(max_pose_matches(o.products, parts), 2);
  Delivery d;
  d.parts = parts;
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.pose, 2);
  EXPECT_EQ(s.total(), 6);
  // Reversed orders give the same answer.
  const std::vector<TrayPart> rev = {parts[1], parts[0]};
  EXPECT_EQ(max_pose_matches(o.products, rev), 2);
  const std::vector<orders::Product> trev = {o.products[1], o.products[0]};
  EXPECT_EQ(max_pose_matches(trev, parts), 2);
}

TEST(ScorerPose, OnePartCannotServeTwoTargets) {
  orders::Order o;
  o.id = "order_0";
  o.products = {product("gear_part", pose_xy_yaw(0.0, 0.0, 0.0)),
                product("gear_part", pose_xy_yaw(0.01, 0.0, 0.0))};
  EXPECT_EQ(max_pose_matches(o.products, {on_tray("gear_part", pose_xy_yaw(0.005, 0, 0))}), 1);
}

TEST(ScorerPose, TypeMustMatchForPosePoints) {
  orders::Order o;
  o.id = "order_0";
  o.products = {product("gear_part", pose_xy_yaw(0.0, 0.0, 0.0))};
  EXPECT_EQ(max_pose_matches(o.products, {on_tray("disk_part", pose_xy_yaw(0, 0, 0))}), 0);
}

TEST(ScorerPose, PoseMissesSayWhichPartAndHowFar) {
  const Pose t = pose_xy_yaw(0.1, -0.05, 0.0);
  const auto o = one_gear(t);
  Delivery d;
  d.parts = {on_tray("gear_part", pose_xy_yaw(0.11, -0.05, 0.7))};  // 1 cm off, turned 0.7 rad
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.misplaced, 1);
  ASSERT_EQ(s.pose_misses.size(), 1u);
  const PoseMiss& m = s.pose_misses[0];
  EXPECT_EQ(m.type, "gear_part");
  EXPECT_NEAR(m.xy_error, 0.01, 1e-9);
  EXPECT_NEAR(m.yaw_error, 0.7, 1e-9);
  EXPECT_NEAR(m.tilt_error, 0.0, 1e-6);
  EXPECT_NEAR(m.target.x(), 0.1, 1e-12);
  EXPECT_NEAR(m.part.x(), 0.11, 1e-12);
  // A matched part is no miss, and a missing part is not misplaced.
  d.parts = {on_tray("gear_part", t)};
  EXPECT_TRUE(score_shipment(o, 0, d).pose_misses.empty());
  d.parts = {};
  EXPECT_TRUE(score_shipment(o, 0, d).pose_misses.empty());
  EXPECT_EQ(to_json(s).at("pose_misses").size(), 1u);
}
