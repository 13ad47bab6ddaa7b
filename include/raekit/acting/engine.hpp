#pragma once
/// The Refinement Acting Engine (RAE; Ghallab, Nau, Traverso, "Automated Planning and Acting",
/// ch. 3): an agenda of refinement stacks, one per external task or event, each progressed one
/// step per loop iteration; Progress and Retry as in the book (see docs/rae.md).
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "raekit/acting/listener.hpp"
#include "raekit/acting/method.hpp"
#include "raekit/acting/platform.hpp"
#include "raekit/acting/selector.hpp"
#include "raekit/acting/state.hpp"
#include "raekit/acting/step.hpp"
#include "raekit/acting/value.hpp"

namespace raekit::acting {

/// Engine options.
struct EngineOptions {
  /// Deepest refinement stack allowed (a push beyond it fails the method that asked for it).
  std::size_t max_depth = 64;
  /// Retries allowed per stack before it fails as a whole (0 = no limit beyond `tried`).
  std::size_t max_retries_per_stack = 0;

  /// Throws std::invalid_argument when max_depth is 0.
  void validate() const;
};

/// Counters over the engine's life.
struct EngineStats {
  std::uint64_t steps = 0;             ///< loop iterations (step() calls)
  std::uint64_t decisions = 0;         ///< method choices (at push and in Retry)
  std::uint64_t retries = 0;           ///< Retry calls (each failed method instance)
  std::uint64_t commands_started = 0;
  std::uint64_t commands_failed = 0;
  std::uint64_t assignments = 0;
  std::uint64_t stacks_succeeded = 0;
  std::uint64_t stacks_failed = 0;     ///< including tasks failed at admission
};

/// One element of a refinement stack: (τ, m, i, tried) in the book.
struct StackElement {
  Task task;                         ///< τ
  MethodInstance method;             ///< m, with its body's program counter (i)
  std::vector<MethodInstance> tried; ///< instances of τ already tried and failed
  std::optional<Command> command;    ///< the current step when it is a running command
  CommandId command_id = 0;
  std::optional<CommandStatus> last; ///< status of m's previous command
  bool tolerant = false;             ///< the running command is a TryCommand (failure: go on)
  /// The stacks of m's current concurrent step (empty when m is not at one); m waits until all
  /// have ended.
  std::vector<StackId> children;
  std::function<bool(const State&)> goal;  ///< set when τ is a goal (achieve g)
  double cost0 = 0.0;                ///< the stack's cost when m was chosen (on_method_end)
};

/// A refinement stack σ: the external task or event at the bottom, the current refinement on top.
struct RefinementStack {
  StackId id = 0;
  Task task;                          ///< the external task or event
  bool is_event = false;
  StackId parent = 0;                 ///< the stack whose concurrent step spawned it (0: none)
  std::vector<StackElement> elements; ///< bottom first
  std::size_t retries = 0;            ///< Retry calls on this stack
  std::size_t commands = 0;           ///< commands triggered for this stack
  double cost = 0.0;                  ///< sum of the finished commands' costs
};

/// "deliver(gear) / m_via_fetch() > fetch(gear) / m_hand(bin1) [grasp(bin1)]": the stack's
/// elements bottom first, with the running command of the top, if any.
[[nodiscard]] std::string describe(const RefinementStack& stack);

/// How a stack ended.
struct Outcome {
  StackId id = 0;
  Task task;
  bool is_event = false;
  StackId parent = 0;           ///< the spawning stack of a concurrent subtask (0: none)
  bool success = false;
  std::string reason;           ///< "failed to accomplish τ ...", "failed to address τ: ...",
                                ///< "aborted: ..."
  std::uint64_t finished_step = 0;  ///< the step() in which it finished (1 = the first)
  std::size_t retries = 0;          ///< Retry calls on the stack
  std::size_t commands = 0;         ///< commands triggered for it
  double cost = 0.0;                ///< sum of its finished commands' costs
};

/// RAE. The engine does not own the library, platform, selector, state or listeners; they must
/// outlive it. All calls are on one thread; listeners may post tasks and events (admitted at the
/// next step) but must not call step(), run() or abort().
class Engine {
 public:
  /// Throws std::invalid_argument when `options` is invalid.
  Engine(const MethodLibrary& library, Platform& platform, MethodSelector& selector, State& state,
         EngineOptions options = {});

  /// Queues an external task; its stack is added at the next step(). Returns its future stack id.
  StackId post_task(Task task);
  /// Queues an event; handled like a task by the methods registered for its name.
  StackId post_event(Task event);
  /// Adds a listener (not owned).
  void add_listener(Listener& listener) { listeners_.push_back(&listener); }

  /// One iteration of RAE's loop: a stack for each queued task or event, then Progress on every
  /// stack in the agenda (in creation order), removing finished ones. Returns !idle().
  bool step();
  /// Removes stack `id` from the agenda (or its task from the input queue), cancelling its running
  /// command on the platform and reporting it failed with "aborted: <reason>"; the stacks its
  /// concurrent steps spawned are aborted first. Returns false when
  /// `id` is neither queued nor in the agenda. Not to be called from a listener during step().
  bool abort(StackId id, const std::string& reason);
  /// step() until idle or `max_steps` iterations; returns the iterations run.
  std::size_t run(std::size_t max_steps);
  /// No queued input and an empty agenda.
  [[nodiscard]] bool idle() const { return input_.empty() && agenda_.empty(); }

  /// The agenda: the current refinement stacks.
  [[nodiscard]] const std::vector<RefinementStack>& agenda() const { return agenda_; }
  /// Finished stacks, in finishing order.
  [[nodiscard]] const std::vector<Outcome>& outcomes() const { return outcomes_; }
  /// The outcome of stack `id`, if finished.
  [[nodiscard]] std::optional<Outcome> outcome(StackId id) const;
  [[nodiscard]] const EngineStats& stats() const { return stats_; }
  [[nodiscard]] const State& state() const { return state_; }

 private:
  struct Input {
    StackId id;
    Task task;
    bool is_event;
  };
  /// How a Progress left its stack.
  enum class Result { running, finished_success, finished_failure };

  void admit(Input input);
  /// Chooses the first method of a new stack (Rae's admission); false when none applies (the
  /// stack then finished, "failed to address").
  bool open(RefinementStack& stack);
  /// A stack for one task of a concurrent step of `parent`; joins the agenda after the current
  /// Progress. Returns its id (its outcome is already recorded when it failed to be addressed).
  StackId spawn(const RefinementStack& parent, Task task);
  [[nodiscard]] const Outcome* find_outcome(StackId id) const;
  Result progress(RefinementStack& stack);
  Result retry(RefinementStack& stack, const std::string& reason);
  Result pop(RefinementStack& stack);
  std::size_t choose(RefinementStack& stack, const Task& task,
                     const std::vector<MethodInstance>& candidates, std::size_t depth,
                     std::size_t tried, bool in_retry);
  void finish(RefinementStack& stack, bool success, std::string reason);
  /// on_method_end for element `e` at `depth` of `stack`.
  void method_ended(const RefinementStack& stack, const StackElement& e, std::size_t depth,
                    bool success, const std::string& reason);

  const MethodLibrary& library_;
  Platform& platform_;
  MethodSelector& selector_;
  State& state_;
  EngineOptions options_;
  std::vector<Listener*> listeners_;
  std::deque<Input> input_;
  std::vector<RefinementStack> agenda_;
  std::vector<RefinementStack> spawned_;  // stacks spawned during the current Progress
  std::vector<Outcome> outcomes_;
  EngineStats stats_;
  StackId next_id_ = 1;
};

}  // namespace raekit::acting
