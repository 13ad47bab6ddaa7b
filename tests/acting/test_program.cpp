// Method bodies as step generators (program.hpp), values and tasks, the library's grounding.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "raekit/acting/method.hpp"
#include "raekit/acting/program.hpp"

using namespace raekit::acting;

namespace {

struct Counter : CloneableState<Counter> {
  int n = 0;
};

/// Runs `body` to its end against `s`, applying assignments; one string per step.
std::vector<std::string> drain(Body& body, Counter& s, const Task& task, const Values& params,
                               std::size_t max = 100) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < max; ++i) {
    const Context ctx{s, task, params, nullptr};
    Step st = body(ctx);
    if (auto* a = std::get_if<Assign>(&st)) {
      a->apply(s);
      out.push_back("assign " + a->label);
    } else if (auto* c = std::get_if<Command>(&st)) {
      out.push_back("cmd " + c->to_string());
    } else if (auto* t = std::get_if<Subtask>(&st)) {
      out.push_back((t->goal ? "goal " : "task ") + t->task.to_string());
    } else if (auto* f = std::get_if<Fail>(&st)) {
      out.push_back("fail " + f->reason);
      break;
    } else {
      out.push_back("done");
      break;
    }
  }
  return out;
}

const Counter& C(const Context& c) { return c.as<Counter>(); }
auto inc = [](Counter& s, const Context&) { ++s.n; };
Arg n_arg() {
  return expr([](const Context& c) { return Value(C(c).n); });
}

}  // namespace

TEST(Program, StepsInOrderThenDone) {
  Counter s;
  const Task task{"t", {"x", 7}};
  const Values params{"p0"};
  Body b = program({cmd("a", {param(0), arg(1), 2.5, "lit"}), subtask("sub", {arg(0)}),
                    assign<Counter>("n += 1", inc), cmd("b", {n_arg()})});
  EXPECT_EQ(drain(b, s, task, params),
            (std::vector<std::string>{"cmd a(p0, 7, 2.5, lit)", "task sub(x)", "assign n += 1",
                                      "cmd b(1)", "done"}));
  // After Done it stays done.
  const Context ctx{s, task, params, nullptr};
  EXPECT_TRUE(std::holds_alternative<Done>(b(ctx)));
}

TEST(Program, NestedWhileAndIf) {
  Counter s;
  // while n < 4: if n is even: cmd even(n) else: cmd odd(n); n += 1
  Body b = program({while_([](const Context& c) { return C(c).n < 4; },
                           {if_([](const Context& c) { return C(c).n % 2 == 0; },
                                {cmd("even", {n_arg()})}, {cmd("odd", {n_arg()})}),
                            assign<Counter>("n += 1", inc)}),
                    cmd("end")});
  EXPECT_EQ(drain(b, s, {"t", {}}, {}),
            (std::vector<std::string>{"cmd even(0)", "assign n += 1", "cmd odd(1)",
                                      "assign n += 1", "cmd even(2)", "assign n += 1",
                                      "cmd odd(3)", "assign n += 1", "cmd end()", "done"}));
}

TEST(Program, DoneAndFailEndTheBodyEarly) {
  Counter s;
  Body ok = program({cmd("a"), done(), cmd("never")});
  EXPECT_EQ(drain(ok, s, {"t", {}}, {}), (std::vector<std::string>{"cmd a()", "done"}));
  Body bad = program({if_([](const Context&) { return true; }, {fail("because")}), cmd("never")});
  EXPECT_EQ(drain(bad, s, {"t", {}}, {}), (std::vector<std::string>{"fail because"}));
}

TEST(Program, CopiesResumeIndependently) {
  Counter s;
  Body b = program({cmd("a"), cmd("b"), cmd("c")});
  const Task task{"t", {}};
  const Values none;
  const Context ctx{s, task, none, nullptr};
  EXPECT_EQ(std::get<Command>(b(ctx)).name, "a");
  Body copy = b;  // at step b
  EXPECT_EQ(std::get<Command>(b(ctx)).name, "b");
  EXPECT_EQ(std::get<Command>(b(ctx)).name, "c");
  EXPECT_EQ(std::get<Command>(copy(ctx)).name, "b");
  EXPECT_TRUE(std::holds_alternative<Done>(b(ctx)));
  EXPECT_EQ(std::get<Command>(copy(ctx)).name, "c");
}

TEST(Program, SilentInfiniteLoopFailsInsteadOfHanging) {
  Counter s;
  Body b = program({while_([](const Context&) { return true; }, {})});
  const std::vector<std::string> out = drain(b, s, {"t", {}}, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].rfind("fail while_ loop", 0), 0u) << out[0];
}

TEST(Program, GoalStepBindsItsPredicate) {
  Counter s;
  Body b = program({achieve("reach", {arg(0)}, [](const State& st, const Context& c) {
    return state_as<Counter>(st).n >= c.arg(0).as_int();
  })});
  const Task task{"t", {3}};
  const Values none;
  Step st = b(Context{s, task, none, nullptr});
  auto& sub = std::get<Subtask>(st);
  EXPECT_EQ(sub.task.to_string(), "reach(3)");
  ASSERT_TRUE(sub.goal);
  EXPECT_FALSE(sub.goal(s));
  s.n = 3;
  EXPECT_TRUE(sub.goal(s));  // evaluated against later states
}

TEST(Program, BadContextAccessAndBuilderErrorsThrow) {
  Counter s;
  Body b = program({cmd("a", {param(2)})});
  const Task task{"t", {}};
  const Values none;
  EXPECT_THROW((void)b(Context{s, task, none, nullptr}), std::out_of_range);
  Body c = program({cmd("a", {arg(0)})});
  EXPECT_THROW((void)c(Context{s, task, none, nullptr}), std::out_of_range);
  EXPECT_THROW((void)if_(Cond{}, {}), std::invalid_argument);
  EXPECT_THROW((void)while_(Cond{}, {}), std::invalid_argument);
  EXPECT_THROW((void)assign("x", AssignFn{}), std::invalid_argument);
  EXPECT_THROW((void)achieve("x", {}, {}), std::invalid_argument);
}

TEST(Value, KindsAccessorsAndText) {
  const Value i = 3, d = 2.0, s = "abc", l = Value::List{1, "x", Value::List{2.5}};
  EXPECT_TRUE(i.is_int());
  EXPECT_TRUE(d.is_double());
  EXPECT_TRUE(s.is_string());
  EXPECT_TRUE(l.is_list());
  EXPECT_EQ(i.as_int(), 3);
  EXPECT_DOUBLE_EQ(i.as_double(), 3.0);
  EXPECT_EQ(s.as_string(), "abc");
  EXPECT_EQ(l.as_list().size(), 3u);
  EXPECT_EQ(i.to_string(), "3");
  EXPECT_EQ(d.to_string(), "2.0");
  EXPECT_EQ(Value(0.25).to_string(), "0.25");
  EXPECT_EQ(l.to_string(), "[1, x, [2.5]]");
  EXPECT_THROW((void)s.as_int(), std::invalid_argument);
  EXPECT_THROW((void)d.as_int(), std::invalid_argument);
  EXPECT_THROW((void)s.as_double(), std::invalid_argument);
  EXPECT_THROW((void)i.as_string(), std::invalid_argument);
  EXPECT_THROW((void)i.as_list(), std::invalid_argument);
  EXPECT_EQ(Value(std::size_t{4}).as_int(), 4);
}

TEST(Value, EqualityAndOrder) {
  EXPECT_EQ(Value(1), Value(1));
  EXPECT_FALSE(Value(1) == Value(1.0));  // different kinds
  EXPECT_EQ(Value(Value::List{1, "a"}), Value(Value::List{1, "a"}));
  EXPECT_FALSE(Value(Value::List{1, "a"}) == Value(Value::List{1, "b"}));
  EXPECT_TRUE(Value(1) < Value(2));
  EXPECT_TRUE(Value("a") < Value("b"));
  EXPECT_FALSE(Value(2) < Value(1));
  EXPECT_EQ((Task{"fetch", {"gear", 2}}.to_string()), "fetch(gear, 2)");
  EXPECT_EQ((Command{"move", {}}.to_string()), "move()");
}

TEST(MethodLibrary, InstancesGroundTemplatesInRegistrationAndBindingOrder) {
  MethodLibrary lib;
  lib.add(MethodTemplate{
      .name = "m_param",
      .task = "t",
      .parameters = {"k"},
      .params = [](const Task& t, const State&) {
        std::vector<Values> out;
        for (int k = 0; k < t.args.at(0).as_int(); ++k) out.push_back({k});
        return out;
      },
      .applicable = [](const Task&, const Values& p,
                       const State& s) { return p.at(0).as_int() != state_as<Counter>(s).n; },
      .body = program({})});
  lib.add(MethodTemplate{.name = "m_plain", .task = "t", .body = program({})});
  Counter s;
  s.n = 1;
  std::vector<std::string> names;
  for (const MethodInstance& m : lib.instances({"t", {3}}, s)) names.push_back(m.to_string());
  EXPECT_EQ(names, (std::vector<std::string>{"m_param(0)", "m_param(2)", "m_plain()"}));
  EXPECT_TRUE(lib.instances({"other", {}}, s).empty());
  EXPECT_TRUE(lib.has_task("t"));
  EXPECT_FALSE(lib.has_task("other"));
  EXPECT_EQ(lib.methods("t").size(), 2u);
  EXPECT_TRUE(lib.methods("other").empty());
}
