// Presence, all-products bonus, missing / extra / faulty parts.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace raekit::metrics;
using namespace raekit::metrics::testing;

TEST(ScorerPresence, PerfectTrayScoresTheMaximum) {
  const auto o = three_part_order();
  const ShipmentScore s = score_shipment(o, 0, perfect_delivery(o));
  EXPECT_TRUE(s.delivered);
  EXPECT_EQ(s.presence, 3);
  EXPECT_EQ(s.bonus, 3);
  EXPECT_EQ(s.pose, 3);
  EXPECT_EQ(s.presence_max, 3);
  EXPECT_EQ(s.bonus_max, 3);
  EXPECT_EQ(s.pose_max, 3);
  EXPECT_EQ(s.total(), 9);
  EXPECT_EQ(s.max(), 9);
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(s.missing, 0);
  EXPECT_EQ(s.unwanted, 0);
  EXPECT_EQ(s.faulty_removed, 0);
  EXPECT_FALSE(s.wrong_agv);
}

TEST(ScorerPresence, MissingPartLosesPresencePoseAndBonus) {
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  d.parts.erase(d.parts.begin() + 1);  // no piston rod
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.presence, 2);
  EXPECT_EQ(s.bonus, 0);
  EXPECT_EQ(s.pose, 2);
  EXPECT_EQ(s.total(), 4);
  EXPECT_EQ(s.max(), 9);
  EXPECT_EQ(s.missing, 1);
  EXPECT_EQ(s.missing_by_type.at("piston_rod_part"), 1);
  EXPECT_FALSE(s.complete());
}

TEST(ScorerPresence, ExtraPartCostsOnlyTheBonus) {
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  d.parts.push_back(on_tray("gear_part", pose_xy_yaw(0.15, -0.15, 0.0)));   // extra wanted type
  d.parts.push_back(on_tray("pulley_part", pose_xy_yaw(-0.15, -0.15, 0.0)));  // unwanted type
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.presence, 3);
  EXPECT_EQ(s.bonus, 0);
  EXPECT_EQ(s.pose, 3);
  EXPECT_EQ(s.unwanted, 2);
  EXPECT_EQ(s.unwanted_by_type.at("gear_part"), 1);
  EXPECT_EQ(s.unwanted_by_type.at("pulley_part"), 1);
  EXPECT_EQ(s.missing, 0);
  EXPECT_EQ(s.total(), 6);
}

TEST(ScorerPresence, FaultyPartIsRemovedAndCostsTheBonus) {
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  d.parts[0].faulty = true;  // the gear, on its target
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.faulty_removed, 1);
  EXPECT_EQ(s.faulty_by_type.at("gear_part"), 1);
  EXPECT_EQ(s.presence, 2);
  EXPECT_EQ(s.pose, 2);  // the faulty gear earns no pose point
  EXPECT_EQ(s.bonus, 0);
  EXPECT_EQ(s.missing, 1);
  EXPECT_EQ(s.total(), 4);
}

TEST(ScorerPresence, FaultyPartAlongsideAGoodReplacementStillCostsTheBonus) {
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  d.parts.push_back(on_tray("gear_part", pose_xy_yaw(0.15, -0.15, 0.0), /*faulty=*/true));
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.faulty_removed, 1);
  EXPECT_EQ(s.presence, 3);
  EXPECT_EQ(s.pose, 3);
  EXPECT_EQ(s.unwanted, 0);
  EXPECT_EQ(s.missing, 0);
  EXPECT_EQ(s.bonus, 0);
}

TEST(ScorerPresence, WrongTypeOnTargetIsMissingPlusUnwanted) {
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  d.parts[2].type = "disk_part";  // a disk where the gasket should be
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_EQ(s.presence, 2);
  EXPECT_EQ(s.pose, 2);
  EXPECT_EQ(s.missing, 1);
  EXPECT_EQ(s.unwanted, 1);
  EXPECT_EQ(s.bonus, 0);
}

TEST(ScorerPresence, EmptyTrayScoresZero) {
  const auto o = three_part_order();
  Delivery d;
  d.agv = 2;
  const ShipmentScore s = score_shipment(o, 0, d);
  EXPECT_TRUE(s.delivered);
  EXPECT_EQ(s.total(), 0);
  EXPECT_EQ(s.missing, 3);
  EXPECT_EQ(s.max(), 9);
}

TEST(ScorerPresence, BadInputThrows) {
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  EXPECT_THROW((void)score_shipment(o, 1, d), std::invalid_argument);
  EXPECT_THROW((void)score_shipment(o, -1, d), std::invalid_argument);
  d.agv = 3;
  EXPECT_THROW((void)score_shipment(o, 0, d), std::invalid_argument);
  ScoreOptions opt;
  opt.xy_tolerance = 0.0;
  EXPECT_THROW(opt.validate(), std::invalid_argument);
  opt = {};
  opt.min_quaternion_dot = 1.5;
  EXPECT_THROW(opt.validate(), std::invalid_argument);
  opt.min_quaternion_dot = 0.0;
  EXPECT_THROW(opt.validate(), std::invalid_argument);
  opt = {};
  opt.later_order_weight = 0;
  EXPECT_THROW(opt.validate(), std::invalid_argument);
}

TEST(ScorerPresence, UnknownDestinationScoresZero) {
  // ARIAC logs "desired shipment destination invalid" and scores the shipment as wrong.
  auto bad = three_part_order("order_0", 1, "agv7");
  const ShipmentScore s = score_shipment(bad, 0, perfect_delivery(bad));
  EXPECT_TRUE(s.wrong_agv);
  EXPECT_EQ(s.destination, "agv7");
  EXPECT_EQ(s.total(), 0);
  EXPECT_EQ(s.max(), 9);
  // A tray that is neither AGV's (agv 0) suits "any" only.
  Delivery elsewhere = perfect_delivery(bad);
  elsewhere.agv = 0;
  EXPECT_EQ(score_shipment(three_part_order("order_0", 1, "any"), 0, elsewhere).total(), 9);
  EXPECT_EQ(score_shipment(three_part_order("order_0", 1, "agv1"), 0, elsewhere).total(), 0);
}
