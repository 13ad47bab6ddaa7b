#pragma once
/// Methods (the operational models M): templates with parameters, applicability conditions and a
/// body, registered per task name; Instances(M, τ, ξ) grounds them in the current state.
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "raekit/acting/state.hpp"
#include "raekit/acting/step.hpp"
#include "raekit/acting/value.hpp"

namespace raekit::acting {

/// An update of ξ run when a method instance ends, whichever way (MethodTemplate::finally).
using Finally = std::function<void(State&, const Context&)>;

/// A method instance: a method template with its parameters bound, refining one task. `body` is a
/// fresh copy of the template's body (its program counter at the start).
struct MethodInstance {
  std::string method;  ///< the template's name, e.g. "m_fetch_from_bin"
  Task task;           ///< the task it refines
  Values params;       ///< bound parameters
  Body body;           ///< the step generator
  Finally finally = {};  ///< the template's finally update (may be empty)

  /// "m_fetch_from_bin(bin3)".
  [[nodiscard]] std::string to_string() const;
  /// Same method and parameters (what RAE's `tried` set compares).
  [[nodiscard]] bool same_as(const MethodInstance& other) const {
    return method == other.method && params == other.params;
  }
};

/// Candidate parameter bindings for a task in a state (each a list of values).
using ParamGenerator = std::function<std::vector<Values>(const Task&, const State&)>;
/// The applicability condition (precondition) of a method instance in a state.
using Applicability = std::function<bool(const Task&, const Values& params, const State&)>;

/// A precondition over a typed domain state, so that a domain writes its preconditions over its
/// own state type and casts in one place:
///   .applicable = applicable<MyState>([](const Task& t, const Values& p, const MyState& s) {...})
/// A state of another type throws std::bad_cast, as state_as does.
template <class S, class F>
[[nodiscard]] Applicability applicable(F f) {
  return [f = std::move(f)](const Task& t, const Values& p, const State& s) -> bool {
    return f(t, p, state_as<S>(s));
  };
}
/// Parameter bindings over a typed domain state (see applicable<S>):
///   .params = bindings<MyState>([](const Task& t, const MyState& s) { return ...; })
template <class S, class F>
[[nodiscard]] ParamGenerator bindings(F f) {
  return [f = std::move(f)](const Task& t, const State& s) -> std::vector<Values> {
    return f(t, state_as<S>(s));
  };
}

/// A method template: refines tasks named `task`.
struct MethodTemplate {
  std::string name = {};                     ///< unique among the methods of `task`
  std::string task = {};                     ///< the task name it refines
  std::vector<std::string> parameters = {};  ///< parameter names (documentation and traces)
  ParamGenerator params = {};                ///< empty: exactly one binding, no parameters
  Applicability applicable = {};             ///< empty: always applicable
  Body body = {};                            ///< the body, copied fresh into each instance
  /// Applied to ξ when an instance ends, however it ends: after its last step, when it fails
  /// (before Retry), or when its stack ends with it open (an abort). For what a method holds
  /// while it runs, e.g. a resource claim, so that no way out leaks it. Context::last is null.
  Finally finally = {};

  /// Throws std::invalid_argument when a name is empty or the body is missing.
  void validate() const;
};

/// The operational models M: task name -> method templates, in registration order.
class MethodLibrary {
 public:
  /// Registers a method; throws std::invalid_argument when invalid or when `task` already has a
  /// method with that name.
  void add(MethodTemplate method);
  /// Instances(M, τ, ξ): every template for τ.name, for every parameter binding, whose
  /// applicability condition holds in `state`; in registration then binding order.
  [[nodiscard]] std::vector<MethodInstance> instances(const Task& task, const State& state) const;
  /// True when some method refines tasks named `task`.
  [[nodiscard]] bool has_task(const std::string& task) const { return methods_.count(task) > 0; }
  /// The method templates for a task name (empty when none).
  [[nodiscard]] const std::vector<MethodTemplate>& methods(const std::string& task) const;

 private:
  std::map<std::string, std::vector<MethodTemplate>> methods_;
};

}  // namespace raekit::acting
