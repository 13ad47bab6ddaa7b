#include <stdexcept>

#include "raekit/common/random.hpp"
#include "raekit/planning/selector.hpp"

namespace raekit::planning {

std::size_t ArbitrarySelector::pick(std::uint64_t decision, std::size_t n) const {
  if (n == 0) throw std::invalid_argument("ArbitrarySelector: no candidates");
  // Two rounds so that nearby (seed, decision) pairs give unrelated draws.
  const std::uint64_t r = splitmix64(splitmix64(seed_) ^ decision);
  // Lemire's multiply-shift maps r to [0, n) without the bias of r % n worth noting.
  return static_cast<std::size_t>((static_cast<unsigned __int128>(r) * n) >> 64);
}

std::size_t ArbitrarySelector::choose(const acting::Task&,
                                      const std::vector<acting::MethodInstance>& candidates,
                                      const acting::State&, const ChoiceContext& context) {
  return pick(context.decision, candidates.size());
}

}  // namespace raekit::planning
