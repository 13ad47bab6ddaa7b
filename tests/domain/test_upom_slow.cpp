// UPOM on the kitting cell: the engine and its parameters, the cost-to-go at a depth cut, the
// decisions in the trace (visits, values, the nested nodes UCT explored) with their outcomes, and
// results independent of the thread count. Slow: whole runs with kitting rollouts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "raekit/common/error.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/domain/engines.hpp"
#include "raekit/domain/rollout.hpp"
#include "raekit/domain/run.hpp"
#include "domain/slow_helpers.hpp"

using namespace raekit;
using namespace raekit::domain;

namespace {

metrics::RunResult run_upom(const std::string& order, std::uint64_t seed, std::size_t threads,
                            const std::string& trace = "") {
  RunOptions o;
  o.order = domain::testing::order_path(order);
  o.engine = "upom";
  o.seed = seed;
  o.quiet = true;
  o.trace = trace;
  o.upom.threads = threads;
  o.upom.rollouts = 4;  // half the default: the slow suite's time
  return run_order(o);
}

}  // namespace

TEST(UpomKitting, EngineIsRegisteredWithItsParameters) {
  EXPECT_TRUE(engine_known("upom"));
  EXPECT_THROW((void)make_selector("upom", SelectorContext{}), InputError);
  RunOptions o;
  o.engine = "upom";
  const ParamSet ps = o.engine_params();
  EXPECT_EQ(ps.names(),
            "rollouts, depth, exploration, utility, heuristic, batch, threads, budget, "
            "strict_budget, horizon, max_stack, belt_prior, drop_prior, rollout_physics, "
            "shadow_physics");
  ps.set("rollouts=5");
  ps.set("threads=1");
  ps.set("belt_prior=false");
  EXPECT_EQ(o.upom.rollouts, 5u);
  EXPECT_EQ(o.upom.threads, 1u);
  EXPECT_FALSE(o.rollout_arrivals);
  EXPECT_EQ(o.plan.threads, RunOptions{}.plan.threads);  // rae-plan's options are its own
}

// The heuristic at a depth cut: the slots the cut task still has to fill times the transfer
// cost, a pending slot of the type an arm holds counting half.
TEST(UpomKitting, CostToGoCountsThePendingSlotsOfTheTask) {
  Belief b;
  orders::Order o;
  o.id = "o";
  o.destinations = {"agv1"};
  for (const char* type : {"gear_part", "gear_part", "pulley_part"}) {
    orders::Product p;
    p.name = type;
    p.type = type;
    o.products.push_back(p);
  }
  b.announce(o);
  using acting::Task;
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"transfer", {"o", 0, 1}}, b, 30.0), 30.0);
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"place_part", {1, "o", 0, 2}}, b, 30.0), 30.0);
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"build_kit", {"o", 0}}, b, 30.0), 90.0);
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"fulfil_order", {"o"}}, b, 30.0), 90.0);
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"get_part", {1, "gear_part"}}, b, 30.0), 0.0);
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"transfer", {"other", 0, 1}}, b, 30.0), 0.0);
  b.kits.at(0).slots.at(0).state = SlotState::Placed;
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"transfer", {"o", 0, 0}}, b, 30.0), 0.0);
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"build_kit", {"o", 0}}, b, 30.0), 60.0);
  const int gear = b.add_part("gear_part", Pose{}, Where::Held);
  b.mark_held(2, gear);
  EXPECT_DOUBLE_EQ(kitting_cost_to_go(Task{"build_kit", {"o", 0}}, b, 30.0), 45.0);
}

// Every planned decision is traced with UCT's statistics: each candidate's visits (summing to
// the rollouts) and mean value, the nested nodes (at most 8, the most visited first) and the
// outcome of the chosen method; the result's planning counters agree with the trace.
// orders/uncertain_relay.yaml: its transfer decision (m_direct(2) or m_relay(1, 2)) has nested
// choices in the rollouts (place_part's m_place / m_place_again, the relay's get_part), unlike
// default.yaml's decisions, whose rollouts meet none (docs/upom.md, "Measured").
TEST(UpomKittingSlow, TraceHasVisitsValuesAndNestedNodes) {
  const auto dir = std::filesystem::temp_directory_path() / "raekit_upom";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "uncertain_relay_upom.jsonl").string();
  const metrics::RunResult r = run_upom("uncertain_relay.yaml", 1, 2, path);
  auto [decided, happened] = domain::testing::planned_decisions(domain::testing::read_trace(path));
  ASSERT_FALSE(decided.empty());
  EXPECT_EQ(r.planned_decisions, static_cast<long>(decided.size()));
  EXPECT_EQ(r.rollouts, 4 * static_cast<long>(decided.size()));
  bool nested = false;
  bool transfer_nested = false;  // the transfer decision explored place_part below m_direct(2)
  for (const auto& [d, e] : decided) {
    EXPECT_EQ(e["engine"], "upom");
    EXPECT_EQ(e["rollouts"], 4);
    EXPECT_EQ(e["batches"], 2);
    std::size_t visits = 0;
    for (const auto& c : e["candidates"]) visits += c["visits"].get<std::size_t>();
    EXPECT_EQ(visits, 4u) << e.dump();
    const auto chosen = e["chosen"].get<std::size_t>();
    EXPECT_EQ(e["method"], e["candidates"][chosen]["method"]);
    EXPECT_GE(e["candidates"][chosen]["visits"].get<int>(), 1);
    EXPECT_LE(e["nodes"].size(), 8u);
    std::size_t previous = 1000;
    for (const auto& n : e["nodes"]) {
      const auto v = n["visits"].get<std::size_t>();
      EXPECT_LE(v, previous);
      previous = v;
      std::size_t arms = 0;
      for (const auto& a : n["arms"]) arms += a["visits"].get<std::size_t>();
      EXPECT_EQ(arms, v) << n.dump();
      nested = true;
      transfer_nested |= e["task"] == "transfer(order_0, 0, 0)" &&
                         n["task"] == "place_part(2, order_0, 0, 0)";
    }
    ASSERT_TRUE(happened.count(d)) << "no outcome for decision " << d << ": " << e.dump();
    EXPECT_EQ(happened[d]["method"], e["method"]);
  }
  EXPECT_TRUE(nested);  // some rollout made a nested choice among several candidates
  EXPECT_TRUE(transfer_nested);
  std::printf("upom uncertain_relay seed 1 (4 rollouts): %s, cost %.1f, sim %.1f s, planning %.1f s, "
              "%zu decisions\n",
              r.success ? "success" : "incomplete", r.cost, r.sim_time, r.planning_time,
              decided.size());
}

// Same order and seed: the same metrics with 1 and 2 rollout threads (fixed batches).
TEST(UpomKittingSlow, ResultsDoNotDependOnThreads) {
  const metrics::RunResult a = run_upom("default.yaml", 2, 1);
  const metrics::RunResult b = run_upom("default.yaml", 2, 2);
  domain::testing::expect_same_metrics(a, b);
}
