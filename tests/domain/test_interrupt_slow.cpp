// Order interruption (orders/interrupt.yaml): a later order pauses the one in progress, is
// delivered first, and the paused order resumes with what it had already placed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "domain/slow_helpers.hpp"

using namespace raekit;
using namespace raekit::domain::testing;

TEST(InterruptSlow, LaterOrderIsDeliveredFirstThenTheFirstResumes) {
  const std::string trace = trace_path("interrupt", 1);
  const auto r = run_with_trace(order_path("interrupt.yaml"), 1, trace);
  EXPECT_TRUE(r.success) << describe(r);
  EXPECT_EQ(r.score, r.max_score) << describe(r);

  std::vector<std::pair<std::string, int>> deliveries;  // (order, agv) in delivery order
  bool interrupted = false, paused = false;
  double announced_1 = -1, paused_at = -1;
  for (const auto& j : read_trace(trace)) {
    if (j.at("k") != "event") continue;
    const std::string e = j.at("event");
    if (e == "announcement" && j.at("order") == "order_1") announced_1 = j.at("t");
    if (e == "interruption") {
      interrupted = true;
      EXPECT_EQ(j.at("order"), "order_0");
      EXPECT_EQ(j.at("by"), "order_1");
    }
    if (e == "paused" && j.at("order") == "order_0") {
      paused = true;
      paused_at = j.at("t");
    }
    if (e == "delivery") deliveries.emplace_back(j.at("order"), j.at("agv"));
  }
  EXPECT_GE(announced_1, 0.0) << "order_1 is announced once a wanted product is on a tray";
  EXPECT_TRUE(interrupted);
  EXPECT_TRUE(paused) << "order_0 pauses (its stack ends) before order_1 starts";
  EXPECT_GE(paused_at, announced_1);
  ASSERT_EQ(deliveries.size(), 2u) << describe(r);
  EXPECT_EQ(deliveries[0].first, "order_1") << "the later order is delivered first";
  EXPECT_EQ(deliveries[1].first, "order_0");
  EXPECT_NE(deliveries[0].second, deliveries[1].second) << "order_0's tray waits on its AGV";
}
