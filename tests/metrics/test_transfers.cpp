#include <sstream>

#include <gtest/gtest.h>

#include "raekit/common/error.hpp"
#include "raekit/metrics/transfers.hpp"

namespace {

using namespace raekit::metrics;

// A trace as domain::JsonlTrace writes it: one bin transfer by arm 2 (QC twice), one relay from
// arm 1 to arm 2 whose place fails (not placed), in stack 1; then the kit's delivery.
const char* kTrace = R"TR({"k":"stack_start","stack":1,"t":0.0,"task":"fulfil_order(o)"}
{"k":"decision","stack":1,"t":0.0,"task":"fill_slot(o, 0, 0)","chosen":"m_fill()"}
{"k":"decision","stack":1,"t":1.0,"task":"transfer(o, 0, 0)","chosen":"m_direct(2)"}
{"k":"decision","stack":1,"t":1.0,"task":"clear_hands()","chosen":"m_clear()"}
{"k":"decision","stack":1,"t":1.0,"task":"get_part(2, gear_part)","chosen":"m_from_bin(7)"}
{"k":"command_start","stack":1,"id":1,"t":1.0,"command":"move_above(2, 0.1, 0.2, 0.9, 0.0)"}
{"k":"command_end","stack":1,"id":1,"t":5.0,"command":"move_above(2, 0.1, 0.2, 0.9, 0.0)","status":"done"}
{"k":"command_start","stack":1,"id":2,"t":5.0,"command":"suction(2, 1)"}
{"k":"command_end","stack":1,"id":2,"t":5.2,"command":"suction(2, 1)","status":"done"}
{"k":"command_start","stack":1,"id":3,"t":5.2,"command":"approach(2, 0.115)"}
{"k":"command_end","stack":1,"id":3,"t":6.2,"command":"approach(2, 0.115)","status":"done"}
{"k":"command_start","stack":1,"id":4,"t":6.2,"command":"suction(2, 1)"}
{"k":"command_end","stack":1,"id":4,"t":6.4,"command":"suction(2, 1)","status":"done"}
{"k":"command_start","stack":1,"id":5,"t":6.4,"command":"retreat(2, 0.2)"}
{"k":"command_end","stack":1,"id":5,"t":8.4,"command":"retreat(2, 0.2)","status":"done"}
{"k":"decision","stack":1,"t":8.5,"task":"place_part(2, o, 0, 0)","chosen":"m_place()"}
{"k":"command_start","stack":1,"id":6,"t":8.5,"command":"move_above(2, 0.4, -2.9, 0.9, 0.0)"}
{"k":"command_end","stack":1,"id":6,"t":13.5,"command":"move_above(2, 0.4, -2.9, 0.9, 0.0)","status":"done"}
{"k":"command_start","stack":1,"id":7,"t":13.5,"command":"descend_to(2, 0.78)"}
{"k":"command_end","stack":1,"id":7,"t":16.5,"command":"descend_to(2, 0.78)","status":"done"}
{"k":"command_start","stack":1,"id":8,"t":16.5,"command":"suction(2, 0)"}
{"k":"command_end","stack":1,"id":8,"t":16.7,"command":"suction(2, 0)","status":"done"}
{"k":"command_start","stack":1,"id":9,"t":16.7,"command":"retreat(2, 0.1)"}
{"k":"command_end","stack":1,"id":9,"t":18.0,"command":"retreat(2, 0.1)","status":"done"}
{"k":"decision","stack":1,"t":18.0,"task":"check_part(o, 0, 0)","chosen":"m_qc_sense()"}
{"k":"command_start","stack":1,"id":10,"t":18.0,"command":"sense(quality_control_sensor_2)"}
{"k":"command_end","stack":1,"id":10,"t":18.1,"command":"sense(quality_control_sensor_2)","status":"done"}
{"k":"decision","stack":1,"t":18.5,"task":"fill_slot(o, 0, 1)","chosen":"m_fill()"}
{"k":"decision","stack":1,"t":18.5,"task":"transfer(o, 0, 1)","chosen":"m_relay(1, 2)"}
{"k":"decision","stack":1,"t":18.5,"task":"get_part(1, gear_part)","chosen":"m_from_bin(9)"}
{"k":"command_start","stack":1,"id":11,"t":18.5,"command":"move_above(1, 0.1, 1.2, 0.9, 0.0)"}
{"k":"command_end","stack":1,"id":11,"t":21.5,"command":"move_above(1, 0.1, 1.2, 0.9, 0.0)","status":"done"}
{"k":"command_start","stack":1,"id":12,"t":21.5,"command":"approach(1, 0.115)"}
{"k":"command_end","stack":1,"id":12,"t":22.5,"command":"approach(1, 0.115)","status":"done"}
{"k":"decision","stack":1,"t":22.5,"task":"place_part(2, o, 0, 1)","chosen":"m_place()"}
{"k":"command_start","stack":1,"id":13,"t":22.5,"command":"descend_to(2, 0.78)"}
{"k":"command_end","stack":1,"id":13,"t":24.5,"command":"descend_to(2, 0.78)","status":"failed"}
{"k":"decision","stack":1,"t":25.0,"task":"deliver_kit(o, 0)","chosen":"m_deliver()"}
{"k":"command_start","stack":1,"id":14,"t":25.0,"command":"deliver(2)"}
{"k":"command_end","stack":1,"id":14,"t":43.0,"command":"deliver(2)","status":"done"}
{"k":"stack_done","stack":1,"t":43.0,"task":"fulfil_order(o)"}
)TR";

TEST(Transfers, TraceSplitsIntoTransfersWithTheirPhases) {
  std::istringstream in(kTrace);
  const auto ts = transfers_of_trace(in);
  ASSERT_EQ(ts.size(), 2u);
  const Transfer& a = ts[0];
  EXPECT_EQ(a.kind, "bin");
  EXPECT_EQ(a.task, "transfer(o, 0, 0)");
  EXPECT_TRUE(a.placed);
  EXPECT_DOUBLE_EQ(a.start, 1.0);
  EXPECT_DOUBLE_EQ(a.end, 18.5);  // the next slot's decision: QC is part of the transfer
  EXPECT_NEAR(a.phases.at("transit_to_part"), 4.0, 1e-9);
  EXPECT_NEAR(a.phases.at("grasp"), 0.4, 1e-9);
  EXPECT_NEAR(a.phases.at("approach"), 1.0, 1e-9);
  EXPECT_NEAR(a.phases.at("lift"), 2.0, 1e-9);
  EXPECT_NEAR(a.phases.at("transit_to_tray"), 5.0, 1e-9);
  EXPECT_NEAR(a.phases.at("place"), 3.0, 1e-9);
  EXPECT_NEAR(a.phases.at("release"), 0.2, 1e-9);
  EXPECT_NEAR(a.phases.at("retreat"), 1.3, 1e-9);
  EXPECT_NEAR(a.phases.at("qc"), 0.1, 1e-9);
  // 17.5 s of span, 17.0 s of commands: the decisions' gaps.
  EXPECT_NEAR(a.phases.at("idle"), 0.5, 1e-9);

  const Transfer& b = ts[1];
  EXPECT_EQ(b.kind, "relay");
  EXPECT_FALSE(b.placed);  // the descent failed, no release
  EXPECT_DOUBLE_EQ(b.end, 25.0);  // deliver_kit ends it; the delivery is not a transfer's
}

TEST(Transfers, StatisticsCountPlacedTransfersOnly) {
  std::istringstream in(kTrace);
  const auto stats = transfer_stats(transfers_of_trace(in));
  ASSERT_EQ(stats.count("bin"), 1u);
  EXPECT_EQ(stats.count("relay"), 0u);
  EXPECT_EQ(stats.at("bin").total.n, 1);
  EXPECT_DOUBLE_EQ(stats.at("bin").total.median, 17.5);
  EXPECT_NEAR(stats.at("bin").phases.at("transit_to_tray").p95, 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(stats.at("bin").phases.at("discard").median, 0.0);
  const auto j = to_json(stats);
  EXPECT_EQ(j["bin"]["n"], 1);
  EXPECT_NEAR(j["bin"]["phases"]["place"]["median"].get<double>(), 3.0, 1e-9);
}

TEST(Transfers, QuantilesInterpolateBetweenOrderStatistics) {
  const Quantiles q = quantiles({4, 1, 3, 2, 5});
  EXPECT_EQ(q.n, 5);
  EXPECT_DOUBLE_EQ(q.median, 3.0);
  EXPECT_DOUBLE_EQ(q.p95, 4.8);  // 0.95 x 4 = 3.8: between the 4th (4) and 5th (5)
  EXPECT_DOUBLE_EQ(q.mean, 3.0);
  EXPECT_EQ(quantiles({}).n, 0);
  EXPECT_DOUBLE_EQ(quantiles({}).median, 0.0);
}

TEST(Transfers, ABadLineIsBadInputWithItsLine) {
  std::istringstream in("{\"k\":\"stack_start\",\"t\":0}\nnot json\n");
  try {
    (void)transfers_of_trace(in, "t.jsonl");
    FAIL() << "no error";
  } catch (const raekit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.jsonl:2"), std::string::npos) << e.what();
  }
  std::istringstream no_k("[1, 2]\n");
  EXPECT_THROW((void)transfers_of_trace(no_k), raekit::InputError);
}

}  // namespace
