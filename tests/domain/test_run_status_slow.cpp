// The run's status for viewers (RunHooks::on_tick): per-arm activity from the agenda and the
// score of the deliveries so far. Slow: a whole run of the bundled default order.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "raekit/domain/run.hpp"

using namespace raekit;

TEST(DomainRunStatusSlow, ArmActivityAndScoreSoFarFollowTheRun) {
  domain::RunOptions o;
  o.order = std::string(RAEKIT_SOURCE_DIR) + "/orders/default.yaml";
  o.seed = 1;
  o.quiet = true;
  std::set<std::string> commands[2];
  std::set<std::string> tasks[2];
  long waits[2] = {0, 0};  // ticks an arm was shown sensing or waiting
  int ticks = 0, score_before_delivery = -1, last_score = -1, last_max = -1, deliveries = 0;
  double last_time = -1.0;
  bool time_monotonic = true;
  domain::RunHooks hooks;
  hooks.on_tick = [&](const sim::World& w, const domain::RunStatus& st) {
    ++ticks;
    time_monotonic = time_monotonic && st.time > last_time && st.time == w.time();
    last_time = st.time;
    for (int a = 0; a < 2; ++a) {
      const auto& act = st.arms[a];
      if (act.task.empty()) {
        EXPECT_TRUE(act.command.empty());
        continue;
      }
      EXPECT_FALSE(act.method.empty()) << act.task;
      // The command drives this arm (its first argument is the arm number), or it is a sense or
      // a wait run for it (ArmActivityTracker): the QC check of a part just placed.
      const std::string name = act.command.substr(0, act.command.find('('));
      if (name == "sense" || name == "wait")
        ++waits[a];
      else
        EXPECT_NE(act.command.find("(" + std::to_string(a + 1)), std::string::npos) << act.command;
      commands[a].insert(act.command.substr(0, act.command.find('(')));
      tasks[a].insert(act.task.substr(0, act.task.find('(')));
    }
    if (st.deliveries == 0) score_before_delivery = st.score;
    deliveries = st.deliveries;
    last_score = st.score;
    last_max = st.max_score;
  };
  const auto r = domain::run_order(o, hooks);
  EXPECT_GT(ticks, 1000);
  EXPECT_TRUE(time_monotonic);
  // Some arm moved, gripped and placed, seen through the status.
  std::set<std::string> all;
  for (const auto& c : commands) all.insert(c.begin(), c.end());
  EXPECT_TRUE(all.count("move_above")) << all.size();
  EXPECT_TRUE(all.count("suction"));
  EXPECT_TRUE(all.count("approach"));
  // The QC checks after each place show on an arm: it is not "idle" while it waits over the tray.
  EXPECT_GT(waits[0] + waits[1], 0);
  // Nothing scores before the first delivery; after the last tick the score so far is the run's.
  EXPECT_EQ(score_before_delivery, 0);
  EXPECT_EQ(deliveries, 1);
  EXPECT_EQ(last_score, r.score);
  EXPECT_EQ(last_max, r.max_score);
}

TEST(DomainRunStatusSlow, HooksDoNotChangeTheResult) {
  domain::RunOptions o;
  o.order = std::string(RAEKIT_SOURCE_DIR) + "/orders/drop.yaml";
  o.seed = 2;
  o.quiet = true;
  const auto plain = domain::run_order(o);
  domain::RunHooks hooks;
  long n = 0;
  hooks.on_tick = [&](const sim::World&, const domain::RunStatus&) { ++n; };
  const auto hooked = domain::run_order(o, hooks);
  EXPECT_GT(n, 0);
  EXPECT_EQ(plain.score, hooked.score);
  EXPECT_EQ(plain.sim_time, hooked.sim_time);
  EXPECT_EQ(plain.cost, hooked.cost);
  EXPECT_EQ(plain.decisions, hooked.decisions);
}
