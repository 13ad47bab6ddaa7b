#include <gtest/gtest.h>

#include <limits>

#include "raekit/motion/planner.hpp"
#include "raekit/motion/stand_in_cell.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

using namespace raekit;
using namespace raekit::motion;
namespace L = raekit::sim::layout;

namespace {

// A tall wall between bins 4 and 5 (x from -0.62 to 0.02, y 0.77, up to z 1.6): arm1 moving the
// cup from above bin 4 to above bin 5 must go around it.
std::shared_ptr<const CollisionModel> wall_model() {
  static auto cm = [] {
    StandInCellOptions o;
    o.extra_worldbody =
        R"(<body name="wall"><geom name="wall" type="box" pos="-0.3 0.766 1.2" size="0.32 0.01 0.4"/></body>)";
    static auto m = sim::compile_mjcf(stand_in_cell_mjcf(o), "wall.xml");
    return std::make_shared<const CollisionModel>(m.get());
  }();
  return cm;
}

// A wall across the whole cell at y = 1.07 (not touching the belt or bins): arm1 cannot move its
// base across it, so a goal beyond it is enclosed (disconnected from the start).
std::shared_ptr<const CollisionModel> split_model() {
  static auto cm = [] {
    StandInCellOptions o;
    o.extra_worldbody =
        R"(<body name="split"><geom name="split" type="box" pos="0.3 1.07 1.3" size="0.8 0.01 0.45"/></body>)";
    static auto m = sim::compile_mjcf(stand_in_cell_mjcf(o), "split.xml");
    return std::make_shared<const CollisionModel>(m.get());
  }();
  return cm;
}

ArmConfig free_ik(const CollisionModel& cm, int arm, const Eigen::Isometry3d& T, double rail) {
  ArmConfig seed = cm.kinematics(arm).home();
  seed[0] = rail;
  IkOptions o;
  o.fix_rail = true;
  const auto r = cm.kinematics(arm).solve_ik(T, seed, o);
  EXPECT_TRUE(r.ok());
  for (const auto& q : r.solutions)
    if (!cm.in_collision(arm, q)) return q;
  ADD_FAILURE() << "no collision-free IK solution";
  return seed;
}

/// Re-check every segment at 1 mm of rail and 0.005 rad of joint motion.
void expect_dense_free(const CollisionModel& cm, int arm, const std::vector<ArmConfig>& path,
                       const WorldCollisionState& w) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    const ArmConfig d = path[k] - path[k - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(
                                  std::abs(d[0]) / 0.001, d.tail<6>().cwiseAbs().maxCoeff() / 0.005))));
    for (int j = 0; j <= n; ++j) {
      const ArmConfig q = path[k - 1] + d * (static_cast<double>(j) / n);
      const auto rep = cm.check(arm, q, w);
      ASSERT_FALSE(rep.collision) << "segment " << k << " step " << j << ": " << rep.first << " x "
                                  << rep.second;
    }
  }
}

struct WallQuery {
  ArmConfig start, goal;
};
WallQuery wall_query() {
  auto cm = wall_model();
  const double z = L::kBinFloorZ + 0.25;
  return {free_ik(*cm, 0, top_down_tcp_pose({L::kBinX, L::kBinY[3], z}), 0),
          free_ik(*cm, 0, top_down_tcp_pose({L::kBinX, L::kBinY[4], z}), 0)};
}

}  // namespace

namespace {
/// The platform's options (exec/platform.cpp): the iteration bound decides, the wall-clock cap
/// of 30 s is a safety net. With the default 1 s cap these wall queries failed under ASan's
/// slowdown, so their outcome depended on the machine's speed.
PlannerOptions platform_like() {
  PlannerOptions o;
  o.time_limit = 30.0;
  return o;
}
}  // namespace

TEST(Planner, PathAroundAnObstacleIsCollisionFreeWhenCheckedDensely) {
  auto cm = wall_model();
  MotionPlanner planner(cm, platform_like());
  const auto wq = wall_query();
  WorldCollisionState w;
  w.other_arm = cm->kinematics(1).home();
  // The straight joint-space motion goes through the wall.
  EXPECT_FALSE(planner.motion_valid(0, wq.start, wq.goal, w));
  PlanRequest req{0, wq.start, wq.goal, w, std::nullopt};
  const auto res = planner.plan(req);
  ASSERT_EQ(res.status, PlanStatus::Success) << res.message;
  ASSERT_GE(res.path.size(), 3u);
  EXPECT_EQ(res.path.front(), wq.start);
  EXPECT_EQ(res.path.back(), wq.goal);
  EXPECT_GT(res.iterations, 0u);
  EXPECT_LT(res.iterations, planner.options().max_iterations);
  expect_dense_free(*cm, 0, res.path, w);
  for (const auto& q : res.path) EXPECT_TRUE(cm->kinematics(0).limits().contains(q));
}

TEST(Planner, DeterministicForASeed) {
  auto cm = wall_model();
  MotionPlanner planner(cm, platform_like());
  const auto wq = wall_query();
  PlanRequest req{0, wq.start, wq.goal, {}, std::nullopt};
  const auto a = planner.plan(req);
  const auto b = planner.plan(req);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]);
}

TEST(Planner, InvalidStartAndGoal) {
  auto cm = wall_model();
  MotionPlanner planner(cm);
  const auto wq = wall_query();
  ArmConfig folded = wq.goal;
  folded[3] = M_PI - 0.01;  // self-collision
  ASSERT_TRUE(cm->in_collision(0, folded));
  auto r = planner.plan({0, wq.start, folded, {}, std::nullopt});
  EXPECT_EQ(r.status, PlanStatus::InvalidGoal);
  EXPECT_LT(r.planning_time, 1e-9);  // rejected before planning
  r = planner.plan({0, folded, wq.goal, {}, std::nullopt});
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  ArmConfig out = wq.goal;
  out[0] = 5;  // beyond the rail
  EXPECT_EQ(planner.plan({0, wq.start, out, {}, std::nullopt}).status, PlanStatus::InvalidGoal);
  // A pose whose every IK solution is in collision (the cup inside the belt).
  const auto p = planner.plan_to_pose(0, wq.start,
                                      top_down_tcp_pose({L::kBeltX, 0.92, L::kBeltTopZ - 0.05}));
  EXPECT_EQ(p.status, PlanStatus::InvalidGoal);
  EXPECT_EQ(planner.plan_to_pose(0, wq.start, top_down_tcp_pose({4, 0.9, 1})).status,
            PlanStatus::Unreachable);
}

namespace {
/// A goal the wall makes unreachable: the planner searches until its budget is spent.
PlanRequest enclosed_query(const CollisionModel& cm) {
  ArmConfig start = cm.kinematics(0).home(), goal = start;
  start[0] = -0.5;  // base y 0.42
  goal[0] = 0.8;    // base y 1.72, beyond the wall
  return {0, start, goal, {}, std::nullopt};
}
}  // namespace

// The budget is iterations, not seconds: an unreachable goal ends after exactly max_iterations
// evaluations of the termination condition, the same ones on every run whatever the load.
TEST(Planner, EnclosedGoalStopsAtTheIterationBound) {
  auto cm = split_model();
  PlannerOptions o;
  o.max_iterations = 300;
  o.time_limit = 600.0;  // the safety cap out of reach
  MotionPlanner planner(cm, o);
  const PlanRequest q = enclosed_query(*cm);
  ASSERT_FALSE(cm->in_collision(0, q.start));
  ASSERT_FALSE(cm->in_collision(0, q.goal));
  const auto r = planner.plan(q);
  EXPECT_EQ(r.status, PlanStatus::Timeout) << r.message;
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.iterations, 300u);
  EXPECT_NE(r.message.find("after 300 iterations"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("safety cap"), std::string::npos) << r.message;
  o.max_iterations = 600;
  EXPECT_EQ(MotionPlanner(cm, o).plan(q).iterations, 600u);
}

// The wall clock only guards against a pathological query, and says so when it stopped one.
TEST(Planner, TheSafetyCapSaysItStoppedTheSearch) {
  auto cm = split_model();
  PlannerOptions o;
  o.max_iterations = std::numeric_limits<std::size_t>::max() / 2;
  o.time_limit = 0.05;
  const auto r = MotionPlanner(cm, o).plan(enclosed_query(*cm));
  EXPECT_EQ(r.status, PlanStatus::Timeout) << r.message;
  EXPECT_NE(r.message.find("the safety cap"), std::string::npos) << r.message;
}

TEST(Planner, RegistryAndOptions) {
  const auto names = PlannerRegistry::instance().names();
  for (const char* n : {"RRTConnect", "RRT", "PRM", "RRTstar", "BITstar", "KPIECE1"})
    EXPECT_TRUE(PlannerRegistry::instance().has(n)) << n;
  EXPECT_GE(names.size(), 6u);
  PlannerOptions bad;
  bad.planner = "Nope";
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  EXPECT_THROW(MotionPlanner(wall_model(), bad), std::invalid_argument);
  bad = {};
  bad.time_limit = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = {};
  bad.max_iterations = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = {};
  bad.seed = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  EXPECT_THROW(MotionPlanner(nullptr), std::invalid_argument);
  // The motion validator's resolution: no point moves more than 5 mm between checks.
  MotionPlanner planner(wall_model());
  ArmConfig a = ArmConfig::Zero(), b = a;
  b[1] = 1.0;  // 1 rad of the shoulder pan: points up to ~1.7 m out move 1.7 m
  EXPECT_GE(planner.motion_steps(a, b, {}), 300);
  EXPECT_GE(max_point_displacement(a, b), 1.5);
}

TEST(Planner, DirectMotionWhenTheStraightLineIsFree) {
  auto cm = wall_model();
  MotionPlanner planner(cm);
  const ArmConfig a = cm->kinematics(0).home();
  ArmConfig b = a;
  b[1] += 0.3;
  b[0] += 0.2;
  const auto r = planner.plan({0, a, b, {}, std::nullopt});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.direct);
  EXPECT_EQ(r.path.size(), 2u);
  PlannerOptions o;
  o.try_direct = false;
  const auto r2 = planner.plan({0, a, b, {}, std::nullopt}, o);
  ASSERT_TRUE(r2.ok());
  EXPECT_FALSE(r2.direct);
  expect_dense_free(*cm, 0, r2.path, {});
}

TEST(PlannerSlow, EveryNamedPlannerSolvesTheWallQuery) {
  auto cm = wall_model();
  const auto wq = wall_query();
  for (const char* name : {"RRTConnect", "RRT", "PRM", "RRTstar", "BITstar", "KPIECE1"}) {
    PlannerOptions o;
    o.planner = name;
    o.time_limit = 5.0;
    o.max_iterations = 10'000'000;  // PRM, BITstar and KPIECE1 count theirs differently
    MotionPlanner planner(cm, o);
    const auto r = planner.plan({0, wq.start, wq.goal, {}, std::nullopt});
    EXPECT_EQ(r.status, PlanStatus::Success) << name << ": " << r.message;
    if (r.ok()) expect_dense_free(*cm, 0, r.path, {});
  }
}
