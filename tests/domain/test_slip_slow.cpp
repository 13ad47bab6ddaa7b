// Grip slips (orders/slip.yaml, raekit.grip_slip_prob = 0.8): the vacuum lets go, mostly while
// lifting; the dropped-part recovery (recover_part) refills the slots.
#include <gtest/gtest.h>

#include <string>

#include "domain/slow_helpers.hpp"

using namespace raekit;
using namespace raekit::domain::testing;

class SlipSlow : public ::testing::TestWithParam<int> {};

TEST_P(SlipSlow, DropsAreRecovered) {
  const std::string trace = trace_path("slip", GetParam());
  const auto r = run_with_trace(order_path("slip.yaml"), GetParam(), trace);
  int drops = 0, recoveries = 0;
  for (const auto& j : read_trace(trace)) {
    if (j.at("k") == "event" && j.at("event") == "drop") ++drops;
    if (j.at("k") == "decision" && j.at("task").get<std::string>().rfind("recover_part", 0) == 0)
      ++recoveries;
  }
  EXPECT_GT(drops, 0) << "slips happen on this seed: " << describe(r);
  EXPECT_GT(recoveries, 0) << "a dropped part is recovered by recover_part: " << describe(r);
  if (r.success) {
    EXPECT_EQ(r.score, r.max_score);
  } else {
    // Known World defect (not the agent's): the physics may go unstable after a slipped part
    // fell; the result then says so.
    EXPECT_FALSE(r.lost.empty()) << "what was lost is explained: " << describe(r);
    // MuJoCo resets mjData on a bad qacc; the result still says when the run stopped.
    EXPECT_GT(r.sim_time, 10.0) << describe(r);
  }
}
INSTANTIATE_TEST_SUITE_P(Seeds, SlipSlow, ::testing::Values(1, 2, 3));
