// Points lost against the achievable score, by cause (metrics/lost.hpp).
#include <gtest/gtest.h>

#include "helpers.hpp"
#include <nlohmann/json.hpp>

#include "raekit/metrics/lost.hpp"
#include "raekit/metrics/result.hpp"

using namespace raekit;
using namespace raekit::metrics;
using namespace raekit::metrics::testing;

namespace {

/// A game of one order (three products: gear, piston rod, gasket) with `k` shipments, announced
/// at 0, and these submissions (shipment_type set from their index).
TrialScore game(int k, std::vector<Delivery> subs, const std::string& order = "order_0") {
  const orders::Order o = three_part_order(order, k);
  for (std::size_t i = 0; i < subs.size(); ++i)
    if (subs[i].shipment_type.empty())
      subs[i].shipment_type = shipment_type_name(o, int(i), ScoreRules::Ariac2019);
  return score_game({{0.0, scored_order(o, ScoreRules::Ariac2019)}}, subs, false);
}

int sum(const std::map<std::string, int>& m) {
  int s = 0;
  for (const auto& [k, v] : m) s += v;
  return s;
}

}  // namespace

TEST(LostByCause, ReasonsFallIntoTheirClasses) {
  EXPECT_EQ(cause_of_reason("out of time"), "out of time");
  EXPECT_EQ(cause_of_reason("no good part of this type available"), "no good part");
  EXPECT_EQ(cause_of_reason("flipping not supported"), "flipping");
  EXPECT_EQ(cause_of_reason("gave up after 3 attempts"), "transfer failed");
  EXPECT_EQ(cause_of_reason("could not transfer a part (every method failed twice)"),
            "transfer failed");
  EXPECT_EQ(cause_of_reason("not quality-checked (sensor blackout)"), "sensor blackout");
  EXPECT_EQ(cause_of_reason("the moon"), "other");
  ProductNote n;
  ASSERT_TRUE(parse_product_note("order_0_update_0 shipment 1 part_2 (pulley_part): out of time", n));
  EXPECT_EQ(n.root, "order_0");
  EXPECT_EQ(n.shipment, 1);
  EXPECT_EQ(n.type, "pulley_part");
  EXPECT_EQ(n.cause, "out of time");
  EXPECT_FALSE(parse_product_note("order_0: fulfilment failed: no plan", n));
}

TEST(LostByCause, APerfectRunLosesNothing) {
  const auto o = three_part_order();
  const TrialScore perfect = game(1, {perfect_delivery(o)});
  EXPECT_TRUE(lost_by_cause(perfect, perfect, {}, false).empty());
}

TEST(LostByCause, MissingProductsTakeTheirNotedCauses) {
  // Shipment 0 delivered without the gasket (noted out of time): presence 2 + pose 2, no bonus:
  // 9 - 4 = 5 lost, all to "out of time". Shipment 1 never delivered, its gear noted "no good
  // part", the others not noted: 9 lost, split 2:2:2 by worth (+ the bonus 3 shared): the gear's
  // cause gets 3, "not delivered" 6.
  const auto o = three_part_order("order_0", 2);
  Delivery d = perfect_delivery(o);
  d.parts.pop_back();
  const TrialScore run = game(2, {d});
  const TrialScore perfect = game(2, {perfect_delivery(o), perfect_delivery(o, 1, 11.0)});
  ASSERT_EQ(perfect.total, 18);
  ASSERT_EQ(run.total, 4);
  const auto lost = lost_by_cause(run, perfect,
                                  {"order_0 shipment 0 part_2 (gasket_part): out of time",
                                   "order_0 shipment 1 part_0 (gear_part): no good part of this "
                                   "type available"},
                                  false);
  EXPECT_EQ(sum(lost), 14);
  EXPECT_EQ(lost.at("out of time"), 5);
  EXPECT_EQ(lost.at("no good part"), 3);
  EXPECT_EQ(lost.at("not delivered"), 6);
}

TEST(LostByCause, PoseMissesAndAFaultyPartOnTheTray) {
  const auto o = three_part_order();
  // The gear 5 cm off its target: its pose point (the bonus needs presence only): 1 lost.
  Delivery off = perfect_delivery(o);
  off.parts[0].pose.xyz.x() += 0.05;
  const TrialScore perfect = game(1, {perfect_delivery(o)});
  auto lost = lost_by_cause(game(1, {off}), perfect, {}, false);
  EXPECT_EQ(lost, (std::map<std::string, int>{{"pose miss", 1}}));
  // A faulty part left on the tray costs the bonus (3).
  Delivery faulty = perfect_delivery(o);
  faulty.parts.push_back(on_tray("gear_part", pose_xy_yaw(0.2, -0.2, 0.0), true));
  lost = lost_by_cause(game(1, {faulty}), perfect, {}, false);
  EXPECT_EQ(lost, (std::map<std::string, int>{{"faulty part delivered", 3}}));
}

TEST(LostByCause, WholeShipmentCauses) {
  const auto o = three_part_order("order_0", 1);
  const TrialScore perfect = game(1, {perfect_delivery(o)});
  // Never delivered after the order was abandoned.
  auto lost = lost_by_cause(game(1, {}), perfect, {"order_0: fulfilment failed: no plan"}, false);
  EXPECT_EQ(lost, (std::map<std::string, int>{{"order abandoned", 9}}));
  // ... or after the run was stopped.
  lost = lost_by_cause(game(1, {}), perfect, {}, true);
  EXPECT_EQ(lost, (std::map<std::string, int>{{"unstable physics", 9}}));
  // An arm collision zeroes the game.
  TrialScore collided = game(1, {perfect_delivery(o)});
  collided.arm_collision = true;
  collided.total = 0;
  lost = lost_by_cause(collided, perfect, {}, false);
  EXPECT_EQ(lost, (std::map<std::string, int>{{"arm collision", 9}}));
}

TEST(LostByCause, WhatThePerfectAgentCouldNotPlaceIsNotLost) {
  // The perfect agent itself has no gasket (achievable 4 of 9); the run delivers the same: 0.
  const auto o = three_part_order();
  Delivery d = perfect_delivery(o);
  d.parts.pop_back();
  const TrialScore perfect = game(1, {d});
  EXPECT_TRUE(lost_by_cause(game(1, {d}), perfect, {"order_0 shipment 0 part_2 (gasket_part): "
                                                      "no good part of this type available"},
                            false)
                  .empty());
}

// A result written before lost_by_cause existed: the causes come back from its shipments' JSON
// and its lost lines, the same as lost_by_cause on the scored game.
TEST(LostByCause, OfAnOlderResultFromItsShipmentsAndLostLines) {
  const auto o = three_part_order("order_0", 2);
  Delivery d = perfect_delivery(o);
  d.parts.pop_back();
  const TrialScore run = game(2, {d});
  const TrialScore perfect = game(2, {perfect_delivery(o), perfect_delivery(o, 1, 11.0)});
  const std::vector<std::string> notes{
      "order_0 shipment 0 part_2 (gasket_part): out of time",
      "order_0 shipment 1 part_0 (gear_part): no good part of this type available"};
  RunResult r;
  apply_score(r, run);  // the scorer's lines; raekit run puts the agent's notes before them
  ASSERT_FALSE(r.lost.empty());
  r.lost.insert(r.lost.begin(), notes.begin(), notes.end());
  // Through the JSON the sweep keeps (lost_by_cause empty, as in older results).
  const RunResult old = run_result_from_json(nlohmann::json::parse(to_json(r).dump()));
  const auto derived = lost_by_cause_of_result(old, perfect);
  ASSERT_TRUE(derived.has_value());
  EXPECT_EQ(*derived, lost_by_cause(run, perfect, notes, false));
  EXPECT_EQ(derived->at("out of time"), 5);
  EXPECT_EQ(derived->at("not delivered"), 6);
  // A score the shipments do not add up to (another weighting): nothing is derived.
  RunResult odd = old;
  odd.score += 1;
  EXPECT_FALSE(lost_by_cause_of_result(odd, perfect).has_value());
  // The shipment scores read back.
  const ShipmentScore s = shipment_score_from_json(old.shipments[0]);
  EXPECT_EQ(s.total(), run.orders[0].shipments[0].total());
  EXPECT_EQ(s.missing_by_type, run.orders[0].shipments[0].missing_by_type);
  EXPECT_TRUE(s.delivered);
}
