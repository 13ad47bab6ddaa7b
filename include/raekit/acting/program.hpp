#pragma once
/// A tiny builder so method bodies read like the book's pseudo-code:
///
///   program({
///     cmd("move", {param(0), arg(0)}),
///     if_(holding, {subtask("put", {arg(0)})}, {fail("nothing held")}),
///     while_(more, {cmd("pick", {arg(0)}), assign("n += 1", inc)}),
///   })
///
/// Statements form an immutable tree shared between copies; a Program is that tree plus an
/// explicit program counter (a stack of frames), so copying a Program copies its position.
#include <concepts>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "raekit/acting/step.hpp"

namespace raekit::acting {

/// An expression evaluated when its step is reached (a parameter, a task argument, a state value).
using Expr = std::function<Value(const Context&)>;
/// A condition evaluated when reached (if_, while_).
using Cond = std::function<bool(const Context&)>;
/// A state update with access to the method's parameters.
using AssignFn = std::function<void(State&, const Context&)>;

/// An argument of cmd/subtask: a constant or an expression.
class Arg {
 public:
  /// A constant: anything a Value is made from (3, 2.5, "bin1", std::string, Value, a list).
  template <class T>
    requires std::constructible_from<Value, T>
  Arg(T&& v) : value_(std::forward<T>(v)) {}  // NOLINT(google-explicit-constructor)
  /// An expression argument.
  explicit Arg(Expr e) : expr_(std::move(e)) {}
  /// The value in `ctx`.
  [[nodiscard]] Value eval(const Context& ctx) const { return expr_ ? expr_(ctx) : value_; }

 private:
  Value value_;
  Expr expr_;
};

/// The method's parameter i.
[[nodiscard]] Arg param(std::size_t i);
/// The task's argument i.
[[nodiscard]] Arg arg(std::size_t i);
/// An arbitrary expression.
[[nodiscard]] Arg expr(Expr e);

namespace detail {
struct StmtNode;
}

/// A statement of a method body (immutable; cheap to copy).
class Stmt {
 public:
  explicit Stmt(std::shared_ptr<const detail::StmtNode> node) : node_(std::move(node)) {}
  [[nodiscard]] const detail::StmtNode& node() const { return *node_; }

 private:
  std::shared_ptr<const detail::StmtNode> node_;
};

/// Statements in order.
[[nodiscard]] Stmt seq(std::vector<Stmt> body);
/// Trigger command name(args) and wait for it; the method fails if the command fails.
[[nodiscard]] Stmt cmd(std::string name, std::vector<Arg> args = {});
/// Trigger command name(args) and wait for it; if it fails the method goes on, with the failed
/// status in Context::last (TryCommand).
[[nodiscard]] Stmt try_cmd(std::string name, std::vector<Arg> args = {});
/// A task name(args) of a concurrent statement.
struct TaskSpec {
  std::string name;
  std::vector<Arg> args = {};
};
/// Refine these tasks concurrently, each in a refinement stack of its own (Concurrent); the
/// method continues when all have ended and fails if one of them failed.
[[nodiscard]] Stmt concurrent(std::vector<TaskSpec> tasks);
/// The same with the tasks computed when the statement is reached (e.g. one per item of ξ).
[[nodiscard]] Stmt concurrent_of(std::function<std::vector<Task>(const Context&)> tasks);
/// Refine subtask name(args) with a method chosen among its applicable instances.
[[nodiscard]] Stmt subtask(std::string name, std::vector<Arg> args = {});
/// Achieve goal g through task name(args): skipped if g holds; retried if a method ends without g.
[[nodiscard]] Stmt achieve(std::string name, std::vector<Arg> args,
                           std::function<bool(const State&, const Context&)> goal);
/// Update the state.
[[nodiscard]] Stmt assign(std::string label, AssignFn fn);
/// Update a typed domain state: assign<MyState>("x := 1", [](MyState& s, const Context&) {...}).
template <class S>
[[nodiscard]] Stmt assign(std::string label, std::function<void(S&, const Context&)> fn) {
  return assign(std::move(label),
                AssignFn([f = std::move(fn)](State& s, const Context& c) {
                  f(state_as<S>(s), c);
                }));
}
/// if cond then ... else ...
[[nodiscard]] Stmt if_(Cond cond, std::vector<Stmt> then_body, std::vector<Stmt> else_body = {});
/// while cond do ...
[[nodiscard]] Stmt while_(Cond cond, std::vector<Stmt> body);
/// The method fails here with `reason`.
[[nodiscard]] Stmt fail(std::string reason);
/// The method ends here successfully (like `return` in the pseudo-code).
[[nodiscard]] Stmt done();
/// Any step computed from the context (escape hatch for hand-written steps).
[[nodiscard]] Stmt step(std::function<Step(const Context&)> fn);

/// A running body: the statement tree and an explicit program counter. Usable as a `Body`.
class Program {
 public:
  /// Iterations of while_ loops allowed within one call without yielding a step (a loop whose
  /// body yields nothing and whose condition stays true fails the method instead of hanging).
  static constexpr std::size_t kMaxSilentIterations = 100000;

  explicit Program(Stmt root);
  /// The next step; Done at the end. After Done or Fail, keeps returning Done.
  [[nodiscard]] Step operator()(const Context& ctx);

 private:
  struct Frame {
    const detail::StmtNode* node;
    std::size_t pc;
  };
  Stmt root_;
  std::vector<Frame> frames_;
  bool finished_ = false;
};

/// Program(seq(body)) as a Body: the usual way to write a method body.
[[nodiscard]] Body program(std::vector<Stmt> body);

}  // namespace raekit::acting
