// Game scoring (score_game) at the trial level: order weights, updates, undelivered shipments,
// collision, JSON.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace raekit;
using namespace raekit::metrics;
using namespace raekit::metrics::testing;

TEST(ScorerTrial, LaterOrderCountsThreeTimes) {
  const auto o0 = three_part_order("order_0");
  auto o1 = three_part_order("order_1");
  o1.products.pop_back();  // 2 products: max 6 raw
  const TrialScore t = game({o0, o1}, {{perfect_delivery(o0)}, {perfect_delivery(o1)}},
                                   false);
  ASSERT_EQ(t.orders.size(), 2u);
  EXPECT_EQ(t.orders[0].weight, 1);
  EXPECT_EQ(t.orders[1].weight, 3);
  EXPECT_EQ(t.orders[0].raw(), 9);
  EXPECT_EQ(t.orders[1].raw(), 6);
  EXPECT_EQ(t.orders[1].weighted(), 18);
  EXPECT_EQ(t.total, 9 + 18);
  EXPECT_EQ(t.max, 9 + 18);
  EXPECT_TRUE(t.complete());
}

TEST(ScorerTrial, PartialLaterOrderIsWeightedToo) {
  const auto o0 = three_part_order("order_0");
  const auto o1 = three_part_order("order_1");
  Delivery d1 = perfect_delivery(o1);
  d1.parts.pop_back();  // raw 2 + 0 + 2 = 4
  const TrialScore t = game({o0, o1}, {{}, {d1}}, false);
  EXPECT_EQ(t.orders[0].raw(), 0);
  EXPECT_EQ(t.orders[1].raw(), 4);
  EXPECT_EQ(t.total, 12);
  EXPECT_EQ(t.max, 9 + 27);
  EXPECT_FALSE(t.complete());
}

TEST(ScorerTrial, UpdateReplacesAndInheritsWeight) {
  const auto o0 = three_part_order("order_0");
  const auto o1 = three_part_order("order_1");
  auto u0 = three_part_order("order_0_update_0");
  u0.replaces = "order_0";
  auto u1 = three_part_order("order_1_update_0");
  u1.replaces = "order_1";
  // Each update takes its order's place and keeps its weight, in whatever order they come.
  const TrialScore t = game({o0, o1, u1, u0}, {});
  ASSERT_EQ(t.orders.size(), 2u);
  EXPECT_EQ(t.orders[0].id, "order_0_update_0");
  EXPECT_EQ(t.orders[0].weight, 1);
  EXPECT_EQ(t.orders[1].id, "order_1_update_0");
  EXPECT_EQ(t.orders[1].weight, 3);
  EXPECT_EQ(t.max, 9 + 27);
}

TEST(ScorerTrial, ArmCollisionZeroesTheTrial) {
  const auto o0 = three_part_order("order_0");
  const TrialScore t = game({o0}, {{perfect_delivery(o0)}}, /*arm_collision=*/true);
  EXPECT_TRUE(t.arm_collision);
  EXPECT_EQ(t.total, 0);
  EXPECT_EQ(t.max, 9);
  EXPECT_EQ(t.orders[0].raw(), 9);  // details are kept
  EXPECT_FALSE(t.complete());
}

TEST(ScorerTrial, UndeliveredShipmentsCountInTheMaximum) {
  const auto o0 = three_part_order("order_0", 2);
  const TrialScore t = game({o0}, {{perfect_delivery(o0)}}, false);
  ASSERT_EQ(t.orders[0].shipments.size(), 2u);
  EXPECT_TRUE(t.orders[0].shipments[0].delivered);
  EXPECT_FALSE(t.orders[0].shipments[1].delivered);
  EXPECT_EQ(t.orders[0].shipments[1].missing, 3);
  EXPECT_EQ(t.total, 9);
  EXPECT_EQ(t.max, 18);
  // No submission at all: nothing scored, the whole maximum.
  const TrialScore none = game({o0}, {}, false);
  EXPECT_EQ(none.total, 0);
  EXPECT_EQ(none.max, 18);
}

TEST(ScorerTrial, JsonHasTheDetails) {
  const auto o0 = three_part_order("order_0");
  Delivery d = perfect_delivery(o0, 2);
  d.parts[0].faulty = true;
  const auto j = to_json(game({o0}, {{d}}, false));
  EXPECT_EQ(j.at("total").get<int>(), 4);
  EXPECT_EQ(j.at("max").get<int>(), 9);
  EXPECT_FALSE(j.at("arm_collision").get<bool>());
  const auto& s = j.at("orders").at(0).at("shipments").at(0);
  EXPECT_EQ(s.at("faulty_removed").get<int>(), 1);
  EXPECT_EQ(s.at("faulty_by_type").at("gear_part").get<int>(), 1);
  EXPECT_EQ(s.at("presence").get<int>(), 2);
  EXPECT_EQ(s.at("presence_max").get<int>(), 3);
  EXPECT_EQ(s.at("bonus").get<int>(), 0);
  EXPECT_EQ(s.at("agv").get<int>(), 2);
  EXPECT_EQ(s.at("missing").get<int>(), 1);
  EXPECT_EQ(j.at("orders").at(0).at("weight").get<int>(), 1);
}
