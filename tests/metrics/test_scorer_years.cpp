// The year rules (2017/2018 greedy, no priority, no AGV check; 2020's colour-blind point) and the
// game-level rules of score_game (update start times, first submission per type, priority).
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace raekit;
using namespace raekit::metrics;
using namespace raekit::metrics::testing;

namespace {

ScoreOptions rules(ScoreRules r) {
  ScoreOptions o;
  o.rules = r;
  return o;
}

Delivery submission(const orders::Order& o, const std::string& type, double t, int agv = 1) {
  Delivery d = perfect_delivery(o, agv, t);
  d.shipment_type = type;
  return d;
}

OrderEvent started(const orders::Order& o, double t, ScoreRules r = ScoreRules::Ariac2019) {
  return {t, scored_order(o, r)};
}

}  // namespace

TEST(ScorerYears, NamesAndParsing) {
  EXPECT_EQ(to_string(ScoreRules::Ariac2018), "ariac2018");
  EXPECT_EQ(parse_score_rules("2020"), ScoreRules::Ariac2020);
  EXPECT_EQ(parse_score_rules("ariac2017"), ScoreRules::Ariac2017);
  EXPECT_THROW((void)parse_score_rules("2021"), std::invalid_argument);
  auto u = three_part_order("order_0_update_0", 2);
  u.replaces = "order_0";
  EXPECT_EQ(shipment_type_name(u, 1, ScoreRules::Ariac2019), "order_0_shipment_1");
  EXPECT_EQ(shipment_type_name(u, 0, ScoreRules::Ariac2017), "order_0_kit_0");
  const ScoredOrder so = scored_order(three_part_order("order_3", 2, "agv2"), ScoreRules::Ariac2019);
  ASSERT_EQ(so.shipments.size(), 2u);
  EXPECT_EQ(so.shipments[1].type, "order_3_shipment_1");
  EXPECT_EQ(so.shipments[1].destination, "agv2");
}

TEST(ScorerYears, GreedyMatchingCanFallShortOfTheOptimum) {
  // Targets A (0, 0) and B (0.04, 0); p1 at (0.02, 0) fits both, p2 at (-0.01, 0) only A.
  // 2017: p1 (first in the message) takes A, p2 then fits nothing: 1 pose point. 2019: 2.
  orders::Order o;
  o.id = "order_0";
  o.products = {product("gear_part", pose_xy_yaw(0.0, 0.0, 0.0), "A"),
                product("gear_part", pose_xy_yaw(0.04, 0.0, 0.0), "B")};
  Delivery d;
  d.parts = {on_tray("gear_part", pose_xy_yaw(0.02, 0.0, 0.0)),
             on_tray("gear_part", pose_xy_yaw(-0.01, 0.0, 0.0))};
  EXPECT_EQ(score_shipment(o, 0, d, rules(ScoreRules::Ariac2017)).pose, 1);
  EXPECT_EQ(score_shipment(o, 0, d, rules(ScoreRules::Ariac2018)).pose, 1);
  EXPECT_EQ(score_shipment(o, 0, d).pose, 2);
  std::swap(d.parts[0], d.parts[1]);  // p2 first: greedy finds both
  EXPECT_EQ(score_shipment(o, 0, d, rules(ScoreRules::Ariac2017)).pose, 2);
}

TEST(ScorerYears, GreedyYearsHaveNoAgvCheckNorPriority) {
  const auto o0 = three_part_order("order_0", 1, "agv2");
  const ShipmentScore s = score_shipment(o0, 0, perfect_delivery(o0, 1), rules(ScoreRules::Ariac2017));
  EXPECT_FALSE(s.wrong_agv);
  EXPECT_EQ(s.total(), 9);
  const auto o1 = three_part_order("order_1");
  const TrialScore t = score_game(
      {started(o0, 0, ScoreRules::Ariac2018), started(o1, 1, ScoreRules::Ariac2018)},
      {submission(o1, "order_1_shipment_0", 5), submission(o0, "order_0_shipment_0", 9)}, false,
      rules(ScoreRules::Ariac2018));
  EXPECT_EQ(t.total, 18);  // 9 + 9, no x3
  EXPECT_EQ(t.rules, ScoreRules::Ariac2018);
  EXPECT_EQ(to_json(t).at("scoring_rules"), "ariac2018");
}

TEST(ScorerYears, GreedyBonusCountsFaultyObjectsOnTheTray) {
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  d.parts.push_back(on_tray("gear_part", pose_xy_yaw(0.2, 0.2, 0.0), /*faulty=*/true));
  const ShipmentScore s = score_shipment(o, 0, d, rules(ScoreRules::Ariac2017));
  EXPECT_EQ(s.presence, 3);
  EXPECT_EQ(s.bonus, 0);  // 4 objects on the tray, 3 wanted
  EXPECT_EQ(s.pose, 3);
}

TEST(ScorerYears, GreedyYearsIgnoreTheArmCollision) {
  const auto o = three_part_order();
  const TrialScore t = score_game({started(o, 0, ScoreRules::Ariac2017)},
                                  {submission(o, "order_0_kit_0", 3)}, true,
                                  rules(ScoreRules::Ariac2017));
  EXPECT_EQ(t.total, 9);
  EXPECT_TRUE(t.arm_collision);
  ASSERT_EQ(t.warnings.size(), 1u);
}

TEST(ScorerYears, GreedyYearsScoreAgainstTheVersionInProgress) {
  // 2018 UpdateOrder: a box submitted before the update stays scored as it was.
  const auto o = three_part_order("order_0", 2);
  auto u = three_part_order("order_0_update_0", 2);
  u.replaces = "order_0";
  u.products[0].pose.xyz.x() += 0.1;  // the gear moves
  const auto opt = rules(ScoreRules::Ariac2018);
  const TrialScore t = score_game(
      {started(o, 0, opt.rules), started(u, 10, opt.rules)},
      {submission(o, "order_0_shipment_0", 5), submission(o, "order_0_shipment_1", 15),
       submission(o, "order_0_shipment_1", 20)},
      false, opt);
  ASSERT_EQ(t.orders.size(), 1u);
  EXPECT_EQ(t.orders[0].id, "order_0_update_0");
  EXPECT_EQ(t.orders[0].shipments[0].total(), 9);  // before the update: the old version
  EXPECT_EQ(t.orders[0].shipments[1].total(), 8);  // after: the gear is off
  EXPECT_EQ(t.total, 17);
  EXPECT_EQ(t.warnings.size(), 1u);  // the resubmission
}

TEST(ScorerYears, Colour2020AddsTheTypePoint) {
  auto o = three_part_order();
  const auto opt = rules(ScoreRules::Ariac2020);
  const ShipmentScore perfect = score_shipment(o, 0, perfect_delivery(o), opt);
  EXPECT_EQ(perfect.type_presence, 3);
  EXPECT_EQ(perfect.type_presence_max, 3);
  EXPECT_EQ(perfect.total(), 12);  // 4 per product
  EXPECT_EQ(perfect.max(), 12);
  EXPECT_EQ(to_json(perfect).at("type_presence"), 3);
  // A part of the right type in the wrong colour: the type point, nothing else for it (this
  // needs orders::Product::colour to say what is wanted; a colourless order wants colourless).
  Delivery d = perfect_delivery(o);
  d.parts[0].colour = "red";
  const ShipmentScore s = score_shipment(o, 0, d, opt);
  EXPECT_EQ(s.type_presence, 3);
  EXPECT_EQ(s.presence, 2);
  EXPECT_EQ(s.pose, 2);
  EXPECT_EQ(s.bonus, 0);  // gear_part_red is unwanted, gear_part missing
  EXPECT_EQ(s.unwanted_by_type.at("gear_part_red"), 1);
  EXPECT_EQ(s.total(), 7);
  // 2019 ignores the type point.
  EXPECT_EQ(score_shipment(o, 0, perfect_delivery(o)).total(), 9);
}

TEST(ScorerGame, UpdateStartsTheOrderAgain) {
  const auto o = three_part_order("order_0");
  auto u = three_part_order("order_0_update_0");
  u.replaces = "order_0";
  const TrialScore t = score_game({started(o, 0), started(u, 10)},
                                  {submission(o, "order_0_shipment_0", 5)}, false);
  ASSERT_EQ(t.orders.size(), 1u);
  EXPECT_EQ(t.orders[0].id, "order_0_update_0");
  EXPECT_FALSE(t.orders[0].shipments[0].delivered);  // made before the update: ignored
  EXPECT_DOUBLE_EQ(t.orders[0].start_time, 10.0);
  EXPECT_EQ(t.total, 0);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("before"), std::string::npos);
  // At or after the update's time it counts, and the first such submission only.
  const TrialScore t2 = score_game(
      {started(o, 0), started(u, 10)},
      {submission(u, "order_0_shipment_0", 10), submission(u, "order_0_shipment_0", 11)}, false);
  EXPECT_EQ(t2.total, 9);
  EXPECT_DOUBLE_EQ(t2.orders[0].time_taken, 0.0);
  EXPECT_EQ(t2.warnings.size(), 1u);
}

TEST(ScorerGame, PriorityAndUnknownTypes) {
  const auto o0 = three_part_order("order_0");
  const auto o1 = three_part_order("order_1");
  auto u0 = three_part_order("order_0_update_0");
  u0.replaces = "order_0";
  const TrialScore t = score_game(
      {started(o0, 0), started(o1, 2), started(u0, 3)},
      {submission(o1, "order_1_shipment_0", 4), submission(u0, "order_0_shipment_0", 5),
       submission(o0, "order_7_shipment_0", 6)},
      false);
  ASSERT_EQ(t.orders.size(), 2u);
  EXPECT_EQ(t.orders[0].weight, 1);  // the update keeps order_0's priority
  EXPECT_EQ(t.orders[1].weight, 3);
  EXPECT_EQ(t.total, 9 + 27);
  EXPECT_EQ(t.max, 9 + 27);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("order_7_shipment_0"), std::string::npos);
  EXPECT_EQ(score_game({started(o0, 0)}, {submission(o0, "order_0_shipment_0", 1)}, true).total, 0);
}
