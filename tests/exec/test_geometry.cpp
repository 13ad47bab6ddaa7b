#include <gtest/gtest.h>

#include "exec_helpers.hpp"
#include "raekit/exec/geometry.hpp"

using namespace raekit;
using namespace raekit::exec;

TEST(ExecGeometry, SegmentDistance) {
  using V = Eigen::Vector3d;
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(1, 1, 0)), 1.0, 1e-12);
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(1, 0, 0), V(0.5, -1, 1), V(0.5, 1, 1)), 1.0, 1e-12);
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(1, 0, 0), V(2, 0, 0), V(3, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(0, 0, 0), V(3, 4, 0), V(3, 4, 0)), 5.0, 1e-12);
  EXPECT_NEAR(segment_distance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0), V(0, 1, 0)), 0.0, 1e-12);
}

TEST(ExecGeometry, ArmClearanceShrinksAsTheRailsApproach) {
  const auto& cell = exectest::Cell::shared_cell();
  const ArmGeoms g(cell.model.get());
  const motion::ArmKinematics k0(0), k1(1);
  motion::ArmConfig a = k0.home(), b = k1.home();
  const double at_home = g.clearance(a, b);
  // Bases 1.84 m apart, arms folded above them: clearance well below 1.84 but large.
  EXPECT_GT(at_home, 0.8);
  EXPECT_LT(at_home, 1.84);
  double last = at_home;
  for (double r = 0.2; r <= 1.0; r += 0.2) {
    a[0] = -r;
    b[0] = r;
    const double c = g.clearance(a, b);
    EXPECT_LT(c, last) << r;
    // Each rail moves its arm rigidly by r: the clearance shrinks by at most 2 r.
    EXPECT_GE(c, at_home - 2 * r - 1e-9) << r;
    last = c;
  }
  EXPECT_LT(last, 0.0) << "bases 0.16 m apart overlap";
}

TEST(ExecGeometry, HeldPartsCountInTheClearanceOfArmsSideBySide) {
  // Both cups down 0.30 m apart over the middle bins: the links stay apart, the parts under the
  // cups (spheres of radius 0.16 on the TCP axis) overlap by 0.02 m.
  const auto& cell = exectest::Cell::shared_cell();
  const ArmGeoms g(cell.model.get());
  const motion::ArmKinematics k0(0), k1(1);
  const Eigen::Vector3d p0(-0.3, 0.15, 0.85), p1(-0.3, -0.15, 0.85);
  const auto ik0 = k0.solve_ik(motion::top_down_tcp_pose(p0), k0.home());
  const auto ik1 = k1.solve_ik(motion::top_down_tcp_pose(p1), k1.home());
  ASSERT_TRUE(ik0.ok());
  ASSERT_TRUE(ik1.ok());
  const double bare = g.clearance(ik0.q, ik1.q);
  EXPECT_GT(bare, 0.0);
  const double r = 0.16, offset = 0.036;
  // Spheres centred `offset` below each TCP (top-down: TCP z is world -z), 0.30 m apart.
  const double spheres = 0.30 - 2 * r;
  EXPECT_NEAR(g.clearance(ik0.q, ik1.q, {{{offset, r}, {offset, r}}}), std::min(bare, spheres),
              1e-6);
  // One held part: its sphere against the other arm's links and cup; never more than bare.
  const double one = g.clearance(ik0.q, ik1.q, {{{offset, r}, {}}});
  EXPECT_LE(one, bare);
  EXPECT_LT(one, 0.30 - r);  // the other cup's capsule has a radius
  EXPECT_GT(one, spheres);
  // No held part (radius 0) is the bare clearance.
  EXPECT_DOUBLE_EQ(g.clearance(ik0.q, ik1.q, {}), bare);
}
