// RAE-Plan on a toy domain (no simulation): rollouts through a nested acting::Engine over the
// cloned state with a MemoryPlatform.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "planning/toy_domain.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/acting/program.hpp"
#include "raekit/common/random.hpp"
#include "raekit/planning/engine_rollout.hpp"
#include "raekit/planning/rae_plan.hpp"

using namespace raekit;
using namespace raekit::acting;
using acting::testing::MemoryPlatform;
using namespace raekit::planning::testing;
using planning::RaePlanOptions;
using planning::RaePlanSelector;
using planning::RolloutOutcome;
using planning::RolloutRequest;

namespace {

RaePlanOptions opts(std::size_t threads, std::size_t samples = 8) {
  RaePlanOptions o;
  o.threads = threads;
  o.samples = samples;
  o.breadth = 0;       // all (the tests do not depend on the library's defaults)
  o.max_rollouts = 0;  // no cap
  return o;
}

/// The first seed whose arbitrary choice among `n` at decision 0 is `index`.
std::uint64_t seed_choosing(std::size_t index, std::size_t n) {
  for (std::uint64_t s = 1;; ++s) {
    if (planning::ArbitrarySelector(s).pick(0, n) == index) return s;
  }
}

}  // namespace

TEST(RaePlan, AvoidsTheMethodWhoseRolloutsFailWhereTheArbitraryChoiceFails) {
  // m_waste uses the only part and then fails; m_good needs the part. Choosing m_waste first
  // makes the task fail for good (Retry finds m_good no longer applicable).
  MethodLibrary lib;
  lib.add(method("m_waste", "t", {cmd("use"), cmd("bad")}, has_parts()));
  lib.add(method("m_good", "t", {cmd("use"), cmd("deliver")}, has_parts()));
  ToyModel model;
  model.always_fail = {"bad"};

  const std::uint64_t seed = seed_choosing(0, 2);
  {
    Toy state;
    planning::ArbitrarySelector arbitrary(seed);
    EXPECT_EQ(run_real(lib, model, arbitrary, 1, state), std::vector<bool>{false});
    EXPECT_EQ(state.delivered, 0);
  }
  Toy state;
  RaePlanSelector plan(planning::make_engine_rollout(lib, model.factory()), opts(2), seed);
  EXPECT_EQ(run_real(lib, model, plan, 1, state), std::vector<bool>{true});
  EXPECT_EQ(state.delivered, 1);
  ASSERT_EQ(plan.records().size(), 1u);
  const auto& r = plan.records()[0];
  EXPECT_EQ(r.chosen, 1u);
  EXPECT_EQ(r.estimates[0].success_rate, 0.0);
  EXPECT_EQ(r.estimates[1].success_rate, 1.0);
  EXPECT_EQ(r.estimates[0].method, "m_waste()");
  EXPECT_EQ(r.rollouts, 16u);
  EXPECT_EQ(plan.stats().decisions, 1u);
  EXPECT_EQ(plan.stats().rollouts, 16u);
  EXPECT_GT(plan.stats().planning_time_s, 0.0);
}

TEST(RaePlan, ChoosesTheCheaperOfTwoSuccessfulMethods) {
  MethodLibrary lib;
  lib.add(method("m_slow", "t", {cmd("slow"), cmd("deliver")}));
  lib.add(method("m_fast", "t", {cmd("fast"), cmd("deliver")}));
  ToyModel model;
  model.cost = {{"slow", 5.0}, {"fast", 1.0}, {"deliver", 1.0}};
  for (auto utility : {planning::Utility::success_then_efficiency,
                       planning::Utility::expected_efficiency}) {
    Toy state;
    RaePlanOptions o = opts(2, 3);
    o.utility = utility;
    RaePlanSelector plan(planning::make_engine_rollout(lib, model.factory()), o, 7);
    std::vector<std::string> trace;
    EXPECT_EQ(run_real(lib, model, plan, 1, state, &trace), std::vector<bool>{true});
    ASSERT_EQ(plan.records().size(), 1u);
    const auto& r = plan.records()[0];
    EXPECT_EQ(r.chosen, 1u) << planning::to_string(utility);
    EXPECT_DOUBLE_EQ(r.estimates[0].mean_cost, 6.0);
    EXPECT_DOUBLE_EQ(r.estimates[1].mean_cost, 2.0);
    EXPECT_DOUBLE_EQ(r.estimates[1].efficiency, 0.5);
    EXPECT_EQ(trace.at(1), "1 decision t() -> m_fast() of 2");
  }
}

TEST(RaePlan, SuccessFirstVersusExpectedEfficiency) {
  // m_risky: cheap (cost 1) but fails half the time -> efficiency ~0.5, success ~0.5.
  // m_safe: always succeeds at cost 4 -> efficiency 0.25, success 1.
  MethodLibrary lib;
  lib.add(method("m_risky", "t", {cmd("flaky0")}));
  lib.add(method("m_safe", "t", {cmd("safe")}));
  ToyModel model;
  model.cost = {{"flaky0", 1.0}, {"safe", 4.0}};
  model.fail_p = {{"flaky0", 0.5}};
  auto decide = [&](planning::Utility u) {
    RaePlanOptions o = opts(2, 64);
    o.utility = u;
    RaePlanSelector plan(planning::make_engine_rollout(lib, model.factory()), o, 3);
    Toy state;
    const auto cands = lib.instances({"t", {}}, state);
    const std::size_t c = plan.choose({"t", {}}, cands, state, ChoiceContext{});
    const auto& e = plan.records().at(0).estimates;
    EXPECT_GT(e[0].success_rate, 0.2);
    EXPECT_LT(e[0].success_rate, 0.8);
    EXPECT_GT(e[0].efficiency, e[1].efficiency);
    return c;
  };
  EXPECT_EQ(decide(planning::Utility::success_then_efficiency), 1u);
  EXPECT_EQ(decide(planning::Utility::expected_efficiency), 0u);
}

namespace {
struct StochRun {
  std::vector<planning::DecisionRecord> records;
  std::vector<std::string> trace;
  std::vector<bool> outcomes;
};

StochRun run_stochastic(std::size_t threads) {
  Stochastic d;
  Toy state;
  RaePlanSelector plan(planning::make_engine_rollout(d.lib, d.model.factory()), opts(threads, 16),
                       99);
  StochRun r;
  r.outcomes = run_real(d.lib, d.model, plan, 5, state, &r.trace);
  r.records = plan.records();
  return r;
}
}  // namespace

TEST(RaePlan, ResultsDoNotDependOnThreads) {
  const StochRun one = run_stochastic(1);
  const StochRun two = run_stochastic(2);
  const StochRun four = run_stochastic(4);
  ASSERT_GE(one.records.size(), 5u);
  // Non-trivial estimates (the comparison below could fail).
  bool fractional = false;
  for (const auto& rec : one.records) {
    for (const auto& e : rec.estimates) {
      fractional |= e.success_rate > 0.0 && e.success_rate < 1.0;
    }
  }
  EXPECT_TRUE(fractional);
  for (const StochRun* other : {&two, &four}) {
    EXPECT_EQ(one.trace, other->trace);
    EXPECT_EQ(one.outcomes, other->outcomes);
    ASSERT_EQ(one.records.size(), other->records.size());
    for (std::size_t i = 0; i < one.records.size(); ++i) {
      const auto& a = one.records[i];
      const auto& b = other->records[i];
      EXPECT_EQ(a.decision, b.decision);
      EXPECT_EQ(a.chosen, b.chosen);
      EXPECT_EQ(a.rollouts, b.rollouts);
      ASSERT_EQ(a.estimates.size(), b.estimates.size());
      for (std::size_t c = 0; c < a.estimates.size(); ++c) {
        EXPECT_EQ(a.estimates[c].successes, b.estimates[c].successes);
        EXPECT_EQ(a.estimates[c].mean_cost, b.estimates[c].mean_cost);  // bitwise
        EXPECT_EQ(a.estimates[c].efficiency, b.estimates[c].efficiency);
      }
    }
  }
  // Another seed changes the estimates (the streams really come from the seed).
  Stochastic d;
  Toy state;
  RaePlanSelector other_seed(planning::make_engine_rollout(d.lib, d.model.factory()),
                             opts(2, 16), 100);
  (void)run_real(d.lib, d.model, other_seed, 5, state);
  bool differs = false;
  for (std::size_t i = 0; i < std::min(one.records.size(), other_seed.records().size()); ++i) {
    for (std::size_t c = 0; c < one.records[i].estimates.size(); ++c) {
      differs |= one.records[i].estimates[c].successes !=
                 other_seed.records()[i].estimates[c].successes;
    }
  }
  EXPECT_TRUE(differs);
}

TEST(RaePlan, TiesGoToTheLowestIndex) {
  MethodLibrary lib;
  lib.add(method("m_bad", "t", {cmd("bad")}));
  lib.add(method("m_x", "t", {cmd("same")}));
  lib.add(method("m_y", "t", {cmd("same")}));
  ToyModel model;
  model.always_fail = {"bad"};
  for (auto u : {planning::Utility::success_then_efficiency,
                 planning::Utility::expected_efficiency}) {
    RaePlanOptions o = opts(2, 4);
    o.utility = u;
    RaePlanSelector plan(planning::make_engine_rollout(lib, model.factory()), o, 5);
    Toy state;
    const auto cands = lib.instances({"t", {}}, state);
    EXPECT_EQ(plan.choose({"t", {}}, cands, state, ChoiceContext{}), 1u);
  }
  // All candidates fail: the first.
  MethodLibrary all_bad;
  all_bad.add(method("a", "t", {cmd("bad")}));
  all_bad.add(method("b", "t", {cmd("bad")}));
  RaePlanSelector plan(planning::make_engine_rollout(all_bad, model.factory()), opts(1, 2), 5);
  Toy state;
  EXPECT_EQ(plan.choose({"t", {}}, all_bad.instances({"t", {}}, state), state, ChoiceContext{}),
            0u);
}

TEST(RaePlan, SingleCandidateIsTrivialAndBreadthLimitsTheEvaluation) {
  MethodLibrary lib;
  lib.add(method("m_bad", "t", {cmd("bad")}));
  lib.add(method("m_good", "t", {cmd("good")}));
  lib.add(method("m_good2", "t", {cmd("good")}));
  ToyModel model;
  model.always_fail = {"bad"};
  int calls = 0;
  auto counting = [&, inner = planning::make_engine_rollout(lib, model.factory())](
                      const RolloutRequest& r) {
    ++calls;
    return inner(r);
  };
  RaePlanOptions o = opts(1, 3);
  o.breadth = 2;
  RaePlanSelector plan(counting, o, 1);
  Toy state;
  auto cands = lib.instances({"t", {}}, state);
  EXPECT_EQ(plan.choose({"t", {}}, {cands[2]}, state, ChoiceContext{}), 0u);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(plan.stats().trivial_decisions, 1u);
  EXPECT_EQ(plan.choose({"t", {}}, cands, state, ChoiceContext{}), 1u);
  EXPECT_EQ(calls, 6);
  const auto& r = plan.records().at(0);
  EXPECT_FALSE(r.estimates[2].evaluated);
  EXPECT_EQ(r.estimates[2].rollouts, 0u);
  o.breadth = 1;  // only m_bad evaluated: chosen although it fails
  RaePlanSelector narrow(counting, o, 1);
  EXPECT_EQ(narrow.choose({"t", {}}, cands, state, ChoiceContext{}), 0u);
}

TEST(RaePlan, RolloutsDoNotTouchTheRealState) {
  MethodLibrary lib;
  lib.add(method("m_a", "t", {cmd("use"), cmd("deliver")}, has_parts()));
  lib.add(method("m_b", "t", {cmd("use"), cmd("deliver"), cmd("deliver")}, has_parts()));
  ToyModel model;
  RaePlanSelector plan(planning::make_engine_rollout(lib, model.factory()), opts(2, 4), 1);
  Toy state;
  state.parts = 1;
  EXPECT_EQ(plan.choose({"t", {}}, lib.instances({"t", {}}, state), state, ChoiceContext{}), 0u);
  EXPECT_EQ(state.parts, 1);
  EXPECT_EQ(state.delivered, 0);
  EXPECT_DOUBLE_EQ(plan.records().at(0).estimates[1].mean_cost, 3.0);
}

TEST(RaePlan, NestedChoicesInARolloutUseTheFallbackSelector) {
  // t -> m_outer: subtask u; u has u_0 and u_1 (both succeed). Inside a rollout, the root choice
  // (nested decision 0) is the candidate; u's choice (nested decision 1) must be
  // ArbitrarySelector(rollout seed).
  MethodLibrary lib;
  lib.add(method("m_outer", "t", {subtask("u")}));
  lib.add(method("m_outer2", "t", {subtask("u"), cmd("extra")}));
  lib.add(method("u_0", "u", {cmd("c_u0")}));
  lib.add(method("u_1", "u", {cmd("c_u1")}));
  std::mutex m;
  std::map<std::uint64_t, std::vector<std::string>> started;  // rollout seed -> commands
  struct Recording : MemoryPlatform {
    Recording(State& s, std::function<void(const Command&)> f) : MemoryPlatform(s), f_(f) {}
    CommandId start(const Command& c) override {
      f_(c);
      return MemoryPlatform::start(c);
    }
    std::function<void(const Command&)> f_;
  };
  auto factory = [&](State& state, const RolloutRequest& r) {
    planning::SimulatedPlatform sim;
    sim.platform = std::make_unique<Recording>(state, [&m, &started, seed = r.seed](
                                                          const Command& c) {
      std::lock_guard<std::mutex> lock(m);
      started[seed].push_back(c.name);
    });
    return sim;
  };
  RaePlanSelector plan(planning::make_engine_rollout(lib, factory), opts(2, 16), 11);
  Toy state;
  ChoiceContext ctx;
  ctx.decision = 4;
  EXPECT_EQ(plan.choose({"t", {}}, lib.instances({"t", {}}, state), state, ctx), 0u);
  ASSERT_EQ(started.size(), 32u);
  std::set<std::string> seen;
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t s = 0; s < 16; ++s) {
      const std::uint64_t seed = planning::rollout_seed(11, 4, c, s);
      ASSERT_TRUE(started.count(seed));
      const auto& cmds = started[seed];
      const std::string expected = "c_u" + std::to_string(planning::ArbitrarySelector(seed).pick(
                                               1, 2));
      ASSERT_FALSE(cmds.empty());
      EXPECT_EQ(cmds[0], expected);
      EXPECT_EQ(cmds.size(), c == 0 ? 1u : 2u);
      seen.insert(cmds[0]);
    }
  }
  EXPECT_EQ(seen.size(), 2u);  // both nested methods occur: the nested choice is not forced
}

TEST(RaePlan, CandidateFailureEndsTheRolloutUnlessRetryIsAllowed) {
  MethodLibrary lib;
  lib.add(method("m_bad", "t", {cmd("bad")}));
  lib.add(method("m_good", "t", {cmd("good")}));
  ToyModel model;
  model.always_fail = {"bad"};
  Toy state;
  const auto cands = lib.instances({"t", {}}, state);
  RolloutRequest r;
  r.task = {"t", {}};
  r.method = cands[0];
  r.depth = 8;
  r.seed = 3;
  r.state = state.clone();
  const auto strict = planning::make_engine_rollout(lib, model.factory());
  EXPECT_FALSE(strict(r).success);
  planning::EngineRolloutOptions eo;
  eo.retry_candidate = true;
  r.state = state.clone();
  const auto lenient = planning::make_engine_rollout(lib, model.factory(), eo);
  EXPECT_TRUE(lenient(r).success);
}

TEST(RaePlan, HorizonTruncatesARollout) {
  MethodLibrary lib;
  lib.add(method("m_long", "t", {cmd("a"), cmd("b"), cmd("c"), cmd("d")}));
  ToyModel model;
  Toy state;
  RolloutRequest r;
  r.task = {"t", {}};
  r.method = lib.instances(r.task, state)[0];
  r.depth = 8;
  r.state = state.clone();
  r.horizon_s = 3.0;  // engine steps are the clock without sim_time
  const auto out = planning::make_engine_rollout(lib, model.factory())(r);
  EXPECT_FALSE(out.success);
  EXPECT_TRUE(out.truncated);
  EXPECT_DOUBLE_EQ(out.sim_time, 3.0);
  r.state = state.clone();
  r.horizon_s = 0.0;
  EXPECT_TRUE(planning::make_engine_rollout(lib, model.factory())(r).success);
}

namespace {
/// A rollout that sleeps and then succeeds at a cost equal to 1 + candidate index.
RolloutOutcome sleepy(const RolloutRequest& r) {
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return {true, 1.0 + static_cast<double>(r.candidate), 0.0};
}
}  // namespace

TEST(RaePlan, WallBudgetIsReportedAndDoesNotChangeTheChoiceByDefault) {
  MethodLibrary lib;
  for (const char* n : {"a", "b", "c"}) lib.add(method(n, "t", {cmd("x")}));
  Toy state;
  const auto cands = lib.instances({"t", {}}, state);
  RaePlanOptions o = opts(2, 4);
  o.decision_budget_s = 1e-6;
  RaePlanSelector plan(sleepy, o, 8);
  EXPECT_EQ(plan.choose({"t", {}}, cands, state, ChoiceContext{}), 0u);
  const auto& r = plan.records().at(0);
  EXPECT_TRUE(r.budget_hit);
  EXPECT_FALSE(r.fell_back);
  EXPECT_EQ(r.rollouts, 12u);  // all rollouts ran anyway
  EXPECT_EQ(plan.stats().budget_hits, 1u);
  // A generous budget is not hit.
  o.decision_budget_s = 60.0;
  RaePlanSelector roomy(sleepy, o, 8);
  EXPECT_EQ(roomy.choose({"t", {}}, cands, state, ChoiceContext{}), 0u);
  EXPECT_FALSE(roomy.records().at(0).budget_hit);
}

TEST(RaePlan, StrictBudgetFallsBackToTheArbitraryChoice) {
  MethodLibrary lib;
  for (const char* n : {"a", "b", "c"}) lib.add(method(n, "t", {cmd("x")}));
  Toy state;
  const auto cands = lib.instances({"t", {}}, state);
  RaePlanOptions o = opts(2, 50);
  o.decision_budget_s = 0.005;  // 150 rollouts of 2 ms on 2 threads take >= 150 ms
  o.strict_budget = true;
  // A seed for which the fallback is not the planned choice (0), at decision 7.
  std::uint64_t seed = 1;
  while (planning::ArbitrarySelector(seed).pick(7, 3) == 0) ++seed;
  RaePlanSelector plan(sleepy, o, seed);
  ChoiceContext ctx;
  ctx.decision = 7;
  const std::size_t c = plan.choose({"t", {}}, cands, state, ctx);
  EXPECT_EQ(c, planning::ArbitrarySelector(seed).pick(7, 3));
  EXPECT_NE(c, 0u);
  const auto& r = plan.records().at(0);
  EXPECT_TRUE(r.fell_back);
  EXPECT_TRUE(r.budget_hit);
  EXPECT_LT(r.rollouts, 150u);
  EXPECT_EQ(plan.stats().fallbacks, 1u);
}

TEST(RaePlan, RolloutCapReducesSamplesDeterministically) {
  MethodLibrary lib;
  for (const char* n : {"a", "b", "c"}) lib.add(method(n, "t", {cmd("x")}));
  Toy state;
  const auto cands = lib.instances({"t", {}}, state);
  RaePlanOptions o = opts(2, 8);
  o.max_rollouts = 7;
  RaePlanSelector plan([](const RolloutRequest& r) {
    return RolloutOutcome{true, 3.0 - static_cast<double>(r.candidate), 0.0};
  }, o, 1);
  EXPECT_EQ(plan.choose({"t", {}}, cands, state, ChoiceContext{}), 2u);
  const auto& r = plan.records().at(0);
  EXPECT_TRUE(r.cap_hit);
  EXPECT_EQ(r.rollouts, 6u);  // 7 / 3 = 2 per candidate
  for (const auto& e : r.estimates) EXPECT_EQ(e.rollouts, 2u);
  EXPECT_EQ(plan.stats().cap_hits, 1u);
}

TEST(RaePlan, RolloutExceptionsReachTheCaller) {
  MethodLibrary lib;
  for (const char* n : {"a", "b"}) lib.add(method(n, "t", {cmd("x")}));
  Toy state;
  RaePlanSelector plan([](const RolloutRequest& r) -> RolloutOutcome {
    if (r.candidate == 1 && r.sample == 2) throw std::runtime_error("boom");
    return {true, 1.0, 0.0};
  }, opts(2, 4), 1);
  EXPECT_THROW((void)plan.choose({"t", {}}, lib.instances({"t", {}}, state), state,
                                 ChoiceContext{}),
               std::runtime_error);
}

TEST(RaePlan, RolloutSeedsAreDistinctAndStable) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t d = 0; d < 8; ++d) {
    for (std::size_t c = 0; c < 8; ++c) {
      for (std::size_t s = 0; s < 8; ++s) seeds.insert(planning::rollout_seed(1, d, c, s));
    }
  }
  EXPECT_EQ(seeds.size(), 512u);
  EXPECT_EQ(planning::rollout_seed(1, 2, 3, 4), planning::rollout_seed(1, 2, 3, 4));
  EXPECT_NE(planning::rollout_seed(1, 2, 3, 4), planning::rollout_seed(2, 2, 3, 4));
}

TEST(RaePlan, OptionsAreValidated) {
  auto make = [](RaePlanOptions o) {
    RaePlanSelector s([](const RolloutRequest&) { return RolloutOutcome{}; }, o, 1);
  };
  EXPECT_NO_THROW(make(RaePlanOptions{}));
  RaePlanOptions o;
  o.samples = 0;
  EXPECT_THROW(make(o), std::invalid_argument);
  o = {};
  o.threads = 0;
  EXPECT_THROW(make(o), std::invalid_argument);
  o = {};
  o.decision_budget_s = -1.0;
  EXPECT_THROW(make(o), std::invalid_argument);
  o = {};
  o.horizon_s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(make(o), std::invalid_argument);
  o = {};
  o.min_cost = 0.0;
  EXPECT_THROW(make(o), std::invalid_argument);
  EXPECT_THROW(RaePlanSelector(planning::RolloutFn{}, RaePlanOptions{}, 1),
               std::invalid_argument);
  EXPECT_EQ(planning::utility_from_string("expected_efficiency"),
            planning::Utility::expected_efficiency);
  EXPECT_THROW((void)planning::utility_from_string("best"), std::invalid_argument);
  EXPECT_GE(RaePlanOptions{}.threads, 1u);
}

// plan_task: a task left out is RAE's own choice (no rollout), counted as unplanned.
TEST(RaePlan, UnplannedTasksTakeTheArbitraryChoice) {
  MethodLibrary lib;
  lib.add(method("m_bad", "t", {cmd("bad")}));
  lib.add(method("m_good", "t", {cmd("good")}));
  lib.add(method("m_good2", "t", {cmd("good")}));
  ToyModel model;
  model.always_fail = {"bad"};
  int calls = 0;
  auto counting = [&, inner = planning::make_engine_rollout(lib, model.factory())](
                      const RolloutRequest& r) {
    ++calls;
    return inner(r);
  };
  RaePlanOptions o = opts(1, 2);
  o.plan_task = [](const Task& t) { return t.name != "t"; };
  RaePlanSelector plan(counting, o, 3);
  Toy state;
  const auto cands = lib.instances({"t", {}}, state);
  for (std::uint64_t d = 0; d < 5; ++d) {
    ChoiceContext ctx;
    ctx.decision = d;
    EXPECT_EQ(plan.choose({"t", {}}, cands, state, ctx), planning::ArbitrarySelector(3).pick(d, 3));
  }
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(plan.stats().unplanned, 5u);
  EXPECT_EQ(plan.stats().decisions, 0u);
  EXPECT_TRUE(plan.records().empty());
}

// A simulated platform that cannot go on (its physics went unstable) ends the rollout at once as
// a failure with its reason, instead of running its frozen clock out to max_steps.
TEST(EngineRollout, ABrokenPlatformEndsTheRolloutAsAFailureAtOnce) {
  MethodLibrary lib;
  lib.add(method("m_slow", "t", {cmd("w"), cmd("w"), cmd("w"), cmd("w"), cmd("w"), cmd("w")}));
  auto steps = std::make_shared<int>(0);
  planning::PlatformFactory factory = [steps](State& state, const RolloutRequest&) {
    planning::SimulatedPlatform sim;
    sim.platform = std::make_unique<MemoryPlatform>(state);
    sim.advance = [steps] { ++*steps; };
    sim.broken = [steps] { return *steps >= 3 ? std::string("unstable") : std::string(); };
    return sim;
  };
  planning::EngineRolloutOptions eo;
  eo.max_steps = 1000;
  const auto rollout = planning::make_engine_rollout(lib, factory, eo);
  RolloutRequest r;
  r.task = Task{"t", {}};
  const auto instances = lib.instances(r.task, Toy{});
  ASSERT_EQ(instances.size(), 1u);
  r.method = instances[0];
  r.state = Toy{}.clone();
  r.depth = 8;
  const RolloutOutcome out = rollout(r);
  EXPECT_FALSE(out.success);
  EXPECT_EQ(out.reason, "unstable");
  EXPECT_FALSE(out.truncated);
  EXPECT_EQ(*steps, 3) << "stopped at the step that broke it";
}
