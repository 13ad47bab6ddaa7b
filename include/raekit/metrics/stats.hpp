#pragma once
/// Statistics for benchmark sweeps: Wilson score intervals for success rates, Welford summaries.
#include <vector>

#include <nlohmann/json.hpp>

namespace raekit::metrics {

/// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 1.0;
};

/// Wilson score interval for a binomial proportion `successes / n` at normal quantile `z`
/// (default: 95 %). n = 0 gives [0, 1]. Throws std::invalid_argument unless 0 <= successes <= n
/// and z > 0.
[[nodiscard]] Interval wilson_interval(int successes, int n, double z = 1.959963984540054);

/// Summary statistics of a sample.
struct Summary {
  int n = 0;
  double mean = 0.0;     ///< 0 for an empty sample
  double stddev = 0.0;   ///< sample standard deviation (divisor n - 1); 0 when n < 2
  double stderr_ = 0.0;  ///< standard error of the mean, stddev / sqrt(n); 0 when n < 2
  double min = 0.0, max = 0.0;  ///< 0 for an empty sample
};

/// Streaming accumulator (Welford's algorithm: numerically stable single pass).
class Accumulator {
 public:
  /// Add one observation. Throws std::invalid_argument on NaN or infinity.
  void add(double x);
  [[nodiscard]] int count() const { return n_; }
  [[nodiscard]] Summary summary() const;

 private:
  int n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, min_ = 0.0, max_ = 0.0;
};

/// Summary of `xs` (see Summary; throws std::invalid_argument on a non-finite value).
[[nodiscard]] Summary summarize(const std::vector<double>& xs);

[[nodiscard]] nlohmann::json to_json(const Interval& i);
[[nodiscard]] nlohmann::json to_json(const Summary& s);

}  // namespace raekit::metrics
