#pragma once
/// Portable seed arithmetic shared by every module: results are derived from seeds, so these are
/// specified bit for bit (unlike std::hash and the std distributions) and never change. Header
/// only and dependency free, so that any module can use it without linking raekit_common.
#include <cstdint>
#include <string_view>

namespace raekit {

/// The increment of SplitMix64 (2^64 / golden ratio).
inline constexpr std::uint64_t kSplitMix64Gamma = 0x9e3779b97f4a7c15ULL;

/// SplitMix64 (Steele, Lea, Flood 2014) as a mixing function: the output of the reference
/// generator whose state was `x` before its step. Nearby inputs give unrelated outputs.
[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += kSplitMix64Gamma;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// SplitMix64 as a generator: the next output of the stream whose state is `state`.
[[nodiscard]] constexpr std::uint64_t splitmix64_next(std::uint64_t& state) {
  const std::uint64_t r = splitmix64(state);
  state += kSplitMix64Gamma;
  return r;
}

/// A sub-seed of `seed` for the stream named by `tags`, one splitmix64 round per tag:
/// derive_seed(s, a, b) = splitmix64(splitmix64(s ^ a) ^ b).
template <class... Tags>
[[nodiscard]] constexpr std::uint64_t derive_seed(std::uint64_t seed, Tags... tags) {
  ((seed = splitmix64(seed ^ static_cast<std::uint64_t>(tags))), ...);
  return seed;
}

/// The top 53 bits of `bits` as a double in [0, 1) (exact, the same everywhere).
[[nodiscard]] constexpr double to_unit(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// FNV-1a (64 bit) of a name: a fixed stream tag for it.
[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

}  // namespace raekit
