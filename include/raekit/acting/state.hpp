#pragma once
/// The engine's view of the world, ξ in the book: an abstract, copyable state that the domain
/// implements.
#include <memory>
#include <string>

namespace raekit::acting {

/// The current state ξ. The domain derives from it; the engine only passes it to method
/// preconditions, parameter generators, bodies and assignments. clone() lets a planner (RAE-Plan)
/// simulate refinements on a copy.
class State {
 public:
  virtual ~State() = default;
  /// A deep copy.
  [[nodiscard]] virtual std::unique_ptr<State> clone() const = 0;
  /// A one-line description for traces (may be empty).
  [[nodiscard]] virtual std::string describe() const { return {}; }

 protected:
  State() = default;
  State(const State&) = default;
  State& operator=(const State&) = default;
};

/// The domain state behind `s`; throws std::bad_cast when it is another type.
template <class S>
[[nodiscard]] const S& state_as(const State& s) {
  return dynamic_cast<const S&>(s);
}
/// The domain state behind `s`; throws std::bad_cast when it is another type.
template <class S>
[[nodiscard]] S& state_as(State& s) {
  return dynamic_cast<S&>(s);
}

/// Convenience base: `struct MyState : CloneableState<MyState> { ... };` gets clone() for free.
template <class Derived>
class CloneableState : public State {
 public:
  [[nodiscard]] std::unique_ptr<State> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

}  // namespace raekit::acting
