// Destinations: agv1 / agv2 / any.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace raekit::metrics;
using namespace raekit::metrics::testing;

TEST(ScorerAgv, WrongAgvScoresZero) {
  const auto o = three_part_order("order_0", 1, "agv1");
  const ShipmentScore s = score_shipment(o, 0, perfect_delivery(o, /*agv=*/2));
  EXPECT_TRUE(s.wrong_agv);
  EXPECT_EQ(s.total(), 0);
  EXPECT_EQ(s.max(), 9);
  EXPECT_FALSE(s.complete());
  const auto o2 = three_part_order("order_0", 1, "agv2");
  EXPECT_EQ(score_shipment(o2, 0, perfect_delivery(o2, 1)).total(), 0);
}

TEST(ScorerAgv, RightAgvScoresFull) {
  const auto o = three_part_order("order_0", 1, "agv2");
  const ShipmentScore s = score_shipment(o, 0, perfect_delivery(o, 2));
  EXPECT_FALSE(s.wrong_agv);
  EXPECT_EQ(s.total(), 9);
}

TEST(ScorerAgv, AnyAcceptsBoth) {
  const auto o = three_part_order("order_0", 1, "any");
  EXPECT_EQ(score_shipment(o, 0, perfect_delivery(o, 1)).total(), 9);
  EXPECT_EQ(score_shipment(o, 0, perfect_delivery(o, 2)).total(), 9);
}

TEST(ScorerAgv, MissingDestinationMeansAny) {
  auto o = three_part_order("order_0", 2, "agv1");
  o.destinations = {"agv1"};  // shipment 1 has none
  const ShipmentScore s = score_shipment(o, 1, perfect_delivery(o, 2));
  EXPECT_EQ(s.destination, "any");
  EXPECT_EQ(s.total(), 9);
}

TEST(ScorerAgv, PerShipmentDestinations) {
  auto o = three_part_order("order_0", 2);
  o.destinations = {"agv1", "agv2"};
  EXPECT_EQ(score_shipment(o, 0, perfect_delivery(o, 1)).total(), 9);
  EXPECT_EQ(score_shipment(o, 1, perfect_delivery(o, 1)).total(), 0);
  EXPECT_EQ(score_shipment(o, 1, perfect_delivery(o, 2)).total(), 9);
}
