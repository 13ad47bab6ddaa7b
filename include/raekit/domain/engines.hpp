#pragma once
/// The method selectors `raekit run --engine NAME` can use, by name: a small registry so that
/// another engine (e.g. "rae-plan") is added without touching the domain's code. "rae" (RAE's
/// arbitrary choice, planning::ArbitrarySelector(seed)) is built in.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "raekit/acting/method.hpp"
#include "raekit/acting/selector.hpp"
#include "raekit/domain/belief.hpp"

namespace raekit::domain {

/// What a selector factory may use.
struct SelectorContext {
  std::uint64_t seed = 1;
  const acting::MethodLibrary* library = nullptr;  ///< the operational models
  double time_limit = -1.0;                        ///< the trial's (public) time limit
};

/// A built selector, with optional counters the run reports.
struct EngineSelector {
  std::unique_ptr<acting::MethodSelector> selector;
  std::function<double()> planning_time;  ///< wall s spent planning (empty: 0)
  std::function<long()> rollouts;         ///< simulated rollouts (empty: 0)
};

using SelectorFactory = std::function<EngineSelector(const SelectorContext&)>;

/// Registers (or replaces) engine `name`. Call it from a static registrar
/// (RAEKIT_REGISTER_ENGINE) in the engine's own translation unit, linked into the binary.
void register_engine(const std::string& name, SelectorFactory factory);
/// The registered engine names, sorted.
[[nodiscard]] std::vector<std::string> engine_names();
/// Builds engine `name`; throws InputError("engine", 0, "unknown engine ...") when unknown.
[[nodiscard]] EngineSelector make_selector(const std::string& name, const SelectorContext& ctx);

struct EngineRegistrar {
  EngineRegistrar(const std::string& name, SelectorFactory factory) {
    register_engine(name, std::move(factory));
  }
};

}  // namespace raekit::domain

#define RAEKIT_ENGINE_CONCAT2(a, b) a##b
#define RAEKIT_ENGINE_CONCAT(a, b) RAEKIT_ENGINE_CONCAT2(a, b)
/// RAEKIT_REGISTER_ENGINE("rae-plan", [](const raekit::domain::SelectorContext& c) {...});
#define RAEKIT_REGISTER_ENGINE(name, factory)                                        \
  static const ::raekit::domain::EngineRegistrar RAEKIT_ENGINE_CONCAT(raekit_engine_, \
                                                                      __LINE__){name, factory}
