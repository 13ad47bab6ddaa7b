#pragma once
/// What a method body yields, one step at a time: Assign, Command, Subtask (or goal), Done, Fail.
/// A body is a resumable function object `Step next(const Context&)` keeping its own program
/// counter; program.hpp builds such bodies from pseudo-code-like statements.
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "raekit/acting/state.hpp"
#include "raekit/acting/value.hpp"

namespace raekit::acting {

/// A command sent to the execution platform: a name and arguments, e.g. move(arm1, bin3).
struct Command {
  std::string name;
  Values args;

  /// "name(a, b)".
  [[nodiscard]] std::string to_string() const;
  friend bool operator==(const Command& a, const Command& b) {
    return a.name == b.name && a.args == b.args;
  }
};

/// Where a triggered command is.
enum class CommandState { running, done, failed };

/// "running", "done", "failed".
[[nodiscard]] const char* to_string(CommandState s);

/// The platform's answer about a command: state, a failure reason and the cost spent so far.
struct CommandStatus {
  CommandState state = CommandState::running;
  std::string reason = {};  ///< why it failed (empty otherwise)
  double cost = 0.0;        ///< cost (e.g. seconds) spent by the command, final once not running
  Values result = {};       ///< what a sensing command returns (bodies see it as Context::last)
};

/// Step: update the state ξ. The engine applies `apply` at once, during the Progress that got it.
struct Assign {
  std::string label;                   ///< for traces, e.g. "holding := part"
  std::function<void(State&)> apply;   ///< the update
};

/// Step: achieve a subtask. With `goal` set it is a goal (achieve g): skipped when g already holds,
/// and a method refining it that ends without g holding is retried.
struct Subtask {
  Task task;
  std::function<bool(const State&)> goal;  ///< empty for a plain task
};

/// Step: trigger a command whose failure does not fail the method: the body continues with the
/// failed status in Context::last (e.g. to wait and try again after a transient refusal).
struct TryCommand {
  Command command;
};

/// Step: refine these tasks concurrently (section 3.2.4 of the book): each in a refinement stack
/// of its own, progressed alongside the others; the method resumes when every one has ended,
/// and fails (Retry) if one of them failed. No tasks: nothing to wait for.
struct Concurrent {
  std::vector<Task> tasks;
};

/// Step: the method's body is finished (it succeeded).
struct Done {};

/// Step: the method instance fails here (RAE retries the task with another instance).
struct Fail {
  std::string reason;
};

/// One step of a method body.
using Step = std::variant<Assign, Command, Subtask, Done, Fail, TryCommand, Concurrent>;

/// What a body sees when asked for its next step.
struct Context {
  const State& state;                     ///< the current state ξ
  const Task& task;                       ///< the task the method refines
  const Values& params;                   ///< the method instance's parameters
  const CommandStatus* last = nullptr;    ///< the previous command of this method, if any

  /// Parameter i; throws std::out_of_range.
  [[nodiscard]] const Value& param(std::size_t i) const;
  /// Task argument i; throws std::out_of_range.
  [[nodiscard]] const Value& arg(std::size_t i) const;
  /// The domain state; throws std::bad_cast for another type.
  template <class S>
  [[nodiscard]] const S& as() const {
    return state_as<S>(state);
  }
};

/// A method body: a resumable step generator. Each call returns the next step; after Done or Fail
/// it is not called again. It must be copyable with value semantics (a copy resumes at the same
/// point independently), so that a planner can clone refinement stacks.
using Body = std::function<Step(const Context&)>;

}  // namespace raekit::acting
