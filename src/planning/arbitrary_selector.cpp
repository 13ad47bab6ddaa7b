#include <stdexcept>

#include "raekit/planning/selector.hpp"

namespace raekit::planning {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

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
