#include <gtest/gtest.h>

#include "raekit/motion/pick_place.hpp"
#include "raekit/motion/stand_in_cell.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

using namespace raekit;
using namespace raekit::motion;
namespace L = raekit::sim::layout;

namespace {

void expect_continuous(const PickPlacePlan& p, const ArmConfig& start) {
  ArmConfig at = start;
  for (const auto& s : p.segments) {
    EXPECT_LT((s.trajectory.sample(0).q - at).norm(), 1e-9) << to_string(s.kind);
    at = s.trajectory.sample(s.trajectory.duration()).q;
  }
  EXPECT_LT((at - p.end).norm(), 1e-9);
}

}  // namespace

TEST(PickPlace, PickFromABinThenPlaceOnTheTray) {
  auto m = sim::compile_mjcf(stand_in_cell_mjcf(), "cell.xml");
  auto cm = std::make_shared<const CollisionModel>(m.get());
  MotionPlanner planner(cm);
  const auto& kin = cm->kinematics(0);
  WorldCollisionState w;
  w.other_arm = cm->kinematics(1).home();
  const ArmConfig home = kin.home();
  // A part's top 3 cm above the floor of bin 4.
  const auto grasp = top_down_tcp_pose({L::kBinX + 0.1, L::kBinY[3], L::kBinFloorZ + 0.03}, 0.4);
  const auto pick = plan_pick(planner, 0, home, grasp, w);
  ASSERT_TRUE(pick.ok()) << pick.message;
  ASSERT_EQ(pick.segments.size(), 3u);
  EXPECT_EQ(pick.segments[0].kind, MotionSegment::Kind::Transit);
  EXPECT_EQ(pick.segments[1].kind, MotionSegment::Kind::Approach);
  EXPECT_EQ(pick.segments[2].kind, MotionSegment::Kind::Retreat);
  EXPECT_LT(pose_error(kin.tcp_pose(pick.grasp), grasp), 1e-6);
  EXPECT_LT(pose_error(kin.tcp_pose(pick.end), offset_world(grasp, {0, 0, 0.1})), 1e-6);
  expect_continuous(pick, home);
  EXPECT_GT(pick.duration(), 0.5);
  // Holding a 6 cm cube, place it 2 cm above agv1's tray, 0.2 m towards the rails.
  w.held = HeldObject{Shape::box({0.03, 0.03, 0.03}),
                      Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.03))};
  const Eigen::Vector3d tray = L::tray_origin(1);
  const auto drop = top_down_tcp_pose(tray + Eigen::Vector3d(0, -0.2, 0.08), 0);
  const auto place = plan_place(planner, 0, pick.end, drop, w);
  ASSERT_TRUE(place.ok()) << place.message;
  expect_continuous(place, pick.end);
  EXPECT_LT(pose_error(kin.tcp_pose(place.grasp), drop), 1e-6);
  // Inside the tray: the approach collides for every candidate.
  const auto bad = plan_place(planner, 0, pick.end, offset_world(drop, {0, 0, -0.1}), w);
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(bad.segments.empty());
  // Out of reach: arm1 at agv2's tray.
  const auto far = top_down_tcp_pose(L::tray_origin(2) + Eigen::Vector3d(0, 0, 0.15));
  EXPECT_EQ(plan_pick(planner, 0, home, far, {}).status, PlanStatus::Unreachable);
  EXPECT_THROW((void)plan_pick(planner, 0, home, grasp, w), std::invalid_argument);  // holding
}
