#pragma once
/// Tracing: the engine reports what it does to listeners (the later trace.jsonl writer is one).
#include <string>
#include <vector>

#include "raekit/acting/method.hpp"
#include "raekit/acting/platform.hpp"
#include "raekit/acting/selector.hpp"
#include "raekit/acting/step.hpp"
#include "raekit/acting/value.hpp"

namespace raekit::acting {

/// Receives the engine's events. Every callback has an empty default.
class Listener {
 public:
  virtual ~Listener() = default;
  /// A new stack for an external task or event (before its first choice).
  virtual void on_stack_start(StackId stack, const Task& task, bool is_event) {}
  /// A concurrent step of stack `parent` spawned stack `child` for `task` (on_stack_start for the
  /// child follows).
  virtual void on_spawn(StackId parent, StackId child, const Task& task) {}
  /// A method instance was chosen for `task` among `candidates`.
  virtual void on_decision(StackId stack, const Task& task,
                           const std::vector<MethodInstance>& candidates, std::size_t chosen,
                           const ChoiceContext& context) {}
  /// A command was triggered.
  virtual void on_command_start(StackId stack, const Command& command, CommandId id) {}
  /// A command finished (done or failed); `status.cost` is its cost.
  virtual void on_command_end(StackId stack, const Command& command, CommandId id,
                              const CommandStatus& status) {}
  /// An assignment updated the state.
  virtual void on_assign(StackId stack, const std::string& label) {}
  /// A goal step found its goal already holding and was skipped.
  virtual void on_goal_skipped(StackId stack, const Task& task) {}
  /// The method instance `method` for `task` failed (`reason`); RAE retries `task`.
  virtual void on_retry(StackId stack, const Task& task, const MethodInstance& method,
                        const std::string& reason) {}
  /// The refinement of `task` by `method` ended, at `depth` in its stack (0: the stack's own
  /// task): success when its body finished (and its goal, if any, holds); failure with `reason`
  /// when it failed (on_retry follows), or when its stack ended with it still open (an abort, or
  /// max_retries_per_stack). `cost`: the cost of the commands that finished while it was on the
  /// stack, its subtasks' included. Called before on_retry and on_stack_done.
  virtual void on_method_end(StackId stack, const Task& task, const MethodInstance& method,
                             std::size_t depth, bool success, const std::string& reason,
                             double cost) {}
  /// The stack finished: its task succeeded, or failed with `reason`.
  virtual void on_stack_done(StackId stack, const Task& task, bool success,
                             const std::string& reason) {}
};

/// A listener keeping one readable line per event, e.g. "1 decision fetch(a) -> m_direct(a) of 2".
/// Lines: "<stack> start <task> [event]", "<parent> spawn <child> <task>", "<stack> decision <task> -> <instance> of <n>",
/// "<stack> command <cmd>", "<stack> end <cmd> <done|failed>[: reason]", "<stack> assign <label>",
/// "<stack> skip <task>", "<stack> retry <task> <instance>: <reason>",
/// "<stack> success <task>" / "<stack> failure <task>: <reason>".
class TraceRecorder : public Listener {
 public:
  void on_stack_start(StackId stack, const Task& task, bool is_event) override;
  void on_spawn(StackId parent, StackId child, const Task& task) override;
  void on_decision(StackId stack, const Task& task, const std::vector<MethodInstance>& candidates,
                   std::size_t chosen, const ChoiceContext& context) override;
  void on_command_start(StackId stack, const Command& command, CommandId id) override;
  void on_command_end(StackId stack, const Command& command, CommandId id,
                      const CommandStatus& status) override;
  void on_assign(StackId stack, const std::string& label) override;
  void on_goal_skipped(StackId stack, const Task& task) override;
  void on_retry(StackId stack, const Task& task, const MethodInstance& method,
                const std::string& reason) override;
  void on_stack_done(StackId stack, const Task& task, bool success,
                     const std::string& reason) override;

  /// All lines so far, in order.
  [[nodiscard]] const std::vector<std::string>& lines() const { return lines_; }
  /// The lines containing `needle`.
  [[nodiscard]] std::vector<std::string> grep(const std::string& needle) const;
  void clear() { lines_.clear(); }

 private:
  std::vector<std::string> lines_;
};

}  // namespace raekit::acting
