// The book's extensions of RAE (section 3.2.4) and two generic additions, on a toy domain:
// concurrent subtasks (each refined in a stack of its own, the method continuing when all have
// ended), a method's finally update (run on every way out), and try_cmd (a command whose failure
// the body sees instead of failing).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "acting/memory_platform.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/acting/program.hpp"

using namespace raekit::acting;
using raekit::acting::testing::MemoryPlatform;

namespace {

struct Toy : CloneableState<Toy> {
  std::map<std::string, int> done;  // work item -> steps finished
  int held = 0;                     // resources claimed (finally must bring it back to 0)
  int joined = 0;
};

class Concurrency : public ::testing::Test {
 protected:
  Engine& make() {
    engine_ = std::make_unique<Engine>(lib, platform, first, toy, EngineOptions{});
    engine_->add_listener(trace);
    return *engine_;
  }
  /// work(x): two commands step(x), each counted in Toy::done[x].
  void add_work(const std::string& name = "m_work") {
    lib.add(MethodTemplate{
        .name = name,
        .task = "work",
        .body = program({cmd("step", {arg(0)}),
                         assign<Toy>("count", [](Toy& t, const Context& c) {
                           ++t.done[c.arg(0).as_string()];
                         }),
                         cmd("step", {arg(0)}),
                         assign<Toy>("count", [](Toy& t, const Context& c) {
                           ++t.done[c.arg(0).as_string()];
                         })})});
  }
  /// both(): work(a) and work(b) concurrently, then joined += 1.
  void add_both(const std::string& name = "m_both") {
    lib.add(MethodTemplate{
        .name = name,
        .task = "both",
        .body = program({concurrent({{"work", {"a"}}, {"work", {"b"}}}),
                         assign<Toy>("joined", [](Toy& t, const Context&) { ++t.joined; })})});
  }
  /// The index of the first trace line containing `needle` (-1: none).
  long line_of(const std::string& needle) const {
    const auto& l = trace.lines();
    for (std::size_t i = 0; i < l.size(); ++i)
      if (l[i].find(needle) != std::string::npos) return static_cast<long>(i);
    return -1;
  }

  Toy toy;
  MemoryPlatform platform{toy};
  MethodLibrary lib;
  FirstSelector first;
  TraceRecorder trace;
  std::unique_ptr<Engine> engine_;
};

TEST_F(Concurrency, TwoSubtasksProgressInterleavedAndTheMethodContinuesWhenBothEnded) {
  add_work();
  add_both();
  platform.set_duration("step", 2);
  Engine& e = make();
  const StackId root = e.post_task(Task{"both", {}});
  // While both children run, each iteration progresses each of them once: the commands of a and
  // b start in the same iteration, not one kit after the other.
  e.step();  // admit both(), its concurrent step spawns the two stacks, both start step()
  EXPECT_EQ(e.agenda().size(), 3u);
  EXPECT_EQ(trace.grep("spawn").size(), 2u);
  EXPECT_EQ(trace.grep("command step").size(), 2u);
  EXPECT_EQ(e.agenda()[1].parent, root);
  EXPECT_EQ(e.agenda()[2].parent, root);
  e.run(100);
  EXPECT_TRUE(e.outcome(root)->success);
  EXPECT_EQ(toy.done["a"], 2);
  EXPECT_EQ(toy.done["b"], 2);
  EXPECT_EQ(toy.joined, 1);
  // The join comes after both children ended.
  const long joined = line_of("assign joined");
  ASSERT_GE(joined, 0);
  EXPECT_LT(line_of(" success work(a)"), joined);
  EXPECT_LT(line_of(" success work(b)"), joined);
  // Each child's second command started before the other child's first ended: interleaved.
  const auto starts = trace.grep("command step");
  EXPECT_EQ(starts.size(), 4u);
  EXPECT_NE(starts[0].substr(0, 2), starts[1].substr(0, 2));
}

TEST_F(Concurrency, AFailedSubtaskIsReportedToTheParentWhoseMethodIsRetried) {
  add_work();
  add_both();
  // The fallback of both(): only work(a).
  lib.add(MethodTemplate{.name = "m_only_a",
                         .task = "both",
                         .body = program({subtask("work", {"a"})})});
  platform.fail_when("step", [](const Command& c, const State&) -> std::optional<std::string> {
    if (c.args.at(0).as_string() == "b") return std::string("b is stuck");
    return std::nullopt;
  });
  Engine& e = make();
  const StackId root = e.post_task(Task{"both", {}});
  e.run(100);
  // work(b) failed as a whole (its only method failed); its sibling was not aborted but ran to
  // its end; then m_both failed at its concurrent step and Retry chose m_only_a.
  std::optional<Outcome> b;
  for (const Outcome& o : e.outcomes())
    if (o.task.to_string() == "work(b)") b = o;
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->success);
  EXPECT_EQ(b->parent, root);
  EXPECT_EQ(toy.joined, 0);
  const auto retries = trace.grep("retry both() m_both()");
  ASSERT_EQ(retries.size(), 1u);
  EXPECT_NE(retries[0].find("concurrent subtask work(b): failed to accomplish"),
            std::string::npos);
  EXPECT_LT(line_of(" success work(a)"), line_of("retry both() m_both()"));
  EXPECT_TRUE(e.outcome(root)->success);
  EXPECT_EQ(toy.done["a"], 4);  // twice two steps: the concurrent run and the fallback
}

TEST_F(Concurrency, RetryStaysInsideTheChildStackWhileItCanRecover) {
  // work(x) by m_work_bad (fails) then m_work: the child retries on its own stack, and the
  // parent never sees the failure.
  lib.add(MethodTemplate{.name = "m_work_bad",
                         .task = "work",
                         .body = program({cmd("bad", {arg(0)})})});
  add_work();
  add_both();
  platform.fail_always("bad", "no luck");
  Engine& e = make();
  const StackId root = e.post_task(Task{"both", {}});
  e.run(100);
  EXPECT_EQ(trace.grep("retry work(a) m_work_bad()").size(), 1u);
  EXPECT_EQ(trace.grep("retry work(b) m_work_bad()").size(), 1u);
  EXPECT_TRUE(trace.grep("retry both()").empty());
  EXPECT_TRUE(e.outcome(root)->success);
  EXPECT_EQ(toy.joined, 1);
}

TEST_F(Concurrency, ASubtaskWithoutMethodFailsAtOnceAndTheParentStillWaitsForTheOthers) {
  add_work();
  lib.add(MethodTemplate{
      .name = "m_both",
      .task = "both",
      .body = program({concurrent({{"work", {"a"}}, {"nothing"}})})});
  Engine& e = make();
  const StackId root = e.post_task(Task{"both", {}});
  e.run(100);
  EXPECT_EQ(toy.done["a"], 2);
  EXPECT_FALSE(e.outcome(root)->success);
  EXPECT_NE(e.outcome(root)->reason.find("failed to address nothing()"), std::string::npos);
}

TEST_F(Concurrency, AbortingTheParentAbortsItsChildrenAndCancelsTheirCommands) {
  add_work();
  add_both();
  platform.set_duration("step", 50);
  Engine& e = make();
  const StackId root = e.post_task(Task{"both", {}});
  e.step();
  e.step();
  ASSERT_EQ(e.agenda().size(), 3u);
  EXPECT_TRUE(e.abort(root, "stop"));
  EXPECT_TRUE(e.idle());
  EXPECT_EQ(platform.cancelled().size(), 2u);
  for (const Outcome& o : e.outcomes()) {
    EXPECT_FALSE(o.success);
    EXPECT_EQ(o.reason, "aborted: stop");
  }
  EXPECT_EQ(e.outcomes().size(), 3u);
  EXPECT_EQ(e.outcomes().back().id, root);  // the children first
}

TEST_F(Concurrency, ConcurrentOfComputesItsTasksWhenReached) {
  add_work();
  lib.add(MethodTemplate{.name = "m_each",
                         .task = "each",
                         .body = program({concurrent_of([](const Context& c) {
                           std::vector<Task> out;
                           for (int i = 0; i < c.arg(0).as_int(); ++i)
                             out.push_back(Task{"work", {std::to_string(i)}});
                           return out;
                         })})});
  Engine& e = make();
  e.post_task(Task{"each", {3}});
  e.post_task(Task{"each", {0}});  // no tasks: nothing to wait for
  e.run(100);
  EXPECT_EQ(toy.done.size(), 3u);
  for (const Outcome& o : e.outcomes()) EXPECT_TRUE(o.success) << o.task.to_string();
}

// ---- finally ----

class FinallyUpdate : public Concurrency {
 protected:
  /// use(): claim, then one command `op`; the finally update (when `with_finally`) releases the
  /// claim whatever way the method ends.
  void add_use(bool with_finally) {
    raekit::acting::Finally release;
    if (with_finally) release = [](State& s, const Context&) { --state_as<Toy>(s).held; };
    lib.add(MethodTemplate{
        .name = "m_use",
        .task = "use",
        .body = program({assign<Toy>("claim", [](Toy& t, const Context&) { ++t.held; }),
                         cmd("op")}),
        .finally = release});
  }
};

TEST_F(FinallyUpdate, RunsAtTheEndOfTheMethod) {
  add_use(true);
  Engine& e = make();
  e.post_task(Task{"use", {}});
  e.run(100);
  EXPECT_EQ(toy.held, 0);
}

TEST_F(FinallyUpdate, RunsWhenTheMethodFailsBeforeRetry) {
  add_use(true);
  platform.fail_always("op", "broken");
  Engine& e = make();
  e.post_task(Task{"use", {}});
  e.run(100);
  EXPECT_FALSE(e.outcomes().back().success);
  EXPECT_EQ(toy.held, 0);
}

TEST_F(FinallyUpdate, RunsWhenTheStackIsAborted) {
  add_use(true);
  platform.set_duration("op", 50);
  Engine& e = make();
  const StackId id = e.post_task(Task{"use", {}});
  e.step();
  e.step();
  EXPECT_EQ(toy.held, 1);
  e.abort(id, "stop");
  EXPECT_EQ(toy.held, 0);
}

TEST_F(FinallyUpdate, WithoutItAFailureLeaksTheClaim) {
  add_use(false);
  platform.fail_always("op", "broken");
  Engine& e = make();
  e.post_task(Task{"use", {}});
  e.run(100);
  EXPECT_EQ(toy.held, 1);
}

// ---- try_cmd ----

TEST_F(Concurrency, TryCmdLetsTheBodySeeTheFailureAndTryAgain) {
  // Refused twice (a transient refusal), then done: the body waits and tries again without
  // failing the method.
  platform.fail_next("op", "busy", 2);
  lib.add(MethodTemplate{
      .name = "m_patient",
      .task = "patient",
      .body = program({try_cmd("op"),
                       while_(
                           [](const Context& c) {
                             return c.last && c.last->state == CommandState::failed;
                           },
                           {cmd("wait"), try_cmd("op")})})});
  Engine& e = make();
  e.post_task(Task{"patient", {}});
  e.run(100);
  EXPECT_TRUE(e.outcomes().back().success);
  EXPECT_EQ(trace.grep("command op").size(), 3u);
  EXPECT_EQ(trace.grep("command wait").size(), 2u);
  EXPECT_TRUE(trace.grep("retry").empty());
  EXPECT_EQ(e.stats().commands_failed, 2u);
}

TEST_F(Concurrency, CmdStillFailsTheMethodAfterATryCmd) {
  platform.fail_next("op", "busy", 1);
  platform.fail_next("op2", "broken", 1);
  lib.add(MethodTemplate{.name = "m_mixed",
                         .task = "mixed",
                         .body = program({try_cmd("op"), cmd("op2")})});
  Engine& e = make();
  e.post_task(Task{"mixed", {}});
  e.run(100);
  EXPECT_FALSE(e.outcomes().back().success);
  EXPECT_EQ(trace.grep("retry mixed() m_mixed(): command op2() failed").size(), 1u);
}

}  // namespace
