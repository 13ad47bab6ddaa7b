// Grip slips (orders/slip.yaml, raekit.grip_slip_prob = 0.8): the vacuum lets go, mostly while
// lifting; the dropped-part recovery (recover_part) refills the slots.
#include <gtest/gtest.h>

#include <string>

#include "domain/slow_helpers.hpp"

using namespace raekit;
using namespace raekit::domain::testing;

class SlipSlow : public ::testing::TestWithParam<int> {};

// Each seed slips (measured: 23, 5 and 18 drops on seeds 1, 2, 3), every drop is answered by a
// recover_part decision, and the recoveries fill all three slots: full score (9/9) on each seed.
// A bad acceleration after a slipped gear fell is re-seated by the World (WorldOptions::recover,
// a warning on seeds 2 and 3), so it no longer excuses an unfinished kit.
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
  EXPECT_GE(recoveries, drops) << "each drop is recovered by recover_part: " << describe(r);
  EXPECT_TRUE(r.success) << describe(r);
  EXPECT_EQ(r.max_score, 9);
  EXPECT_EQ(r.score, 9) << "the dropped parts were replaced: " << describe(r);
  EXPECT_TRUE(r.lost.empty()) << describe(r);
}
INSTANTIATE_TEST_SUITE_P(Seeds, SlipSlow, ::testing::Values(1, 2, 3));
