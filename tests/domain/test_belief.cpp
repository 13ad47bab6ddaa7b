// The belief: data association, belt prediction, forgetting, blackout, QC, drops.
#include <gtest/gtest.h>

#include "domain/helpers.hpp"
#include "raekit/domain/belief.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::at;
using raekit::domain::testing::in_bin;
using raekit::domain::testing::report;
namespace L = raekit::sim::layout;

namespace {

/// order_0: one shipment of one gear to `destination`.
orders::Order one_gear(const std::string& destination) {
  orders::Order o;
  o.id = "order_0";
  o.shipment_count = 1;
  o.destinations = {destination};
  orders::Product p;
  p.name = "part_0";
  p.type = "gear_part";
  o.products = {p};
  return o;
}

}  // namespace

TEST(Belief, SameTypeWithin3cmIsTheSamePart) {
  Belief b;
  b.observe({report("logical_camera_bin3", 0.0, {{"gear_part", in_bin(3, 0.1, 0.1)}})});
  ASSERT_EQ(b.parts().size(), 1u);
  const int id = b.parts()[0].id;
  EXPECT_EQ(b.parts()[0].where, Where::Bin);
  EXPECT_EQ(b.parts()[0].bin, 3);
  // 2 cm away: the same part, pose updated.
  b.set_time(0.1);
  b.observe({report("logical_camera_bin3", 0.1, {{"gear_part", in_bin(3, 0.12, 0.1)}})});
  ASSERT_EQ(b.parts().size(), 1u);
  EXPECT_EQ(b.parts()[0].id, id);
  EXPECT_NEAR(b.parts()[0].pose.xyz.x(), L::kBinX + 0.12, 1e-6);
  EXPECT_DOUBLE_EQ(b.parts()[0].seen_at, 0.1);
}

TEST(Belief, OtherTypeOrFartherIsAnotherPart) {
  Belief b;
  b.observe({report("logical_camera_bin3", 0.0,
                    {{"gear_part", in_bin(3, 0.1, 0.1)},
                     {"disk_part", in_bin(3, 0.1, 0.11)},
                     {"gear_part", in_bin(3, 0.1, 0.15)}})});
  ASSERT_EQ(b.parts().size(), 3u);
  b.observe({report("logical_camera_bin3", 0.1,
                    {{"gear_part", in_bin(3, 0.1, 0.1)},
                     {"disk_part", in_bin(3, 0.1, 0.11)},
                     {"gear_part", in_bin(3, 0.1, 0.15)}})});
  EXPECT_EQ(b.parts().size(), 3u);
  EXPECT_EQ(b.available("gear_part").size(), 2u);
  EXPECT_EQ(b.available("disk_part").size(), 1u);
}

TEST(Belief, NotRedetectedInViewIsForgottenButOutOfViewIsKept) {
  Belief b;  // forget_after 1 s
  b.observe({report("logical_camera_bin3", 0.0, {{"gear_part", in_bin(3)}}),
             report("logical_camera_bin4", 0.0, {{"gear_part", in_bin(4)}})});
  ASSERT_EQ(b.parts().size(), 2u);
  // bin3's camera keeps reporting nothing; bin4's camera does not report at all.
  b.observe({report("logical_camera_bin3", 0.5, {})});
  EXPECT_EQ(b.parts().size(), 2u) << "not yet: 0.5 s < forget_after";
  b.observe({report("logical_camera_bin3", 1.2, {})});
  ASSERT_EQ(b.parts().size(), 1u);
  EXPECT_EQ(b.parts()[0].bin, 4);
}

TEST(Belief, BlackoutKeepsEverything) {
  Belief b;
  b.observe({report("logical_camera_bin3", 0.0, {{"gear_part", in_bin(3)}}),
             report("logical_camera_belt", 0.0,
                    {{"pulley_part", at(L::kBeltX, 3.0, L::kBeltTopZ)}})});
  ASSERT_EQ(b.parts().size(), 2u);
  b.set_blackout(true);
  for (int i = 1; i <= 100; ++i) {  // 10 s without reports
    b.set_time(0.1 * i);
    b.observe({});
  }
  ASSERT_EQ(b.parts().size(), 2u);
  // The belt part is still predicted forward at the belt speed.
  const BeliefPart* belt = nullptr;
  for (const auto& p : b.parts())
    if (p.where == Where::Belt) belt = &p;
  ASSERT_NE(belt, nullptr);
  EXPECT_NEAR(b.predicted(*belt).y(), 3.0 - 0.2 * 10.0, 1e-6);
}

TEST(Belief, BeltPartsArePredictedAndReassociated) {
  BeliefOptions o;
  o.belt_speed = 0.2;
  Belief b(o);
  b.observe({report("logical_camera_belt", 0.0, {{"gear_part", at(L::kBeltX, 3.3, L::kBeltTopZ)}})});
  ASSERT_EQ(b.parts().size(), 1u);
  const int id = b.parts()[0].id;
  // 1 s later it is 0.2 m downstream: the same part (far beyond 3 cm from its old pose).
  b.set_time(1.0);
  b.observe({report("logical_camera_belt", 1.0, {{"gear_part", at(L::kBeltX, 3.1, L::kBeltTopZ)}})});
  ASSERT_EQ(b.parts().size(), 1u);
  EXPECT_EQ(b.parts()[0].id, id);
  // Predicted past the belt end: gone.
  b.set_time(40.0);
  b.observe({});
  EXPECT_TRUE(b.parts().empty());
}

TEST(Belief, QualityControlMarksTrayPartFaulty) {
  Belief b;
  const Pose t = at(L::kAgvX + 0.1, L::kAgvY[0] - 0.1, L::kTrayZ);
  const int id = b.add_part("gear_part", t, Where::Tray, 1);
  const Pose other = at(L::kAgvX - 0.1, L::kAgvY[0] + 0.1, L::kTrayZ);
  const int ok = b.add_part("gear_part", other, Where::Tray, 1);
  b.observe({report("quality_control_sensor_1", 0.0, {{"", t}})});
  EXPECT_TRUE(b.find(id)->faulty);
  EXPECT_FALSE(b.find(ok)->faulty);
}

TEST(Belief, AFaultyPartCarriedOverTheTrayMarksNoTrayPart) {
  Belief b;
  const Pose t = at(L::kAgvX + 0.1, L::kAgvY[0] - 0.1, L::kTrayZ);
  const int id = b.add_part("pulley_part", t, Where::Tray, 1);
  // A faulty disk in a cup 12 cm above the tray, 2.8 cm beside the pulley (in the plane).
  const Pose carried = at(L::kAgvX + 0.1 - 0.025, L::kAgvY[0] - 0.1 - 0.0125, L::kTrayZ + 0.12);
  b.observe({report("quality_control_sensor_1", 0.0, {{"", carried}})});
  EXPECT_FALSE(b.find(id)->faulty);
  // Put down there, the disk is next to the pulley: that detection marks the disk only.
  const Pose placed = at(L::kAgvX + 0.1 + 0.06, L::kAgvY[0] - 0.1, L::kTrayZ);
  const int disk = b.add_part("disk_part", placed, Where::Tray, 1);
  b.observe({report("quality_control_sensor_1", 0.1, {{"", placed}})});
  EXPECT_TRUE(b.find(disk)->faulty);
  EXPECT_FALSE(b.find(id)->faulty);
}

TEST(Belief, LostGripIsADropUnlessReleasing) {
  Belief b;
  const int id = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  b.set_arm(1, true, {}, Eigen::Vector3d(0, 1, 1.2));
  b.mark_held(1, id);
  EXPECT_EQ(b.find(id)->where, Where::Held);
  EXPECT_TRUE(b.set_arm(1, false, {}, Eigen::Vector3d(0, 1, 1.2)));
  EXPECT_EQ(b.arm(1).drops, 1);
  EXPECT_EQ(b.find(id), nullptr) << "a dropped part is forgotten until a camera sees it";
  // A release we asked for is not a drop.
  const int id2 = b.add_part("gear_part", in_bin(5, 0.1), Where::Bin, 5);
  b.set_arm(1, true, {}, Eigen::Vector3d(0, 1, 1.2));
  b.mark_held(1, id2);
  b.arm(1).releasing = true;
  EXPECT_FALSE(b.set_arm(1, false, {}, Eigen::Vector3d(0, 1, 1.2)));
  b.mark_released(1, at(L::kAgvX, L::kAgvY[0], L::kTrayZ));
  ASSERT_NE(b.find(id2), nullptr);
  EXPECT_EQ(b.find(id2)->where, Where::Tray);
  EXPECT_EQ(b.find(id2)->agv, 1);
  EXPECT_TRUE(b.find(id2)->ours);
}

TEST(Belief, DetectionsInTheAirOrNearAGrippingCupAreIgnored) {
  Belief b;
  b.set_arm(2, true, {}, in_bin(3).xyz + Eigen::Vector3d(0, 0, 0.05));
  b.observe({report("logical_camera_bin3", 0.0,
                    {{"gear_part", in_bin(3, 0, 0, 0)},  // near the gripping cup
                     {"gear_part", at(L::kBinX + 0.2, L::kBinY[2], L::kBinFloorZ + 0.3)}})});
  EXPECT_TRUE(b.parts().empty());
}

TEST(Belief, PartsOnATrayLeavingWithItsAgvAreNotNewParts) {
  Belief b;
  b.announce(one_gear("agv1"));
  b.kits[0].agv = 1;
  const Pose placed = at(L::kAgvX + 0.1, L::kAgvY[0], L::kTrayZ);
  const int ours = b.add_part("gear_part", placed, Where::Tray, 1);
  b.find(ours)->ours = true;
  b.set_time(10.0);
  b.deliveries.push_back(DeliveryRecord{"order_0", "order_0", 0, 1, 10.0});
  // The AGV drives off: the camera over its station sees the gear 5 cm further each tick.
  for (int i = 1; i <= 5; ++i) {
    const double t = 10.0 + 0.1 * i;
    b.set_time(t);
    Pose moved = placed;
    moved.xyz.y() += 0.05 * i;
    b.observe({report("logical_camera_agv1", t, {{"gear_part", moved}})});
  }
  for (const auto& q : b.parts())
    EXPECT_TRUE(q.id == ours) << "part " << q.id << " is a new part on the departing tray";
  // Back at its station with a new tray: what lies on it is seen again.
  b.kits[0].delivered = true;
  b.set_time(30.0);
  const int seen_before = static_cast<int>(b.parts().size());
  b.observe({report("logical_camera_agv1", 30.0, {{"gear_part", placed}})});
  EXPECT_GE(static_cast<int>(b.parts().size()), seen_before) << "a tray at its station is seen";
  bool on_tray = false;
  for (const auto& q : b.parts()) on_tray |= q.where == Where::Tray && q.agv == 1;
  EXPECT_TRUE(on_tray);
}

TEST(Belief, UpdateTakesOverTheTray) {
  Belief b;
  const orders::Order o = one_gear("any");
  b.announce(o);
  ASSERT_EQ(b.kits.size(), 1u);
  b.kits[0].agv = 2;
  orders::Order u = o;
  u.id = "order_0_update_0";
  u.replaces = "order_0";
  u.destinations = {"agv2"};
  b.announce(u);
  ASSERT_EQ(b.kits.size(), 2u);
  EXPECT_TRUE(b.kits[0].cancelled);
  EXPECT_EQ(b.kits[1].agv, 2) << "the update keeps the AGV when its destination allows it";
  EXPECT_EQ(b.kit("order_0", 0), &b.kits[1]);
  // Re-targeted: a destination excluding the old AGV starts unbound.
  orders::Order u2 = o;
  u2.id = "order_0_update_1";
  u2.replaces = "order_0";
  u2.destinations = {"agv1"};
  b.announce(u2);
  EXPECT_EQ(b.kits.back().agv, 0);
}

TEST(Belief, OptionsValidate) {
  BeliefOptions o;
  o.forget_after = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_THROW(Belief{o}, std::invalid_argument);
}
