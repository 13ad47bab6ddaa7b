// Discard mid-motion (orders/faulty.yaml; on seed 2 the faulty gear is picked): the faulty gear
// picked back from the tray is let go while the arm moves over the discard area, falls there
// (physics), and another gear replaces it.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "domain/slow_helpers.hpp"
#include "raekit/domain/belief.hpp"

using namespace raekit;
using namespace raekit::domain::testing;

TEST(DiscardSlow, FaultyPartIsLetGoWhileTheArmMoves) {
  const std::string trace = trace_path("discard", 2);
  std::vector<sim::PartState> faulty;  // ground truth of the faulty parts (the test's own read)
  double last = -1.0;
  domain::RunHooks hooks;
  hooks.on_tick = [&](const sim::World& w, const domain::RunStatus&) {
    if (w.time() - last < 0.5) return;
    last = w.time();
    faulty.clear();
    for (const auto& p : w.ground_truth().parts)
      if (p.faulty) faulty.push_back(p);
  };
  const auto r = run_with_trace(order_path("faulty.yaml"), 2, trace, hooks);
  EXPECT_TRUE(r.success) << describe(r);

  // Stacks of let_go events, and the arm motions running (start..end) on each arm.
  std::map<long, std::string> stack_task;
  struct Motion {
    double t0 = 0, t1 = 1e9;
    int arm = 0;
    long stack = 0;
  };
  std::map<long, Motion> motions;  // by command id
  std::vector<std::pair<double, long>> let_go_suctions;  // (t, stack)
  int let_go_events = 0;
  for (const auto& j : read_trace(trace)) {
    const std::string k = j.at("k");
    if (k == "stack_start") stack_task[j.at("stack")] = j.at("task");
    if (k == "event" && j.at("event") == "let_go") ++let_go_events;
    if (k == "command_start") {
      const std::string c = j.at("command");
      const long stack = j.at("stack");
      if (c.rfind("move_above(", 0) == 0)
        motions[j.at("id")] = Motion{j.at("t"), 1e9, c[11] - '0', stack};
      if (c.rfind("suction(", 0) == 0 && c.find(", 0)") != std::string::npos &&
          stack_task[stack].rfind("let_go", 0) == 0)
        let_go_suctions.emplace_back(j.at("t"), stack);
    }
    if (k == "command_end" && motions.count(j.at("id"))) motions[j.at("id")].t1 = j.at("t");
  }
  EXPECT_GE(let_go_events, 1) << describe(r);
  ASSERT_FALSE(let_go_suctions.empty()) << "the suction goes off in a let_go event's stack";
  for (const auto& [t, stack] : let_go_suctions) {
    const int arm = stack_task[stack].at(7) - '0';  // "let_go(1)"
    bool during = false;
    for (const auto& [id, m] : motions)
      if (m.arm == arm && m.stack != stack && m.t0 < t && t < m.t1) during = true;
    EXPECT_TRUE(during) << "suction off at t=" << t << " while a move_above of arm " << arm
                        << " runs";
  }
  // The faulty gear fell off the trays and out of the bins (and off the belt).
  ASSERT_FALSE(faulty.empty());
  for (const auto& p : faulty)
    EXPECT_EQ(domain::Belief::locate(p.pose.xyz, nullptr), domain::Where::Unknown)
        << p.name << " at " << p.pose.xyz.transpose();
}
