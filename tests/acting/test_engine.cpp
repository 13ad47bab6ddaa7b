// RAE on a toy "fetch" domain, no simulation: Progress order, Retry and re-grounding, failure
// propagation, concurrent stacks, events, assignments, control structures, goals.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "acting/memory_platform.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/acting/program.hpp"

using namespace raekit::acting;
using raekit::acting::testing::MemoryPlatform;
using Lines = std::vector<std::string>;

namespace {

struct World : CloneableState<World> {
  std::map<std::string, std::string> bin_of;  // bin -> part in it
  std::string holding;
  int counter = 0;
  bool flag = false;
};

const World& W(const Context& c) { return c.as<World>(); }

class Rae : public ::testing::Test {
 protected:
  Engine& make(EngineOptions options = {}, MethodSelector* selector = nullptr) {
    engine_ = std::make_unique<Engine>(lib, platform, selector ? *selector : first, world, options);
    engine_->add_listener(trace);
    return *engine_;
  }
  void method(std::string name, std::string task, Body body, Applicability applicable = {},
              ParamGenerator params = {}) {
    lib.add(MethodTemplate{.name = std::move(name),
                           .task = std::move(task),
                           .parameters = {},
                           .params = std::move(params),
                           .applicable = std::move(applicable),
                           .body = std::move(body)});
  }
  /// Steps until idle; the trace lines of each step.
  std::vector<Lines> run_steps(std::size_t max = 200) {
    std::vector<Lines> out;
    while (!engine_->idle() && out.size() < max) {
      const std::size_t before = trace.lines().size();
      engine_->step();
      out.emplace_back(trace.lines().begin() + static_cast<std::ptrdiff_t>(before),
                       trace.lines().end());
    }
    return out;
  }

  /// deliver(part) by m_via_fetch (fetch, then put) or m_direct (teleport), where every fetch
  /// method fails: m_hand's grasp and m_tool's tool_grasp.
  void add_failing_deliver();

  World world;
  MemoryPlatform platform{world};
  MethodLibrary lib;
  FirstSelector first;
  TraceRecorder trace;
  std::unique_ptr<Engine> engine_;
};

// The toy fetch domain: fetch(part) picks it with the hand from a bin holding it, or with a tool.
void add_fetch(MethodLibrary& lib) {
  lib.add(MethodTemplate{
      .name = "m_hand",
      .task = "fetch",
      .parameters = {"bin"},
      .params =
          [](const Task& task, const State& s) {
            std::vector<Values> out;
            for (const auto& [bin, part] : state_as<World>(s).bin_of)
              if (part == task.args.at(0).as_string()) out.push_back({bin});
            return out;
          },
      .applicable = [](const Task&, const Values&,
                       const State& s) { return state_as<World>(s).holding.empty(); },
      .body = program({cmd("grasp", {param(0)}),
                       assign<World>("holding := part",
                                     [](World& w, const Context& c) {
                                       w.holding = c.arg(0).as_string();
                                     })}),
  });
  lib.add(MethodTemplate{.name = "m_tool",
                         .task = "fetch",
                         .parameters = {},
                         .params = {},
                         .applicable = {},
                         .body = program({cmd("tool_grasp", {arg(0)})})});
}

}  // namespace

void Rae::add_failing_deliver() {
  add_fetch(lib);
  world.bin_of = {{"bin1", "gear"}};
  method("m_via_fetch", "deliver", program({subtask("fetch", {arg(0)}), cmd("put", {arg(0)})}));
  method("m_direct", "deliver", program({cmd("teleport", {arg(0)})}));
  platform.fail_always("grasp", "no suction");
  platform.fail_always("tool_grasp", "tool broken");
}

TEST_F(Rae, ProgressTakesOneStepPerIterationAndPopsAtTheMethodsEnd) {
  method("m_top", "top",
         program({cmd("a"),
                  assign<World>("counter := 1", [](World& w, const Context&) { w.counter = 1; }),
                  subtask("sub", {expr([](const Context& c) { return Value(W(c).counter); })}),
                  cmd("d")}));
  method("m_sub", "sub", program({cmd("c", {arg(0)})}));
  make();
  const StackId id = engine_->post_task({"top", {}});
  EXPECT_TRUE(engine_->agenda().empty());  // the stack is added at the next step
  const std::vector<Lines> steps = run_steps();
  const std::vector<Lines> expected = {
      {"1 start top()", "1 decision top() -> m_top() of 1", "1 command a()"},
      {"1 end a() done", "1 assign counter := 1"},
      {"1 decision sub(1) -> m_sub() of 1"},
      {"1 command c(1)"},
      {"1 end c(1) done"},  // m_sub ends: pop; m_top resumes on the next Progress
      {"1 command d()"},
      {"1 end d() done", "1 success top()"},
  };
  EXPECT_EQ(steps, expected);
  ASSERT_TRUE(engine_->outcome(id).has_value());
  EXPECT_TRUE(engine_->outcome(id)->success);
  EXPECT_TRUE(engine_->agenda().empty());
  EXPECT_EQ(engine_->stats().steps, 7u);
  EXPECT_EQ(engine_->stats().commands_started, 3u);
  EXPECT_EQ(engine_->stats().assignments, 1u);
  EXPECT_EQ(world.counter, 1);
}

TEST_F(Rae, AgendaShowsTheRefinementStack) {
  method("m_top", "top", program({subtask("sub")}));
  method("m_sub", "sub", program({cmd("c")}));
  platform.set_duration("c", 3);
  make();
  engine_->post_task({"top", {}});
  engine_->step();  // admit, push nothing yet (m_top's first step is the subtask: pushed)
  ASSERT_EQ(engine_->agenda().size(), 1u);
  const RefinementStack& s = engine_->agenda()[0];
  ASSERT_EQ(s.elements.size(), 2u);
  EXPECT_EQ(s.elements[0].method.method, "m_top");
  EXPECT_EQ(s.elements[1].method.method, "m_sub");
  EXPECT_EQ(s.elements[1].task.name, "sub");
  engine_->step();
  ASSERT_TRUE(engine_->agenda()[0].elements.back().command.has_value());
  EXPECT_EQ(engine_->agenda()[0].elements.back().command->name, "c");
  EXPECT_EQ(describe(engine_->agenda()[0]), "top() / m_top() > sub() / m_sub() [c()]");
}

TEST_F(Rae, RetryExcludesTriedInstancesAndGroundsParameters) {
  add_fetch(lib);
  world.bin_of = {{"bin1", "gear"}, {"bin2", "gear"}, {"bin3", "piston"}};
  platform.fail_next("grasp", "slipped");
  make();
  engine_->post_task({"fetch", {"gear"}});
  run_steps();
  const Lines expected = {
      "1 start fetch(gear)",
      "1 decision fetch(gear) -> m_hand(bin1) of 3",
      "1 command grasp(bin1)",
      "1 end grasp(bin1) failed: slipped",
      "1 retry fetch(gear) m_hand(bin1): command grasp(bin1) failed: slipped",
      // m_hand(bin1) is excluded; m_hand(bin2) (other parameters) is still a candidate.
      "1 decision fetch(gear) -> m_hand(bin2) of 2",
      "1 command grasp(bin2)",
      "1 end grasp(bin2) done",
      "1 assign holding := part",
      "1 success fetch(gear)",
  };
  EXPECT_EQ(trace.lines(), expected);
  EXPECT_EQ(world.holding, "gear");
  EXPECT_EQ(engine_->stats().retries, 1u);
  EXPECT_EQ(engine_->stats().commands_failed, 1u);
  EXPECT_EQ(engine_->stats().decisions, 2u);
}

TEST_F(Rae, RetryReevaluatesPreconditionsInTheCurrentState) {
  // m_a makes m_b inapplicable and m_c applicable, then fails.
  method("m_a", "t",
         program({assign<World>("flag := true", [](World& w, const Context&) { w.flag = true; }),
                  fail("m_a gives up")}));
  method("m_b", "t", program({cmd("b")}),
         [](const Task&, const Values&, const State& s) { return !state_as<World>(s).flag; });
  method("m_c", "t", program({cmd("c")}),
         [](const Task&, const Values&, const State& s) { return state_as<World>(s).flag; });
  make();
  engine_->post_task({"t", {}});
  run_steps();
  EXPECT_EQ(trace.grep("decision"),
            (Lines{"1 decision t() -> m_a() of 2", "1 decision t() -> m_c() of 1"}));
  EXPECT_EQ(trace.grep("retry"), (Lines{"1 retry t() m_a(): m_a gives up"}));
  EXPECT_EQ(platform.started(), (Lines{"c()"}));
  EXPECT_TRUE(engine_->outcomes().at(0).success);
}

TEST_F(Rae, TriedMethodsStayExcludedEvenWhenStillApplicable) {
  add_fetch(lib);
  world.bin_of = {{"bin1", "gear"}};
  platform.fail_always("grasp", "no suction");
  make();
  engine_->post_task({"fetch", {"gear"}});
  run_steps();
  EXPECT_EQ(trace.grep("decision"), (Lines{"1 decision fetch(gear) -> m_hand(bin1) of 2",
                                           "1 decision fetch(gear) -> m_tool() of 1"}));
  EXPECT_EQ(platform.started(), (Lines{"grasp(bin1)", "tool_grasp(gear)"}));
  EXPECT_TRUE(engine_->outcomes().at(0).success);
}

TEST_F(Rae, FailurePropagatesToTheParentWhichTriesAnotherMethod) {
  add_failing_deliver();
  make();
  engine_->post_task({"deliver", {"gear"}});
  run_steps();
  EXPECT_EQ(trace.grep("retry"),
            (Lines{"1 retry fetch(gear) m_hand(bin1): command grasp(bin1) failed: no suction",
                   "1 retry fetch(gear) m_tool(): command tool_grasp(gear) failed: tool broken",
                   "1 retry deliver(gear) m_via_fetch(): subtask fetch(gear) failed: command "
                   "tool_grasp(gear) failed: tool broken"}));
  EXPECT_EQ(trace.grep("decision").back(), "1 decision deliver(gear) -> m_direct() of 1");
  EXPECT_EQ(platform.started(), (Lines{"grasp(bin1)", "tool_grasp(gear)", "teleport(gear)"}));
  EXPECT_TRUE(engine_->outcomes().at(0).success);
  EXPECT_EQ(engine_->stats().retries, 3u);
  EXPECT_EQ(engine_->stats().commands_failed, 2u);
}

TEST_F(Rae, FailureAtTheBottomIsFailedToAccomplishAndRemovesTheStack) {
  add_failing_deliver();
  platform.fail_always("teleport", "physics");
  make();
  const StackId id = engine_->post_task({"deliver", {"gear"}});
  const std::size_t n = run_steps().size();
  EXPECT_LT(n, 20u);
  EXPECT_TRUE(engine_->idle());
  const auto o = engine_->outcome(id);
  ASSERT_TRUE(o.has_value());
  EXPECT_FALSE(o->success);
  EXPECT_EQ(o->reason, "failed to accomplish deliver(gear) failed: command teleport(gear) failed: "
                       "physics");
  EXPECT_EQ(trace.lines().back(), "1 failure deliver(gear): " + o->reason);
  EXPECT_EQ(engine_->stats().retries, 4u);
  EXPECT_EQ(engine_->stats().commands_failed, 3u);
  EXPECT_EQ(engine_->stats().stacks_failed, 1u);
  EXPECT_EQ(engine_->stats().stacks_succeeded, 0u);
  EXPECT_EQ(o->retries, 4u);
  EXPECT_EQ(o->commands, 3u);
  EXPECT_DOUBLE_EQ(o->cost, 3.0);
}

TEST_F(Rae, SubtaskWithoutApplicableMethodFailsItsMethod) {
  method("m_1", "t", program({subtask("nothing_refines_me")}));
  method("m_2", "t", program({cmd("ok")}));
  make();
  engine_->post_task({"t", {}});
  run_steps();
  EXPECT_EQ(trace.grep("retry"),
            (Lines{"1 retry t() m_1(): no applicable method for nothing_refines_me()"}));
  EXPECT_TRUE(engine_->outcomes().at(0).success);
}

TEST_F(Rae, TaskWithoutApplicableMethodFailsToBeAddressed) {
  method("m", "t", program({cmd("x")}),
         [](const Task&, const Values&, const State& s) { return state_as<World>(s).flag; });
  make();
  const StackId a = engine_->post_task({"t", {}});
  const StackId b = engine_->post_task({"unknown", {1}});
  EXPECT_FALSE(engine_->step());
  EXPECT_TRUE(engine_->agenda().empty());
  EXPECT_EQ(engine_->outcome(a)->reason, "failed to address t(): no applicable method");
  EXPECT_EQ(engine_->outcome(b)->reason, "failed to address unknown(1): no applicable method");
  EXPECT_EQ(engine_->stats().stacks_failed, 2u);
  EXPECT_TRUE(platform.started().empty());
}

TEST_F(Rae, ConcurrentStacksProgressOneStepEachPerIteration) {
  method("m_a", "a", program({cmd("a1"), cmd("a2"), cmd("a3")}));
  method("m_b", "b", program({cmd("b1"), cmd("b2")}));
  make();
  engine_->post_task({"a", {}});
  engine_->post_task({"b", {}});
  const std::vector<Lines> steps = run_steps();
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps[0], (Lines{"1 start a()", "1 decision a() -> m_a() of 1", "2 start b()",
                             "2 decision b() -> m_b() of 1", "1 command a1()", "2 command b1()"}));
  EXPECT_EQ(steps[1], (Lines{"1 end a1() done", "1 command a2()", "2 end b1() done",
                             "2 command b2()"}));
  EXPECT_EQ(platform.started(), (Lines{"a1()", "b1()", "a2()", "b2()", "a3()"}));
  EXPECT_EQ(engine_->outcome(2)->finished_step, 3u);
  EXPECT_EQ(engine_->outcome(1)->finished_step, 4u);
  // Finishing order: b before a.
  EXPECT_EQ(engine_->outcomes().at(0).id, 2u);
}

TEST_F(Rae, LongCommandBlocksOnlyItsOwnStack) {
  method("m_slow", "slow", program({cmd("long"), cmd("after")}));
  method("m_fast", "fast", program({cmd("f1"), cmd("f2"), cmd("f3")}));
  platform.set_duration("long", 5);
  make();
  engine_->post_task({"slow", {}});
  engine_->post_task({"fast", {}});
  const std::vector<Lines> steps = run_steps();
  // fast finishes at step 4 while `long` is still running.
  EXPECT_EQ(engine_->outcome(2)->finished_step, 4u);
  EXPECT_EQ(steps[3].back(), "2 success fast()");
  for (int i = 1; i <= 4; ++i)
    for (const std::string& l : steps[static_cast<std::size_t>(i)])
      EXPECT_NE(l.rfind("1 ", 0), 0u) << "stack 1 moved at step " << i + 1 << ": " << l;
  // `long` was polled once per step: 5 running, then done at step 7.
  EXPECT_EQ(platform.polls(1), 6);
  EXPECT_EQ(steps[6], (Lines{"1 end long() done", "1 command after()"}));
  EXPECT_EQ(platform.started(), (Lines{"long()", "f1()", "f2()", "f3()", "after()"}));
  EXPECT_TRUE(engine_->outcome(1)->success);
}

TEST_F(Rae, EventArrivingMidRunGetsItsOwnStack) {
  method("m_work", "work", program({cmd("long")}));
  method("m_alarm", "alarm", program({cmd("beep", {arg(0)}), cmd("beep", {arg(0)})}));
  platform.set_duration("long", 6);
  make();
  engine_->post_task({"work", {}});
  engine_->step();
  engine_->step();
  const StackId ev = engine_->post_event({"alarm", {3}});
  EXPECT_EQ(ev, 2u);
  const std::size_t before = trace.lines().size();
  engine_->step();
  const Lines step3(trace.lines().begin() + static_cast<std::ptrdiff_t>(before),
                    trace.lines().end());
  EXPECT_EQ(step3, (Lines{"2 start alarm(3) event", "2 decision alarm(3) -> m_alarm() of 1",
                          "2 command beep(3)"}));
  EXPECT_EQ(engine_->agenda().size(), 2u);
  EXPECT_TRUE(engine_->agenda()[1].is_event);
  run_steps();
  ASSERT_EQ(engine_->outcomes().size(), 2u);
  EXPECT_EQ(engine_->outcomes()[0].id, ev);  // the event's stack finished first
  EXPECT_TRUE(engine_->outcomes()[0].is_event);
  EXPECT_TRUE(engine_->outcomes()[1].success);
}

TEST_F(Rae, AssignmentsUpdateTheStateSeenByLaterSteps) {
  method("m", "count",
         program({assign<World>("counter := 41", [](World& w, const Context&) { w.counter = 41; }),
                  assign("counter += 1",
                         [](State& s, const Context&) { ++state_as<World>(s).counter; }),
                  cmd("report", {expr([](const Context& c) { return Value(W(c).counter); })})}));
  make();
  engine_->post_task({"count", {}});
  engine_->step();
  EXPECT_EQ(world.counter, 41);  // applied during the Progress that reached it
  engine_->step();
  EXPECT_EQ(world.counter, 42);
  run_steps();
  EXPECT_EQ(platform.started(), (Lines{"report(42)"}));
}

TEST_F(Rae, IfAndWhileControlStructures) {
  auto below = [](int n) { return [n](const Context& c) { return W(c).counter < n; }; };
  auto inc = [](State& s, const Context&) { ++state_as<World>(s).counter; };
  auto counter = expr([](const Context& c) { return Value(W(c).counter); });
  method("m", "loop",
         program({while_(below(3), {cmd("tick", {counter}), assign("counter += 1", inc)}),
                  if_([](const Context& c) { return W(c).counter == 3; }, {cmd("yes")},
                      {cmd("no")}),
                  if_([](const Context& c) { return W(c).flag; }, {cmd("flagged")}),
                  while_(below(0), {cmd("never")}), cmd("end")}));
  make();
  engine_->post_task({"loop", {}});
  run_steps();
  EXPECT_EQ(platform.started(),
            (Lines{"tick(0)", "tick(1)", "tick(2)", "yes()", "end()"}));
  EXPECT_EQ(world.counter, 3);
  EXPECT_TRUE(engine_->outcomes().at(0).success);
}

TEST_F(Rae, SensingCommandResultIsVisibleToTheNextStep) {
  struct Sensing : Platform {
    CommandId start(const Command&) override { return 1; }
    CommandStatus status(CommandId) override {
      return {CommandState::done, "", 0.5, Values{"bin4", 7}};
    }
  } sensing;
  method("m", "look",
         program({cmd("camera"),
                  cmd("goto", {expr([](const Context& c) { return c.last->result.at(0); }),
                               std::size_t{2}})}));
  Engine engine(lib, sensing, first, world);
  TraceRecorder rec;
  engine.add_listener(rec);
  engine.post_task({"look", {}});
  engine.run(10);
  EXPECT_EQ(rec.grep("command"), (Lines{"1 command camera()", "1 command goto(bin4, 2)"}));
  EXPECT_TRUE(engine.outcomes().at(0).success);
}

TEST_F(Rae, FailStepAndLastCommandStatus) {
  // The body reads its previous command's status (here its cost) and fails on an expensive one.
  method("m_costly", "t",
         program({cmd("probe"), if_([](const Context& c) { return c.last && c.last->cost > 2.0; },
                                    {fail("too expensive")}),
                  cmd("never")}));
  method("m_cheap", "t", program({cmd("cheap")}));
  platform.set_cost("probe", 5.0);
  make();
  engine_->post_task({"t", {}});
  run_steps();
  EXPECT_EQ(trace.grep("retry"), (Lines{"1 retry t() m_costly(): too expensive"}));
  EXPECT_EQ(platform.started(), (Lines{"probe()", "cheap()"}));
}

TEST_F(Rae, GoalAlreadyAchievedIsSkipped) {
  world.holding = "gear";
  method("m", "t",
         program({achieve("hold", {"gear"},
                          [](const State& s, const Context&) {
                            return state_as<World>(s).holding == "gear";
                          }),
                  cmd("after")}));
  method("m_hold", "hold", program({cmd("grab")}));
  make();
  engine_->post_task({"t", {}});
  run_steps();
  EXPECT_EQ(trace.grep("skip"), (Lines{"1 skip hold(gear)"}));
  EXPECT_EQ(platform.started(), (Lines{"after()"}));
}

TEST_F(Rae, GoalNotAchievedByAMethodRetriesTheGoal) {
  method("m", "t",
         program({achieve("hold", {arg(0)},
                          [](const State& s, const Context& c) {
                            return state_as<World>(s).holding == c.arg(0).as_string();
                          }),
                  cmd("after")}));
  method("m_wrong", "hold", program({cmd("grab_wrong")}));
  method("m_right", "hold", program({cmd("grab", {arg(0)})}));
  platform.on_done("grab", [](State& s, const Command& c) {
    state_as<World>(s).holding = c.args[0].as_string();
  });
  make();
  engine_->post_task({"t", {"gear"}});
  run_steps();
  EXPECT_EQ(trace.grep("retry"),
            (Lines{"1 retry hold(gear) m_wrong(): goal hold(gear) not achieved"}));
  EXPECT_EQ(platform.started(), (Lines{"grab_wrong()", "grab(gear)", "after()"}));
  EXPECT_EQ(world.holding, "gear");
  EXPECT_TRUE(engine_->outcomes().at(0).success);
}

TEST_F(Rae, RecursionBeyondMaxDepthFails) {
  method("m", "down", program({subtask("down")}));
  make(EngineOptions{.max_depth = 5});
  engine_->post_task({"down", {}});
  run_steps(100);
  ASSERT_TRUE(engine_->idle());
  EXPECT_FALSE(engine_->outcomes().at(0).success);
  EXPECT_NE(engine_->outcomes().at(0).reason.find("deeper than max_depth 5"), std::string::npos);
  EXPECT_EQ(engine_->stats().decisions, 5u);
}

TEST_F(Rae, MaxRetriesPerStackStopsTheStack) {
  method("m", "t", program({cmd("x")}), {},
         [](const Task&, const State&) {
           std::vector<Values> out;
           for (int i = 0; i < 10; ++i) out.push_back({i});
           return out;
         });
  platform.fail_always("x", "nope");
  make(EngineOptions{.max_depth = 64, .max_retries_per_stack = 3});
  engine_->post_task({"t", {}});
  run_steps();
  EXPECT_EQ(engine_->stats().retries, 4u);
  EXPECT_EQ(platform.started().size(), 4u);
  EXPECT_NE(engine_->outcomes().at(0).reason.find("more than 3 retries"), std::string::npos);
}

namespace {
class LastSelector : public MethodSelector {
 public:
  std::size_t choose(const Task&, const std::vector<MethodInstance>& c, const State&,
                     const ChoiceContext& ctx) override {
    contexts.push_back(ctx);
    return c.size() - 1;
  }
  std::vector<ChoiceContext> contexts;
};
class BadSelector : public MethodSelector {
 public:
  std::size_t choose(const Task&, const std::vector<MethodInstance>& c, const State&,
                     const ChoiceContext&) override {
    return c.size();
  }
};
}  // namespace

TEST_F(Rae, SelectorChoosesAndSeesTheChoiceContext) {
  add_fetch(lib);
  world.bin_of = {{"bin1", "gear"}, {"bin2", "gear"}};
  method("m_deliver", "deliver", program({subtask("fetch", {arg(0)})}));
  platform.fail_always("tool_grasp", "broken");
  LastSelector last;
  make({}, &last);
  engine_->post_task({"deliver", {"gear"}});
  run_steps();
  // Candidates in order m_hand(bin1), m_hand(bin2), m_tool(): last = m_tool, then m_hand(bin2).
  EXPECT_EQ(platform.started(), (Lines{"tool_grasp(gear)", "grasp(bin2)"}));
  ASSERT_EQ(last.contexts.size(), 3u);
  EXPECT_EQ(last.contexts[0].depth, 0u);
  EXPECT_EQ(last.contexts[1].depth, 1u);
  EXPECT_FALSE(last.contexts[1].retry);
  EXPECT_EQ(last.contexts[2].decision, 2u);
  EXPECT_EQ(last.contexts[2].tried, 1u);
  EXPECT_TRUE(last.contexts[2].retry);
  EXPECT_EQ(last.contexts[2].stack, 1u);
}

TEST_F(Rae, ConfigurationErrorsThrow) {
  EXPECT_THROW(lib.add(MethodTemplate{.name = "", .task = "t", .body = program({})}),
               std::invalid_argument);
  EXPECT_THROW(lib.add(MethodTemplate{.name = "m", .task = "", .body = program({})}),
               std::invalid_argument);
  EXPECT_THROW(lib.add(MethodTemplate{.name = "m", .task = "t"}), std::invalid_argument);
  lib.add(MethodTemplate{.name = "m", .task = "t", .body = program({})});
  EXPECT_THROW(lib.add(MethodTemplate{.name = "m", .task = "t", .body = program({})}),
               std::invalid_argument);
  EXPECT_THROW(make(EngineOptions{.max_depth = 0}), std::invalid_argument);
  BadSelector bad;
  make({}, &bad);
  engine_->post_task({"t", {}});
  EXPECT_THROW(engine_->step(), std::logic_error);
}

TEST_F(Rae, EmptyMethodSucceedsAndRunStopsWhenIdle) {
  method("m", "t", program({}));
  make();
  engine_->post_task({"t", {}});
  EXPECT_EQ(engine_->run(100), 1u);
  EXPECT_TRUE(engine_->outcomes().at(0).success);
  EXPECT_EQ(engine_->run(100), 0u);
}

TEST_F(Rae, AbortRemovesAStackAndCancelsItsCommand) {
  method("m_slow", "slow", program({cmd("long"), cmd("after")}));
  method("m_fast", "fast", program({cmd("f1"), cmd("f2")}));
  platform.set_duration("long", 50);
  platform.set_cost("long", 2.0);
  make();
  const StackId slow = engine_->post_task({"slow", {}});
  const StackId fast = engine_->post_task({"fast", {}});
  const StackId queued = engine_->post_task({"fast", {}});
  EXPECT_TRUE(engine_->abort(queued, "not needed"));  // still in the input queue
  engine_->step();
  EXPECT_TRUE(engine_->abort(slow, "order cancelled"));
  EXPECT_FALSE(engine_->abort(slow, "again"));
  EXPECT_FALSE(engine_->abort(999, "unknown"));
  EXPECT_EQ(platform.cancelled(), (std::vector<CommandId>{1}));
  ASSERT_EQ(engine_->agenda().size(), 1u);
  EXPECT_EQ(engine_->agenda()[0].id, fast);
  run_steps();
  EXPECT_EQ(engine_->outcome(queued)->reason, "aborted: not needed");
  EXPECT_EQ(engine_->outcome(slow)->reason, "aborted: order cancelled");
  EXPECT_FALSE(engine_->outcome(slow)->success);
  EXPECT_EQ(engine_->outcome(slow)->commands, 1u);
  EXPECT_TRUE(engine_->outcome(fast)->success);
  EXPECT_DOUBLE_EQ(engine_->outcome(fast)->cost, 2.0);
  EXPECT_EQ(platform.started(), (Lines{"long()", "f1()", "f2()"}));
  EXPECT_EQ(trace.lines().at(0), "3 start fast()");  // start/done are always paired
  EXPECT_EQ(trace.grep("failure"), (Lines{"3 failure fast(): aborted: not needed",
                                          "1 failure slow(): aborted: order cancelled"}));
}

namespace {

/// Records on_method_end (and on_retry, to check the order) as readable lines.
struct MethodEnds : Listener {
  Lines lines;
  void on_method_end(StackId stack, const Task& task, const MethodInstance& method,
                     std::size_t depth, bool success, const std::string& reason,
                     double cost) override {
    lines.push_back(std::to_string(stack) + " " + task.to_string() + " " + method.to_string() +
                    " @" + std::to_string(depth) + (success ? " success" : " failure: " + reason) +
                    " cost " + std::to_string(static_cast<int>(cost)));
  }
  void on_retry(StackId stack, const Task& task, const MethodInstance& method,
                const std::string&) override {
    lines.push_back(std::to_string(stack) + " retry " + method.to_string());
  }
};

}  // namespace

// Each method's end is reported once, with what its refinement cost (its subtasks' commands
// included), so that a listener need not scan the agenda to see which decision ended how.
TEST_F(Rae, MethodEndReportsSuccessOrFailureWithItsCost) {
  add_failing_deliver();
  platform.set_cost("teleport", 4.0);
  MethodEnds ends;
  make().add_listener(ends);
  engine_->post_task({"deliver", {"gear"}});
  run_steps();
  EXPECT_EQ(ends.lines,
            (Lines{"1 fetch(gear) m_hand(bin1) @1 failure: command grasp(bin1) failed: no suction "
                   "cost 1",
                   "1 retry m_hand(bin1)",
                   "1 fetch(gear) m_tool() @1 failure: command tool_grasp(gear) failed: tool "
                   "broken cost 1",
                   "1 retry m_tool()",
                   "1 deliver(gear) m_via_fetch() @0 failure: subtask fetch(gear) failed: command "
                   "tool_grasp(gear) failed: tool broken cost 2",
                   "1 retry m_via_fetch()",
                   "1 deliver(gear) m_direct() @0 success cost 4"}));
}

TEST_F(Rae, MethodEndOfOpenMethodsWhenTheirStackIsAborted) {
  method("m_top", "top", program({cmd("a"), subtask("sub")}));
  method("m_sub", "sub", program({cmd("long")}));
  platform.set_duration("long", 50);
  platform.set_cost("a", 3.0);
  MethodEnds ends;
  make().add_listener(ends);
  const StackId id = engine_->post_task({"top", {}});
  for (int i = 0; i < 4; ++i) engine_->step();
  ASSERT_EQ(engine_->agenda().at(0).elements.size(), 2u);
  EXPECT_TRUE(ends.lines.empty());
  EXPECT_TRUE(engine_->abort(id, "cancelled"));
  // Top first; the running command was cancelled, not finished: m_sub cost nothing.
  EXPECT_EQ(ends.lines, (Lines{"1 sub() m_sub() @1 failure: aborted: cancelled cost 0",
                               "1 top() m_top() @0 failure: aborted: cancelled cost 3"}));
}

TEST_F(Rae, SimulatingOnAClonedStateLeavesTheRealStateAlone) {
  add_fetch(lib);
  world.bin_of = {{"bin1", "gear"}};
  std::unique_ptr<State> copy = world.clone();
  MemoryPlatform simulated(*copy);
  Engine sim(lib, simulated, first, *copy);
  sim.post_task({"fetch", {"gear"}});
  sim.run(50);
  EXPECT_TRUE(sim.outcomes().at(0).success);
  EXPECT_EQ(simulated.started(), (Lines{"grasp(bin1)"}));
  EXPECT_EQ(state_as<World>(*copy).holding, "gear");
  EXPECT_EQ(world.holding, "");  // the real state is untouched
  EXPECT_TRUE(platform.started().empty());
}
