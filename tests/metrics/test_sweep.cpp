// Sweep aggregation: grouping, success interval, summaries.
#include <gtest/gtest.h>

#include <cmath>

#include "raekit/metrics/sweep.hpp"

using namespace raekit::metrics;

namespace {

RunResult run(const std::string& order, const std::string& engine, bool success, int score,
              double cost) {
  RunResult r;
  r.order = order;
  r.engine = engine;
  r.success = success;
  r.score = score;
  r.max_score = 10;
  r.cost = cost;
  r.sim_time = cost;
  r.finalize();
  return r;
}

}  // namespace

TEST(Sweep, GroupsByOrderAndEngineSorted) {
  std::vector<RunResult> runs;
  for (int i = 0; i < 8; ++i) runs.push_back(run("b.yaml", "rae", true, 10, 50.0));
  for (int i = 0; i < 2; ++i) runs.push_back(run("b.yaml", "rae", false, 4, 70.0));
  runs.push_back(run("a.yaml", "rae-plan", true, 10, 40.0));
  runs.push_back(run("b.yaml", "rae-plan", false, 0, 10.0));
  const auto g = aggregate_runs(runs);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].order, "a.yaml");
  EXPECT_EQ(g[1].order, "b.yaml");
  EXPECT_EQ(g[1].engine, "rae");
  EXPECT_EQ(g[2].engine, "rae-plan");

  const GroupStats& s = g[1];
  EXPECT_EQ(s.runs, 10);
  EXPECT_EQ(s.successes, 8);
  EXPECT_DOUBLE_EQ(s.success_rate(), 0.8);
  EXPECT_NEAR(s.success_ci.lo, 0.4902, 1e-4);
  EXPECT_NEAR(s.success_ci.hi, 0.9433, 1e-4);
  EXPECT_DOUBLE_EQ(s.score.mean, (8 * 10 + 2 * 4) / 10.0);
  EXPECT_DOUBLE_EQ(s.normalized_score.mean, 0.88);
  EXPECT_DOUBLE_EQ(s.efficiency.mean, 0.8 / 50.0);  // failures count as 0
  EXPECT_EQ(s.cost.n, 8);                           // successes only
  EXPECT_DOUBLE_EQ(s.cost.mean, 50.0);
  EXPECT_DOUBLE_EQ(s.sim_time.mean, (8 * 50.0 + 2 * 70.0) / 10.0);

  EXPECT_EQ(g[2].successes, 0);
  EXPECT_EQ(g[2].cost.n, 0);
  EXPECT_DOUBLE_EQ(g[2].efficiency.mean, 0.0);
  EXPECT_DOUBLE_EQ(g[2].success_ci.lo, 0.0);

  const auto j = to_json(g);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[1].at("successes").get<int>(), 8);
  EXPECT_NEAR(j[1].at("success_ci").at("hi").get<double>(), 0.9433, 1e-4);
}

TEST(Sweep, EmptyInputGivesNoGroups) { EXPECT_TRUE(aggregate_runs({}).empty()); }
