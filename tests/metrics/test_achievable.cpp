// The achievable score: what a perfect agent could reach with the parts that exist.
#include <gtest/gtest.h>

#include <string>

#include "raekit/metrics/achievable.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit;
using namespace raekit::metrics;

namespace {

Achievable of(const orders::Trial& t) { return achievable_score(t, orders::plan_parts(t, 1)); }
Achievable of_text(const std::string& yaml) { return of(orders::parse_trial(yaml, "test.yaml")); }

/// One order of `shipments` shipments wanting `gears` gears and `pulleys` pulleys each.
std::string order(const std::string& id, double at, int shipments, int gears, int pulleys) {
  std::string s = "  " + id + ":\n    announcement_condition: time\n" +
                  "    announcement_condition_value: " + std::to_string(at) + "\n" +
                  "    shipment_count: " + std::to_string(shipments) + "\n    products:\n";
  int k = 0;
  auto product = [&](const char* type) {
    const double x = -0.15 + 0.1 * k;
    s += "      part_" + std::to_string(k++) + ":\n        type: " + type +
         "\n        pose:\n          xyz: [" + std::to_string(x) + ", 0.1, 0]\n" +
         "          rpy: [0, 0, 0]\n";
  };
  for (int i = 0; i < gears; ++i) product("gear_part");
  for (int i = 0; i < pulleys; ++i) product("pulley_part");
  return s;
}

/// A bin grid of `n` parts of `type` in bin `bin` (1 x n).
std::string grid(int bin, const char* type, int n) {
  return "  bin" + std::to_string(bin) + ":\n    models:\n      " + type +
         ":\n        xyz_start: [0.15, 0.1, 0.0]\n        xyz_end: [0.15, 0.5, 0.0]\n" +
         "        rpy: [0, 0, 0]\n        num_models_x: 1\n        num_models_y: " +
         std::to_string(n) + "\n";
}

}  // namespace

TEST(Achievable, EqualsAriacsStatedTotalOnFinal01) {
  // perfect_shipments/final_01.yaml: "# Total score: 18".
  const auto a = of(orders::load_trial(std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_final_01.yaml"));
  EXPECT_EQ(a.score, 18);
  EXPECT_EQ(a.max, 18);
  EXPECT_TRUE(a.shortages.empty());
}

TEST(Achievable, OneTypeShortCompletesOneShipmentAndFillsTheOther) {
  // 2 shipments x (2 gears + 1 pulley), 3 gears exist: one shipment complete (3 + 3 + 3), the
  // other gets 1 gear and its pulley (presence 2 + pose 2); 18 nominal.
  const auto a = of_text("orders:\n" + order("order_0", 0, 2, 2, 1) + "models_over_bins:\n" +
                         grid(1, "gear_part", 3) + grid(2, "pulley_part", 2));
  EXPECT_EQ(a.max, 18);
  EXPECT_EQ(a.score, 13);
  ASSERT_EQ(a.shortages.size(), 1u);
  EXPECT_EQ(a.shortages[0].kind, "gear_part");
  EXPECT_EQ(a.shortages[0].wanted, 4);
  EXPECT_EQ(a.shortages[0].available, 3);
  ASSERT_EQ(a.game.orders.size(), 1u);
  EXPECT_EQ(a.game.orders[0].shipments[0].total() + a.game.orders[0].shipments[1].total(), 13);
}

TEST(Achievable, AFaultyPartOfTheOnlyTypeIsNotCounted) {
  // One shipment of 1 gear + 1 pulley; the only pulley is faulty (ARIAC's name: pulley_part_1,
  // bin ids count from 1): presence 1 + pose 1 of 6.
  const std::string yaml = "orders:\n" + order("order_0", 0, 1, 1, 1) + "models_over_bins:\n" +
                           grid(1, "gear_part", 2) + grid(2, "pulley_part", 1) +
                           "faulty_products:\n  - pulley_part_1\n";
  const auto a = of_text(yaml);
  EXPECT_EQ(a.max, 6);
  EXPECT_EQ(a.score, 2);
  ASSERT_EQ(a.shortages.size(), 1u);
  EXPECT_EQ(a.shortages[0].kind, "pulley_part");
  EXPECT_EQ(a.shortages[0].available, 0);
}

TEST(Achievable, ScarcePartsGoToTheHigherPriorityOrder) {
  // order_0 (priority 1) and order_1 (announced at 20 s: priority 3) each want 2 gears; 2 exist.
  // The perfect agent completes order_1: 3 x (2 + 2 + 2) = 18 of 6 + 18.
  const std::string yaml = "orders:\n" + order("order_0", 0, 1, 2, 0) + order("order_1", 20, 1, 2, 0) +
                           "models_over_bins:\n" + grid(1, "gear_part", 2);
  const auto a = of_text(yaml);
  EXPECT_EQ(a.max, 24);
  EXPECT_EQ(a.score, 18);
  ASSERT_EQ(a.game.orders.size(), 2u);
  EXPECT_EQ(a.game.orders[0].weighted(), 0);
  EXPECT_EQ(a.game.orders[1].weight, 3);
  EXPECT_EQ(a.game.orders[1].weighted(), 18);

  // Under 2017's rules (no priority) either order is worth 6.
  orders::Trial t = orders::parse_trial(yaml, "test.yaml");
  t.year = 2017;
  const auto b = of(t);
  EXPECT_EQ(b.max, 12);
  EXPECT_EQ(b.score, 6);
}

TEST(Achievable, ThreeGearsSplitBetweenPrioritiesForTheMostPoints) {
  // order_0 wants 1 gear x 2 shipments, order_1 (priority 3) 2 gears x 1 shipment; 3 gears:
  // order_1 complete (18) and one order_0 shipment (3) beats any other split.
  const std::string yaml = "orders:\n" + order("order_0", 0, 2, 1, 0) + order("order_1", 20, 1, 2, 0) +
                           "models_over_bins:\n" + grid(1, "gear_part", 3);
  const auto a = of_text(yaml);
  EXPECT_EQ(a.max, 3 + 3 + 18);
  EXPECT_EQ(a.score, 21);
}

TEST(Achievable, AnOrderAnnouncedAfterTheTimeLimitNeverComes) {
  const std::string yaml = "time_limit: 100\norders:\n" + order("order_0", 0, 1, 1, 0) +
                           order("order_1", 100, 1, 1, 0) + "models_over_bins:\n" +
                           grid(1, "gear_part", 2);
  const auto a = of_text(yaml);
  EXPECT_EQ(a.max, 3);
  EXPECT_EQ(a.score, 3);
}

TEST(Achievable, BeltPartsCountOnlyWhenTheyArriveWithinTheTimeLimit) {
  auto belt = [](double at) {
    return "belt_models:\n  pulley_part:\n    " + std::to_string(at) +
           ":\n      pose:\n        xyz: [0.0, 0.0, 0.1]\n        rpy: [0, 0, 0]\n";
  };
  const std::string base = "time_limit: 100\norders:\n" + order("order_0", 0, 1, 0, 1);
  EXPECT_EQ(of_text(base + belt(50)).score, 3);
  const auto late = of_text(base + belt(120));
  EXPECT_EQ(late.score, 0);
  EXPECT_EQ(late.max, 3);
}

TEST(Achievable, AnUpdateIsScoredInPlaceOfItsOrder) {
  // The update wants 2 pulleys instead of 2 gears; only gears... and 1 pulley exist.
  std::string yaml = "orders:\n" + order("order_0", 0, 1, 2, 0);
  std::string upd = order("order_0_update_0", 10, 1, 0, 2);
  yaml += upd + "models_over_bins:\n" + grid(1, "gear_part", 2) + grid(2, "pulley_part", 1);
  const auto a = of_text(yaml);
  EXPECT_EQ(a.max, 6);
  EXPECT_EQ(a.score, 2);
}

TEST(Achievable, SampleNotEnoughProductsIsBelowItsMaximum) {
  // 2 shipments x (3 piston rods + 3 disks); 4 piston rods, 6 disks of which 2 faulty: one
  // shipment complete (18) and one rod and one disk on the other (4).
  const auto a = of(orders::load_trial(std::string(RAEKIT_ARIAC_DIR) +
                                       "/ariac2019_sample_not_enough_products.yaml"));
  EXPECT_EQ(a.max, 36);
  EXPECT_EQ(a.score, 22);
}
