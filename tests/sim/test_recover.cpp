// WorldOptions::recover: a part's bad velocity or acceleration re-seats it instead of ending the
// simulation (forced here by a NaN velocity, the test-only hook).
#include <gtest/gtest.h>

#include <limits>

#include "cell_helpers.hpp"
#include "raekit/sim/world.hpp"

using namespace raekit;
using namespace raekit::sim;

namespace {

struct Fixture : simtest::Final01Cell {
  WorldOptions opts(bool recover) const {
    WorldOptions o = quiet();
    o.recover = recover;
    return o;
  }
};

const Eigen::Vector3d kNaN = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());

}  // namespace

TEST(Recover, WithoutItABadVelocityEndsTheSimulation) {
  Fixture f;
  World w(f.cell.model, f.cell.parts, f.trial, f.opts(false));
  (void)w.run_for(0.5);
  w.debug_set_part_velocity("gear_part_0", kNaN);
  EXPECT_EQ(w.step(), StepStatus::Unstable);
  EXPECT_EQ(w.recoveries(), 0);
  EXPECT_NEAR(w.time(), 0.502, 1e-9);  // the clock stays where it broke
}

TEST(Recover, ABadPartIsReseatedAtRestWhereItWasAndTheRunGoesOn) {
  Fixture f;
  World w(f.cell.model, f.cell.parts, f.trial, f.opts(true));
  (void)w.run_for(0.5);
  const Pose before = w.part_pose("gear_part_0");
  w.debug_set_part_velocity("gear_part_0", kNaN);
  EXPECT_EQ(w.step(), StepStatus::Ok);
  EXPECT_EQ(w.recoveries(), 1);
  ASSERT_FALSE(w.warnings().empty());
  const std::string& msg = w.warnings().back();
  EXPECT_NE(msg.find("bad velocity of gear_part_0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("re-seated at rest where it was"), std::string::npos) << msg;
  EXPECT_NEAR(w.time(), 0.51, 1e-9);
  // It rests where it was (a period of settling moves it by micrometres, not more).
  (void)w.run_for(1.0);
  EXPECT_LT((w.part_pose("gear_part_0").xyz - before.xyz).norm(), 1e-3);
  EXPECT_EQ(w.recoveries(), 1);
}
