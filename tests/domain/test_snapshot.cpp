// snapshot_of: what of the belief a rollout's belief world is built from (belt prior, drops).
#include <gtest/gtest.h>

#include "domain/helpers.hpp"
#include "raekit/domain/rollout.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::at;
using raekit::domain::testing::in_bin;
using raekit::domain::testing::report;
namespace L = raekit::sim::layout;

TEST(Snapshot, ExpectedArrivalsAreRelativeToNowWithinTheHorizon) {
  Belief b;
  for (double t : {10.0, 22.0, 34.0}) {  // arrivals 7, 19, 31: next 43, 55, 67, ...
    b.set_time(t);
    b.observe({report("logical_camera_belt", t,
                      {{"gear_part", at(L::kBeltX + 0.1, 3.4, L::kBeltTopZ)}})});
  }
  b.set_time(40.0);
  const sim::BeliefSnapshot s = snapshot_of(b, 20.0);
  ASSERT_EQ(s.arrivals.size(), 2u);
  EXPECT_EQ(s.arrivals[0].type, "gear_part");
  EXPECT_NEAR(s.arrivals[0].mean_s, 3.0, 1e-9);
  EXPECT_NEAR(s.arrivals[1].mean_s, 15.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.arrivals[0].sd_s, BeliefOptions{}.arrival_sd_min);
  EXPECT_NEAR(s.arrivals[0].pose.xyz.x(), 0.1, 1e-9) << "across the belt as last seen";
  EXPECT_EQ(s.parts.size(), 3u) << "the three gears still on the belt";
}

TEST(Snapshot, OnlyUnrefutedDropsAreSuspected) {
  Belief b;
  const Eigen::Vector3d spot(0.5, 1.0, 1.2);
  const int id = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  b.set_arm(1, true, {}, spot);
  b.mark_held(1, id);
  ASSERT_TRUE(b.set_arm(1, false, {}, spot));
  sim::BeliefSnapshot s = snapshot_of(b);
  ASSERT_EQ(s.drops.size(), 1u);
  EXPECT_EQ(s.drops[0].type, "gear_part");
  EXPECT_EQ(s.drops[0].at, spot);
  // Another gear carried through the spot: refuted, no longer suspected.
  const int other = b.add_part("gear_part", in_bin(5, 0.1), Where::Bin, 5);
  b.set_time(5.0);
  b.set_arm(1, true, {}, spot + Eigen::Vector3d(0, 0, 0.5));
  b.mark_held(1, other);
  b.set_arm(1, true, {}, spot);
  EXPECT_TRUE(snapshot_of(b).drops.empty());
}
