// UPOM on the toy domain (no simulation): UCT over the refinement tree through the nested engine
// rollouts of RAE-Plan, with the nested choices from the shared statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planning/toy_domain.hpp"
#include "raekit/common/params.hpp"
#include "raekit/planning/engine_rollout.hpp"
#include "raekit/planning/rae_plan.hpp"
#include "raekit/planning/upom.hpp"

using namespace raekit;
using namespace raekit::acting;
using namespace raekit::planning::testing;
using planning::UpomOptions;
using planning::UpomSelector;

namespace {

UpomOptions uopts(std::size_t threads, std::size_t rollouts, std::size_t batch = 1) {
  UpomOptions o;
  o.threads = threads;
  o.rollouts = rollouts;
  o.batch = batch;
  return o;
}

/// m_flat: one command of cost 5. m_deep: a command of cost 1, then subtask u, which three slow
/// methods (cost 20) and a fast one (cost 1, the third) refine: the optimum is m_deep with
/// u_fast (cost 2), but with arbitrary nested choices m_deep costs 16.25 on average (expected
/// efficiency 1/4 * 1/2 + 3/4 * 1/21 = 0.161 against m_flat's 0.2).
struct Nested {
  MethodLibrary lib;
  ToyModel model;
  Nested() {
    lib.add(method("m_flat", "t", {cmd("mid")}));
    lib.add(method("m_deep", "t", {cmd("a"), subtask("u")}));
    lib.add(method("u_slow0", "u", {cmd("slow")}));
    lib.add(method("u_slow1", "u", {cmd("slow")}));
    lib.add(method("u_fast", "u", {cmd("fast")}));
    lib.add(method("u_slow2", "u", {cmd("slow")}));
    model.cost = {{"mid", 5.0}, {"a", 1.0}, {"slow", 20.0}, {"fast", 1.0}};
  }
  [[nodiscard]] planning::RolloutFn rollout() const {
    return planning::make_engine_rollout(lib, model.factory());
  }
};

std::size_t decide(acting::MethodSelector& sel, const MethodLibrary& lib) {
  Toy state;
  return sel.choose({"t", {}}, lib.instances({"t", {}}, state), state, ChoiceContext{});
}

}  // namespace

// The case: an arbitrary nested choice makes the good method look bad. RAE-Plan with
// b x k = 2 x 16 = 32 rollouts prefers m_flat under either utility; UPOM finds m_deep with
// u_fast from 14 rollouts on with sequential UCT (batch 1), from 17 with the default batch of 2,
// from 33 with batches of 4, and keeps it.
TEST(Upom, FindsTheOptimumANestedArbitraryChoiceHidesWithFewerRollouts) {
  const Nested d;
  for (auto u : {planning::Utility::success_then_efficiency,
                 planning::Utility::expected_efficiency}) {
    planning::RaePlanOptions o;
    o.threads = 1;
    o.samples = 16;
    o.breadth = 0;
    o.max_rollouts = 0;
    o.utility = u;
    planning::RaePlanSelector plan(d.rollout(), o, 1);
    EXPECT_EQ(decide(plan, d.lib), 0u) << planning::to_string(u);
    EXPECT_EQ(plan.records().at(0).rollouts, 32u);
  }
  // The first rollout count from which UPOM chooses m_deep for every count up to `up_to`.
  const auto first = [&](std::size_t batch, std::size_t up_to) {
    std::size_t f = 0;
    for (std::size_t n = up_to; n >= 1; --n) {
      UpomSelector upom(d.rollout(), uopts(2, n, batch), 1);
      if (decide(upom, d.lib) != 1u) break;
      f = n;
    }
    return f;
  };
  EXPECT_EQ(first(1, 32), 14u);
  EXPECT_EQ(first(2, 32), 17u);  // the default batch
  EXPECT_EQ(first(4, 64), 33u);  // a batch reads a tree up to 3 rollouts old

  UpomSelector upom(d.rollout(), uopts(1, 32), 1);
  EXPECT_EQ(decide(upom, d.lib), 1u);
  const auto& r = upom.records().at(0);
  EXPECT_EQ(r.rollouts, 32u);
  EXPECT_EQ(r.batches, 32u);
  EXPECT_EQ(r.estimates[0].visits + r.estimates[1].visits, 32u);
  EXPECT_DOUBLE_EQ(r.estimates[0].value, 0.2);  // m_flat: always 1/5
  // The nested node u (second refinement): a node's value is the utility of the rest of the
  // rollout from its choice, 1/1 for u_fast, 1/20 for a slow one; u_fast gets most visits.
  ASSERT_FALSE(r.nodes.empty());
  const planning::UpomNode& u = r.nodes[0];
  EXPECT_EQ(u.task, "u()");
  EXPECT_EQ(u.at, 1u);
  EXPECT_EQ(u.visits, r.estimates[1].visits);
  ASSERT_EQ(u.arms.size(), 4u);
  for (const auto& a : u.arms) {
    EXPECT_DOUBLE_EQ(a.value, a.method == "u_fast()" ? 1.0 : 0.05) << a.method;
    if (a.method != "u_fast()") {
      EXPECT_LT(2 * a.visits, u.arms[2].visits) << a.method;
    }
  }
  EXPECT_EQ(u.arms[2].method, "u_fast()");  // arms in the order first chosen
  EXPECT_EQ(upom.stats().decisions, 1u);
  EXPECT_EQ(upom.stats().rollouts, 32u);
}

// A batch's rollouts read the same tree; at the root each sees the earlier ones of its batch as
// visits of value 0 (virtual loss), so one batch of 4 over two candidates visits each twice;
// at a nested node with untried candidates the i-th rollout of a batch takes the i-th of them
// (mod their number), so the batch tries both of u's methods under each root candidate.
TEST(Upom, ABatchSpreadsOverTheCandidatesByVirtualLoss) {
  MethodLibrary lib;
  lib.add(method("m_x", "t", {subtask("u")}));
  lib.add(method("m_y", "t", {subtask("u")}));
  lib.add(method("u_a", "u", {cmd("ua")}));
  lib.add(method("u_b", "u", {cmd("ub")}));
  ToyModel model;
  UpomSelector upom(planning::make_engine_rollout(lib, model.factory()), uopts(2, 4, 4), 3);
  (void)decide(upom, lib);
  const auto& r = upom.records().at(0);
  EXPECT_EQ(r.batches, 1u);
  EXPECT_EQ(r.estimates[0].visits, 2u);
  EXPECT_EQ(r.estimates[1].visits, 2u);
  ASSERT_EQ(r.nodes.size(), 2u);  // u under m_x, u under m_y (open loop: keyed by the path)
  EXPECT_EQ(r.nodes_total, 2u);
  for (const auto& n : r.nodes) {
    ASSERT_EQ(n.arms.size(), 2u);
    EXPECT_EQ(n.arms[0].visits, 1u);
    EXPECT_EQ(n.arms[1].visits, 1u);
  }
}

// The depth cut (d_max refinements): m_a spends 3, then its subtask u is the second refinement.
// With depth 1 the rollout stops there: heuristic none values it 1/3 (the rest free, the paper's
// h = infinity), cost-to-go 1/(3 + h) with the rollout's estimate h = 7; success utility 1.
// m_b (cost 2, no subtask) is never cut.
TEST(Upom, TheDepthCutIsValuedByTheHeuristic) {
  MethodLibrary lib;
  lib.add(method("m_a", "t", {cmd("a"), subtask("u")}));
  lib.add(method("m_b", "t", {cmd("b")}));
  lib.add(method("u_1", "u", {cmd("c")}));
  ToyModel model;
  model.cost = {{"a", 3.0}, {"b", 2.0}, {"c", 4.0}};
  planning::EngineRolloutOptions eo;
  eo.cost_to_go = [](const Task& t, const State&) { return t.name == "t" ? 7.0 : -1.0; };
  const auto rollout = planning::make_engine_rollout(lib, model.factory(), eo);
  struct Case {
    std::size_t depth;
    planning::UpomUtility utility;
    planning::UpomHeuristic heuristic;
    double value_a;
    std::size_t cuts_a;
  };
  using planning::UpomHeuristic;
  using planning::UpomUtility;
  for (const Case& c : {Case{1, UpomUtility::efficiency, UpomHeuristic::none, 1.0 / 3.0, 1},
                        Case{1, UpomUtility::efficiency, UpomHeuristic::cost_to_go, 0.1, 1},
                        Case{1, UpomUtility::success, UpomHeuristic::cost_to_go, 1.0, 1},
                        Case{2, UpomUtility::efficiency, UpomHeuristic::none, 1.0 / 7.0, 0}}) {
    UpomOptions o = uopts(1, 2, 2);  // one batch: one rollout each
    o.depth = c.depth;
    o.utility = c.utility;
    o.heuristic = c.heuristic;
    UpomSelector upom(rollout, o, 1);
    (void)decide(upom, lib);
    const auto& e = upom.records().at(0).estimates;
    EXPECT_EQ(e[0].visits, 1u);
    EXPECT_DOUBLE_EQ(e[0].value, c.value_a) << c.depth << " " << to_string(c.heuristic);
    EXPECT_EQ(e[0].cuts, c.cuts_a);
    EXPECT_EQ(e[0].successes, 1u - c.cuts_a);
    EXPECT_EQ(e[1].cuts, 0u);
    EXPECT_DOUBLE_EQ(e[1].value, c.utility == UpomUtility::success ? 1.0 : 0.5);
  }
}

// Efficiency takes the cheap risky method (1/1 70% of the time: ~0.7 > 1/4), success the safe
// one.
TEST(Upom, UtilityEfficiencyOrSuccess) {
  MethodLibrary lib;
  lib.add(method("m_risky", "t", {cmd("flaky0")}));
  lib.add(method("m_safe", "t", {cmd("safe")}));
  ToyModel model;
  model.cost = {{"flaky0", 1.0}, {"safe", 4.0}};
  model.fail_p = {{"flaky0", 0.3}};
  auto choice = [&](planning::UpomUtility u) {
    UpomOptions o = uopts(2, 32, 4);
    o.utility = u;
    UpomSelector upom(planning::make_engine_rollout(lib, model.factory()), o, 3);
    const std::size_t c = decide(upom, lib);
    const auto& e = upom.records().at(0).estimates;
    EXPECT_EQ(e[1].success_rate, 1.0);
    EXPECT_GT(e[0].success_rate, 0.0);
    EXPECT_LT(e[0].success_rate, 1.0);
    return c;
  };
  EXPECT_EQ(choice(planning::UpomUtility::efficiency), 0u);
  EXPECT_EQ(choice(planning::UpomUtility::success), 1u);
}

namespace {
struct UpomRun {
  std::vector<planning::UpomDecisionRecord> records;
  std::vector<std::string> trace;
  std::vector<bool> outcomes;
};
UpomRun run_stochastic(std::size_t threads, std::uint64_t seed = 99) {
  Stochastic d;
  Toy state;
  UpomSelector upom(planning::make_engine_rollout(d.lib, d.model.factory()), uopts(threads, 16, 4),
                    seed);
  UpomRun r;
  r.outcomes = run_real(d.lib, d.model, upom, 5, state, &r.trace);
  r.records = upom.records();
  return r;
}
}  // namespace

// Rollouts in fixed batches merged in rollout order: the same decisions, visit counts and
// values (bitwise) for 1, 2 and 4 threads.
TEST(Upom, ResultsDoNotDependOnThreads) {
  const UpomRun one = run_stochastic(1);
  ASSERT_GE(one.records.size(), 5u);
  bool fractional = false;  // stochastic estimates: the comparison could fail
  for (const auto& rec : one.records)
    for (const auto& e : rec.estimates) fractional |= e.success_rate > 0.0 && e.success_rate < 1.0;
  EXPECT_TRUE(fractional);
  for (std::size_t threads : {2u, 4u}) {
    const UpomRun other = run_stochastic(threads);
    EXPECT_EQ(one.trace, other.trace);
    EXPECT_EQ(one.outcomes, other.outcomes);
    ASSERT_EQ(one.records.size(), other.records.size());
    for (std::size_t i = 0; i < one.records.size(); ++i) {
      const auto& a = one.records[i];
      const auto& b = other.records[i];
      EXPECT_EQ(a.chosen, b.chosen);
      EXPECT_EQ(a.rollouts, b.rollouts);
      ASSERT_EQ(a.estimates.size(), b.estimates.size());
      for (std::size_t c = 0; c < a.estimates.size(); ++c) {
        EXPECT_EQ(a.estimates[c].visits, b.estimates[c].visits);
        EXPECT_EQ(a.estimates[c].value, b.estimates[c].value);  // bitwise
      }
      ASSERT_EQ(a.nodes.size(), b.nodes.size());
      for (std::size_t n = 0; n < a.nodes.size(); ++n) {
        EXPECT_EQ(a.nodes[n].task, b.nodes[n].task);
        EXPECT_EQ(a.nodes[n].visits, b.nodes[n].visits);
        ASSERT_EQ(a.nodes[n].arms.size(), b.nodes[n].arms.size());
        for (std::size_t k = 0; k < a.nodes[n].arms.size(); ++k)
          EXPECT_EQ(a.nodes[n].arms[k].value, b.nodes[n].arms[k].value);
      }
    }
  }
  // Another seed changes the estimates: the streams come from the seed.
  const UpomRun seed100 = run_stochastic(2, 100);
  bool differs = false;
  for (std::size_t i = 0; i < std::min(one.records.size(), seed100.records.size()); ++i)
    for (std::size_t c = 0; c < one.records[i].estimates.size(); ++c)
      differs |= one.records[i].estimates[c].value != seed100.records[i].estimates[c].value;
  EXPECT_TRUE(differs);
}

TEST(Upom, SingleCandidateIsTrivialAndPlanTaskLeavesChoicesToRae) {
  const Nested d;
  int calls = 0;
  auto counting = [&, inner = d.rollout()](const planning::RolloutRequest& r) {
    ++calls;
    return inner(r);
  };
  UpomOptions o = uopts(1, 4);
  o.plan_task = [](const Task& t) { return t.name != "t"; };
  UpomSelector upom(counting, o, 5);
  Toy state;
  const auto cands = d.lib.instances({"t", {}}, state);
  EXPECT_EQ(upom.choose({"t", {}}, {cands[1]}, state, ChoiceContext{}), 0u);
  EXPECT_EQ(upom.stats().trivial_decisions, 1u);
  ChoiceContext ctx;
  ctx.decision = 3;
  EXPECT_EQ(upom.choose({"t", {}}, cands, state, ctx), planning::ArbitrarySelector(5).pick(3, 2));
  EXPECT_EQ(upom.stats().unplanned, 1u);
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(upom.records().empty());
}

TEST(Upom, RolloutsDoNotTouchTheRealStateAndSeedsArePerRollout) {
  MethodLibrary lib;
  lib.add(method("m_a", "t", {cmd("use"), cmd("deliver")}, has_parts()));
  lib.add(method("m_b", "t", {cmd("use"), cmd("deliver"), cmd("deliver")}, has_parts()));
  ToyModel model;
  std::vector<std::uint64_t> seeds;
  auto recording = [&, inner = planning::make_engine_rollout(lib, model.factory())](
                       const planning::RolloutRequest& r) {
    seeds.push_back(r.seed);
    EXPECT_TRUE(r.nested);
    return inner(r);
  };
  UpomSelector upom(recording, uopts(1, 4, 2), 7);
  Toy state;
  ChoiceContext ctx;
  ctx.decision = 9;
  EXPECT_EQ(upom.choose({"t", {}}, lib.instances({"t", {}}, state), state, ctx), 0u);
  EXPECT_EQ(state.parts, 1);
  EXPECT_EQ(state.delivered, 0);
  EXPECT_DOUBLE_EQ(upom.records().at(0).estimates[1].mean_cost, 3.0);
  ASSERT_EQ(seeds.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(seeds[i], planning::upom_rollout_seed(7, 9, i));
}

TEST(Upom, OptionsValidateAndDeclareTheirParameters) {
  const auto invalid = [](auto change) {
    UpomOptions o;
    change(o);
    EXPECT_THROW(o.validate(), std::invalid_argument);
  };
  invalid([](UpomOptions& o) { o.rollouts = 0; });
  invalid([](UpomOptions& o) { o.depth = 0; });
  invalid([](UpomOptions& o) { o.batch = 0; });
  invalid([](UpomOptions& o) { o.threads = 0; });
  invalid([](UpomOptions& o) { o.max_stack = 0; });
  invalid([](UpomOptions& o) { o.exploration = -1.0; });
  invalid([](UpomOptions& o) { o.min_cost = 0.0; });
  invalid([](UpomOptions& o) { o.decision_budget_s = std::nan(""); });
  EXPECT_NO_THROW(UpomOptions{}.validate());
  EXPECT_THROW(UpomSelector(planning::RolloutFn{}, UpomOptions{}, 1), std::invalid_argument);

  UpomOptions o;
  ParamSet ps;
  o.declare_params(ps);
  EXPECT_EQ(ps.names(),
            "rollouts, depth, exploration, utility, heuristic, batch, threads, budget, "
            "strict_budget, horizon, max_stack");
  ps.set("utility=success");
  ps.set("heuristic=cost-to-go");
  ps.set("rollouts=16");
  EXPECT_EQ(o.utility, planning::UpomUtility::success);
  EXPECT_EQ(o.heuristic, planning::UpomHeuristic::cost_to_go);
  EXPECT_EQ(o.rollouts, 16u);
  EXPECT_THROW(ps.set("utility=expected_efficiency"), std::invalid_argument);
  EXPECT_THROW(ps.set("heuristic=zero"), std::invalid_argument);
}
