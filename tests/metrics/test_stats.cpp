// Wilson intervals and Welford summaries against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "raekit/metrics/stats.hpp"

using namespace raekit::metrics;

TEST(Stats, WilsonKnownValues) {
  Interval i = wilson_interval(8, 10);
  EXPECT_NEAR(i.lo, 0.4902, 1e-4);
  EXPECT_NEAR(i.hi, 0.9433, 1e-4);
  i = wilson_interval(0, 20);
  EXPECT_DOUBLE_EQ(i.lo, 0.0);
  EXPECT_NEAR(i.hi, 0.1611, 1e-4);
  i = wilson_interval(20, 20);
  EXPECT_NEAR(i.lo, 0.8389, 1e-4);
  EXPECT_DOUBLE_EQ(i.hi, 1.0);
  i = wilson_interval(5, 10);  // symmetric around 0.5
  EXPECT_NEAR(i.lo, 0.2366, 1e-4);
  EXPECT_NEAR(i.hi, 0.7634, 1e-4);
  EXPECT_NEAR(i.lo + i.hi, 1.0, 1e-12);
}

TEST(Stats, WilsonOtherZ) {
  // 1/2 with z = 1: center 0.5, half = sqrt(0.125 + 0.0625) / 1.5 = 0.288675.
  const Interval i = wilson_interval(1, 2, 1.0);
  EXPECT_NEAR(i.lo, 0.5 - 0.288675, 1e-6);
  EXPECT_NEAR(i.hi, 0.5 + 0.288675, 1e-6);
}

TEST(Stats, WilsonEdgeCases) {
  const Interval e = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(e.lo, 0.0);
  EXPECT_DOUBLE_EQ(e.hi, 1.0);
  EXPECT_THROW((void)wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW((void)wilson_interval(-1, 2), std::invalid_argument);
  EXPECT_THROW((void)wilson_interval(1, 2, 0.0), std::invalid_argument);
}

TEST(Stats, SummaryOfAKnownVector) {
  // 2 4 4 4 5 5 7 9: mean 5, sum of squares 32, sample var 32/7.
  const Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.stddev, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_NEAR(s.stderr_, std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(s.stderr_, 0.755929, 1e-6);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
}

TEST(Stats, SummarySmallSamples) {
  const Summary e = summarize({});
  EXPECT_EQ(e.n, 0);
  EXPECT_DOUBLE_EQ(e.mean, 0.0);
  EXPECT_DOUBLE_EQ(e.stddev, 0.0);
  const Summary one = summarize({-3.5});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, -3.5);
  EXPECT_DOUBLE_EQ(one.stddev, 0.0);
  EXPECT_DOUBLE_EQ(one.stderr_, 0.0);
  EXPECT_DOUBLE_EQ(one.min, -3.5);
  EXPECT_DOUBLE_EQ(one.max, -3.5);
  EXPECT_THROW((void)summarize({1.0, NAN}), std::invalid_argument);
}

TEST(Stats, WelfordIsStableWithALargeOffset) {
  // 1e9 + {4, 7, 13, 16}: the naive sum-of-squares formula loses everything; variance is 30.
  const Summary s = summarize({1e9 + 4, 1e9 + 7, 1e9 + 13, 1e9 + 16});
  EXPECT_NEAR(s.mean, 1e9 + 10, 1e-6);
  EXPECT_NEAR(s.stddev, std::sqrt(30.0), 1e-6);
}

TEST(Stats, AccumulatorMatchesSummarize) {
  Accumulator a;
  for (double x : {1.0, 2.0, 3.0, 4.0}) a.add(x);
  const Summary s = a.summary();
  EXPECT_EQ(a.count(), 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.stddev, std::sqrt(5.0 / 3.0), 1e-12);
  const auto j = to_json(s);
  EXPECT_DOUBLE_EQ(j.at("stderr").get<double>(), s.stderr_);
}
