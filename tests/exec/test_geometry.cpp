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
