#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "raekit/motion/collision.hpp"
#include "raekit/motion/stand_in_cell.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

using namespace raekit;
using namespace raekit::motion;
namespace L = raekit::sim::layout;

namespace {

// Extras near arm1 (base (0.3, 0.92, 0.9)), off its path to the belt: a mesh cube welded to the
// world, a box on a slide joint (not static unless listed), and a free part.
StandInCellOptions cell_with_extras() {
  StandInCellOptions o;
  o.extra_assets =
      R"(<mesh name="cube" vertex="-0.1 -0.1 -0.1 0.1 -0.1 -0.1 -0.1 0.1 -0.1 0.1 0.1 -0.1 )"
      R"(-0.1 -0.1 0.1 0.1 -0.1 0.1 -0.1 0.1 0.1 0.1 0.1 0.1"/>)";
  o.extra_worldbody =
      R"(<body name="meshbox" pos="0.75 1.75 1.1"><geom name="meshgeom" type="mesh" mesh="cube"/></body>)"
      R"(<body name="cart" pos="0.75 0.15 1.1"><joint name="cart_slide" type="slide" axis="1 0 0"/>)"
      R"(<geom name="cartgeom" type="box" size="0.1 0.1 0.1"/></body>)"
      R"(<body name="part_a" pos="-0.1 0.5 1.2"><freejoint/><geom name="part_a_geom" type="box" )"
      R"(size="0.05 0.05 0.05"/></body>)";
  return o;
}

struct CellFixture : ::testing::Test {
  static void SetUpTestSuite() {
    model = sim::compile_mjcf(stand_in_cell_mjcf(cell_with_extras()), "cell.xml");
    cm = std::make_unique<CollisionModel>(model.get());
  }
  static void TearDownTestSuite() {
    cm.reset();
    model.reset();
  }
  static inline sim::ModelPtr model;
  static inline std::unique_ptr<CollisionModel> cm;

  /// All IK solutions putting the TCP top-down at p (rail fixed at 0), nearest home first.
  static std::vector<ArmConfig> all_at(int arm, const Eigen::Vector3d& p) {
    const auto& kin = cm->kinematics(arm);
    IkOptions o;
    o.fix_rail = true;
    auto r = kin.solve_ik(top_down_tcp_pose(p), kin.home(), o);
    EXPECT_TRUE(r.ok()) << p.transpose();
    return r.solutions;
  }
  /// The first of them free of collisions with the static world (else the first one).
  static ArmConfig at(int arm, const Eigen::Vector3d& p) {
    const auto all = all_at(arm, p);
    for (const auto& q : all)
      if (!cm->in_collision(arm, q)) return q;
    return all.empty() ? ArmConfig::Zero() : all.front();
  }
};

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

TEST_F(CellFixture, StaticWorldComesFromTheModel) {
  const auto names = cm->static_object_names();
  for (const char* n : {"floor", "rail", "belt", "bin1_floor", "bin6_wall_e", "agv1_tray",
                        "agv2_tray", "meshgeom"})
    EXPECT_TRUE(contains(names, n)) << n;
  EXPECT_FALSE(contains(names, "cartgeom"));    // on a joint, not listed as static
  EXPECT_FALSE(contains(names, "part_a_geom"));  // a free body
  EXPECT_FALSE(contains(names, "arm1_cup"));
  EXPECT_EQ(cm->num_arm_geoms(0), 8u);  // carriage, 6 links, cup (not its contact pads)
  EXPECT_FALSE(cm->self_pairs(0).empty());
  // Joint limits come from the model's ranges.
  const auto lim = joint_limits_from_model(model.get(), 1);
  EXPECT_DOUBLE_EQ(lim.upper[0], 1.18);
  EXPECT_DOUBLE_EQ(lim.lower[3], -3.1416);
  EXPECT_DOUBLE_EQ(cm->kinematics(1).limits().upper[1], 6.2832);
}

TEST_F(CellFixture, HomeIsFreeAndBothArmsCoexist) {
  for (int arm = 0; arm < 2; ++arm) {
    WorldCollisionState s;
    s.other_arm = cm->kinematics(1 - arm).home();
    const auto rep = cm->check(arm, cm->kinematics(arm).home(), s);
    EXPECT_FALSE(rep.collision) << rep.first << " x " << rep.second;
    EXPECT_GT(cm->distance(arm, cm->kinematics(arm).home(), s), 0.01);  // link1 over the rail
  }
}

TEST_F(CellFixture, ArmIntoTheBeltCollidesAndDistanceIsMetric) {
  const Eigen::Vector3d above(L::kBeltX, L::kArmBaseY[0], L::kBeltTopZ + 0.2);
  const ArmConfig q = at(0, above);
  const auto r0 = cm->check(0, q);
  EXPECT_FALSE(r0.collision) << r0.first << " x " << r0.second << " q " << q.transpose();
  // Link 1 hovers 15 mm over the rail at any q (the nearest object): ignoring link 1 against the
  // world, the cup face is the lowest point: 0.2 above the belt, minus the padding.
  EXPECT_NEAR(cm->distance(0, q), 0.015, 1e-4);
  CollisionOptions o;
  o.world_ignored_arm_bodies = {"base", "link1"};
  CollisionModel no_link1(model.get(), nullptr, o);
  EXPECT_NEAR(no_link1.distance(0, q), 0.2 - o.padding, 1e-4);
  // The cup 5 cm inside the belt: every IK solution collides, with the belt.
  const auto low = all_at(0, above - Eigen::Vector3d(0, 0, 0.25));
  ASSERT_FALSE(low.empty());
  for (const auto& ql : low) {
    const auto rep = cm->check(0, ql);
    EXPECT_TRUE(rep.collision);
    EXPECT_EQ(cm->distance(0, ql), 0.0);
  }
  const auto rep = cm->check(0, at(0, above - Eigen::Vector3d(0, 0, 0.25)));
  EXPECT_TRUE(rep.first == "belt" || rep.second == "belt") << rep.first << " x " << rep.second;
}

TEST_F(CellFixture, HeldPartCollides) {
  const ArmConfig q = at(0, {L::kBeltX, L::kArmBaseY[0], L::kBeltTopZ + 0.08});
  EXPECT_FALSE(cm->in_collision(0, q));
  WorldCollisionState s;
  // A 0.12 cube under the cup (its top face on the cup face).
  HeldObject h{Shape::box({0.06, 0.06, 0.06}), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.06))};
  s.held = h;
  EXPECT_TRUE(cm->in_collision(0, q, s));
  s.held->shape = Shape::cylinder(0.03, 0.02);
  s.held->tcp_T_object = Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.02));
  EXPECT_FALSE(cm->in_collision(0, q, s));
}

TEST_F(CellFixture, OtherArmAtTheSameBaseCollides) {
  // arm1 at rail -1.18 and arm2 at rail +0.66 share the base y = -0.26.
  ArmConfig q1 = cm->kinematics(0).home();
  q1[0] = -1.18;
  ArmConfig q2 = q1;
  q2[0] = L::kArmBaseY[0] - 1.18 - L::kArmBaseY[1];
  EXPECT_NEAR(cm->kinematics(1).base_position(q2[0]).y(), -0.26, 1e-12);
  EXPECT_FALSE(cm->in_collision(0, q1));  // alone
  WorldCollisionState s;
  s.other_arm = q2;
  EXPECT_TRUE(cm->in_collision(0, q1, s));
  EXPECT_TRUE(cm->in_collision(1, q2, WorldCollisionState{q1, {}, {}, {}}));
  // Far apart again.
  s.other_arm = cm->kinematics(1).home();
  EXPECT_FALSE(cm->in_collision(0, q1, s));
}

TEST_F(CellFixture, SelfCollisionOfNonAdjacentLinks) {
  ArmConfig q = cm->kinematics(0).home();
  q[3] = M_PI - 0.01;  // elbow folded: the wrist comes back to the shoulder
  const auto rep = cm->check(0, q);
  EXPECT_TRUE(rep.collision);
  // The arms-only model has nothing but self-collision.
  StandInCellOptions o;
  o.with_cell = false;
  auto m = sim::compile_mjcf(stand_in_cell_mjcf(o), "arms.xml");
  CollisionModel arms_only(m.get());
  EXPECT_TRUE(arms_only.in_collision(0, q));
  EXPECT_FALSE(arms_only.in_collision(0, cm->kinematics(0).home()));
  std::mt19937 rng(5);
  int hits = 0;
  const auto& lim = arms_only.kinematics(1).limits();
  for (int n = 0; n < 500; ++n) {
    ArmConfig r;
    for (int i = 0; i < kDof; ++i) r[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
    hits += arms_only.in_collision(1, r);
  }
  EXPECT_GT(hits, 10);   // some random configurations fold onto themselves
  EXPECT_LT(hits, 400);  // but most do not
}

TEST_F(CellFixture, MeshGeomStaticBodiesAndFreeParts) {
  const ArmConfig in_mesh = at(0, {0.75, 1.75, 1.1});
  const auto rep = cm->check(0, in_mesh);
  EXPECT_TRUE(rep.collision);
  EXPECT_TRUE(rep.first == "meshgeom" || rep.second == "meshgeom") << rep.first << rep.second;
  // The cart is on a joint: ignored unless listed as static.
  const ArmConfig in_cart = at(0, {0.75, 0.15, 1.1});
  EXPECT_FALSE(cm->in_collision(0, in_cart));
  CollisionOptions so;
  so.static_bodies = {"cart"};
  CollisionModel with_cart(model.get(), nullptr, so);
  EXPECT_TRUE(with_cart.in_collision(0, in_cart));
  so.static_bodies = {"nope"};
  EXPECT_THROW(CollisionModel(model.get(), nullptr, so), std::invalid_argument);
  // Free parts only as obstacles.
  auto d = sim::make_data(model.get());
  const auto obs = free_body_obstacles(model.get(), d.get());
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].name, "part_a_geom");
  const ArmConfig in_part = at(0, {-0.1, 0.5, 1.2});
  EXPECT_FALSE(cm->in_collision(0, in_part));
  WorldCollisionState s;
  s.obstacles = obs;
  EXPECT_TRUE(cm->in_collision(0, in_part, s));
  EXPECT_EQ(cm->distance(0, in_part, s), 0.0);
}

TEST(Collision, MeshFromFileViaAssimp) {
  const auto path = std::filesystem::temp_directory_path() / "raekit_motion_tetra.obj";
  {
    std::ofstream f(path);
    f << "v 0 0 0\nv 0.2 0 0\nv 0 0.2 0\nv 0 0 0.2\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  const Shape s = Shape::mesh_from_file(path.string());
  EXPECT_EQ(s.type(), Shape::Type::Mesh);
  fcl::CollisionObjectd a(s.geometry(), Eigen::Isometry3d::Identity());
  const Shape ball = Shape::sphere(0.02);
  fcl::CollisionObjectd near_face(ball.geometry(), Eigen::Isometry3d(Eigen::Translation3d(0.05, 0.05, 0.01)));
  fcl::CollisionObjectd far(ball.geometry(), Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.3, 0.3)));
  fcl::CollisionRequestd req;
  fcl::CollisionResultd r1, r2;
  EXPECT_GT(fcl::collide(&a, &near_face, req, r1), 0u);
  EXPECT_EQ(fcl::collide(&a, &far, req, r2), 0u);
  EXPECT_THROW((void)Shape::mesh_from_file("/nonexistent/x.stl"), std::runtime_error);
  std::filesystem::remove(path);
}
