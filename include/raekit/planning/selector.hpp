#pragma once
/// Method selectors for the acting engine. The interface (acting::MethodSelector, ChoiceContext)
/// is owned by acting so that acting does not depend on planning; planning holds implementations:
/// RAE's own arbitrary choice here, RAE-Plan / UPOM later.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "raekit/acting/selector.hpp"

namespace raekit::planning {

using acting::ChoiceContext;
using acting::MethodSelector;

/// RAE's "arbitrarily choose m ∈ Candidates": a seeded pseudo-random choice. The choice depends
/// only on (seed, decision index, number of candidates), so a run is reproducible from its seed.
class ArbitrarySelector final : public MethodSelector {
 public:
  explicit ArbitrarySelector(std::uint64_t seed) : seed_(seed) {}
  /// A uniform index in [0, candidates.size()) from splitmix64(seed, context.decision).
  [[nodiscard]] std::size_t choose(const acting::Task& task,
                                   const std::vector<acting::MethodInstance>& candidates,
                                   const acting::State& state,
                                   const ChoiceContext& context) override;
  /// The index chosen among `n` candidates at decision `decision` (n >= 1).
  [[nodiscard]] std::size_t pick(std::uint64_t decision, std::size_t n) const;
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
};

}  // namespace raekit::planning
