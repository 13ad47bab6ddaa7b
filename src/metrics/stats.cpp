#include "raekit/metrics/stats.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace raekit::metrics {

Interval wilson_interval(int successes, int n, double z) {
  if (n < 0 || successes < 0 || successes > n)
    throw std::invalid_argument(
        fmt::format("wilson_interval: need 0 <= successes <= n, got {}/{}", successes, n));
  if (!(z > 0.0) || !std::isfinite(z))
    throw std::invalid_argument("wilson_interval: z must be finite and > 0");
  if (n == 0) return {0.0, 1.0};
  const double nn = n;
  const double p = successes / nn;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double center = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  Interval i{std::max(0.0, center - half), std::min(1.0, center + half)};
  // Exact bounds at the extremes (the formula gives them up to rounding).
  if (successes == 0) i.lo = 0.0;
  if (successes == n) i.hi = 1.0;
  return i;
}

void Accumulator::add(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("summarize: non-finite value");
  ++n_;
  if (n_ == 1) {
    min_ = max_ = x;
  } else {
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  const double delta = x - mean_;
  mean_ += delta / n_;
  m2_ += delta * (x - mean_);
}

Summary Accumulator::summary() const {
  Summary s;
  s.n = n_;
  if (n_ == 0) return s;
  s.mean = mean_;
  s.min = min_;
  s.max = max_;
  if (n_ >= 2) {
    s.stddev = std::sqrt(std::max(0.0, m2_ / (n_ - 1)));
    s.stderr_ = s.stddev / std::sqrt(static_cast<double>(n_));
  }
  return s;
}

Summary summarize(const std::vector<double>& xs) {
  Accumulator a;
  for (double x : xs) a.add(x);
  return a.summary();
}

nlohmann::json to_json(const Interval& i) { return nlohmann::json{{"lo", i.lo}, {"hi", i.hi}}; }

nlohmann::json to_json(const Summary& s) {
  return nlohmann::json{{"n", s.n},           {"mean", s.mean}, {"stddev", s.stddev},
                        {"stderr", s.stderr_}, {"min", s.min},   {"max", s.max}};
}

}  // namespace raekit::metrics
