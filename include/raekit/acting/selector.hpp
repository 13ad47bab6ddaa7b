#pragma once
/// The choice among candidate method instances, pluggable: RAE's arbitrary choice, RAE-Plan, UPOM
/// (implementations live in the planning module; acting owns the interface).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "raekit/acting/method.hpp"
#include "raekit/acting/state.hpp"
#include "raekit/acting/value.hpp"

namespace raekit::acting {

/// Identifies a refinement stack of the agenda (one per external task or event), from 1.
using StackId = std::uint64_t;

/// Where a choice is made.
struct ChoiceContext {
  StackId stack = 0;          ///< the stack the choice is for
  std::uint64_t decision = 0; ///< engine-wide index of this decision, from 0
  std::size_t depth = 0;      ///< depth of the new element in its stack (0 = the external task)
  std::size_t tried = 0;      ///< instances already tried for this task (0 at first choice)
  bool retry = false;         ///< true when choosing in Retry
};

/// Chooses one candidate instance for a task.
class MethodSelector {
 public:
  virtual ~MethodSelector() = default;
  /// Index into `candidates` (never empty); an index out of range is a programming error.
  [[nodiscard]] virtual std::size_t choose(const Task& task,
                                           const std::vector<MethodInstance>& candidates,
                                           const State& state, const ChoiceContext& context) = 0;
};

/// The first candidate, i.e. the methods in registration order: deterministic, for tests and for
/// domains whose methods are listed by preference.
class FirstSelector final : public MethodSelector {
 public:
  [[nodiscard]] std::size_t choose(const Task&, const std::vector<MethodInstance>&, const State&,
                                   const ChoiceContext&) override {
    return 0;
  }
};

}  // namespace raekit::acting
