// The belief's belt prior (learned from belt sightings) and its drop sightings.
#include <gtest/gtest.h>

#include <cmath>

#include "domain/helpers.hpp"
#include "raekit/domain/belief.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::at;
using raekit::domain::testing::in_bin;
using raekit::domain::testing::report;
namespace L = raekit::sim::layout;

namespace {

/// The belt camera's report of one gear `dy` metres downstream of y = 3.4 at time `t`.
sim::SensorReport gear_on_belt(double t, double dy = 0.0, double x = 0.0) {
  return report("logical_camera_belt", t,
                {{"gear_part", at(L::kBeltX + x, 3.4 - dy, L::kBeltTopZ)}});
}

/// Sees a gear first at y = 3.4 at each time in `times` (each arrived 3 s before at 0.2 m/s).
Belief belief_with_gears(std::initializer_list<double> times) {
  Belief b;
  for (double t : times) {
    b.set_time(t);
    b.observe({gear_on_belt(t)});
  }
  return b;
}

}  // namespace

TEST(BeltPrior, ASightingIsMovedBackToTheBeltStart) {
  Belief b = belief_with_gears({10.0});
  ASSERT_EQ(b.belt_sightings().size(), 1u);
  EXPECT_NEAR(b.belt_sightings()[0].arrival, 7.0, 1e-9) << "0.6 m from the start at 0.2 m/s";
  EXPECT_EQ(b.belt_sightings()[0].type, "gear_part");
  EXPECT_NEAR(b.belt_sightings()[0].pose.xyz.y(), 0.0, 1e-12);
  // Re-seen downstream a second later: the same part, no new sighting.
  b.set_time(11.0);
  b.observe({gear_on_belt(11.0, 0.2)});
  EXPECT_EQ(b.belt_sightings().size(), 1u);
  EXPECT_TRUE(b.belt_prior(0.0, 100.0).empty()) << "one sighting: no period to go by";
}

TEST(BeltPrior, ARegularStreamIsExtrapolated) {
  Belief b = belief_with_gears({10.0, 22.0, 34.0});  // arrivals 7, 19, 31
  b.set_time(35.0);
  const auto prior = b.belt_prior(35.0, 70.0);
  ASSERT_EQ(prior.size(), 3u);
  EXPECT_NEAR(prior[0].mean, 43.0, 1e-9);
  EXPECT_NEAR(prior[1].mean, 55.0, 1e-9);
  EXPECT_NEAR(prior[2].mean, 67.0, 1e-9);
  EXPECT_DOUBLE_EQ(prior[0].sd, BeliefOptions{}.arrival_sd_min) << "a perfect fit: the floor";
  EXPECT_EQ(prior[0].type, "gear_part");
}

TEST(BeltPrior, JitterWidensTheSpread) {
  Belief b = belief_with_gears({10.0, 25.0, 34.0, 49.0});  // residuals +-1.5 around 12.6 s
  b.set_time(50.0);
  const auto prior = b.belt_prior(50.0, 80.0);
  ASSERT_FALSE(prior.empty());
  EXPECT_GT(prior[0].sd, 1.5);
  EXPECT_GT(prior[0].mean, 50.0);
  // Two sightings only: a quarter of the period.
  Belief two = belief_with_gears({10.0, 30.0});
  const auto p2 = two.belt_prior(30.0, 60.0);
  ASSERT_FALSE(p2.empty());
  EXPECT_NEAR(p2[0].mean, 47.0, 1e-9);
  EXPECT_NEAR(p2[0].sd, 5.0, 1e-9);
}

TEST(BeltPrior, AMissedArrivalEndsTheStream) {
  Belief b = belief_with_gears({10.0, 22.0, 34.0});  // next expected 43, seen about 48
  b.set_time(50.0);
  EXPECT_FALSE(b.belt_prior(50.0, 80.0).empty()) << "43 + 2 sd + 5 s = 50: not missed yet";
  b.set_time(60.0);
  EXPECT_TRUE(b.belt_prior(60.0, 90.0).empty()) << "43 s came and went without a gear";
}

TEST(BeltPrior, ALateArrivalIsStillExpectedWithinTwoSd) {
  Belief b = belief_with_gears({10.0, 22.0, 34.0});
  b.set_time(44.0);
  const auto prior = b.belt_prior(44.0, 50.0);
  ASSERT_EQ(prior.size(), 1u);
  EXPECT_NEAR(prior[0].mean, 43.0, 1e-9) << "1 s overdue, 2 sd = 2 s: still to come";
}

TEST(DropSightings, ADropIsRecordedAndACarryThroughItsSpotRefutesIt) {
  Belief b;
  const int id = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  const Eigen::Vector3d spot(0.5, 1.0, 1.2);
  b.set_time(5.0);
  b.set_arm(1, true, {}, spot);
  b.mark_held(1, id);
  ASSERT_TRUE(b.set_arm(1, false, {}, spot));
  ASSERT_EQ(b.drop_sightings().size(), 1u);
  EXPECT_EQ(b.drop_sightings()[0].type, "gear_part");
  EXPECT_DOUBLE_EQ(b.drop_sightings()[0].time, 5.0);
  EXPECT_FALSE(b.drop_sightings()[0].refuted);
  // A disk carried through it: not that type, no evidence.
  const int disk = b.add_part("disk_part", in_bin(5, 0.1), Where::Bin, 5);
  b.set_time(8.0);
  b.set_arm(1, true, {}, spot + Eigen::Vector3d(0, 0, 0.3));
  b.mark_held(1, disk);
  b.set_arm(1, true, {}, spot);
  EXPECT_FALSE(b.drop_sightings()[0].refuted);
  b.arm(1).releasing = true;
  b.set_arm(1, false, {}, spot);
  b.mark_released(1, at(L::kAgvX, L::kAgvY[0], L::kTrayZ));
  // A gear carried 0.1 m from the spot: refuted.
  const int gear = b.add_part("gear_part", in_bin(5, -0.1), Where::Bin, 5);
  b.set_time(12.0);
  b.set_arm(1, true, {}, spot + Eigen::Vector3d(0, 0, 0.3));
  b.mark_held(1, gear);
  EXPECT_FALSE(b.drop_sightings()[0].refuted) << "0.3 m away";
  b.set_arm(1, true, {}, spot + Eigen::Vector3d(0.1, 0, 0));
  EXPECT_TRUE(b.drop_sightings()[0].refuted);
}
