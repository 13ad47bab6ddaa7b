#pragma once
/// The generator's random stream: std::mt19937_64 (its output is fixed by the C++ standard)
/// with hand-rolled sampling on top of orders::u01, so that a seed gives the same trial with
/// every standard library (std::uniform_*_distribution and std::shuffle differ between them).
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "raekit/orders/instances.hpp"

namespace raekit::gen {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  /// [0, 1).
  double u01() { return orders::u01(g_()); }
  bool chance(double p) { return u01() < p; }
  /// [lo, hi] (lo <= hi).
  int integer(int lo, int hi) {
    const int n = hi - lo + 1;
    const int k = static_cast<int>(u01() * n);
    return lo + (k < n ? k : n - 1);
  }
  /// [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * u01(); }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(integer(0, static_cast<int>(v.size()) - 1))];
  }
  /// Index i with probability weights[i] / sum (weights >= 0, sum > 0).
  std::size_t weighted(const std::vector<double>& weights) {
    double sum = 0;
    for (double w : weights) sum += w;
    double x = u01() * sum;
    for (std::size_t i = 0; i < weights.size(); ++i) {
      if (x < weights[i]) return i;
      x -= weights[i];
    }
    return weights.size() - 1;
  }
  /// Fisher-Yates.
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (int i = static_cast<int>(v.size()) - 1; i > 0; --i)
      std::swap(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(integer(0, i))]);
  }

 private:
  std::mt19937_64 g_;
};

}  // namespace raekit::gen
