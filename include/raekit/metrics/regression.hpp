#pragma once
/// Regression check of one sweep summary against a baseline summary (`raekit check`).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "raekit/metrics/sweep.hpp"

namespace raekit::metrics {

/// Tolerances of the check. A mean is worse when it moved the bad way by more than the
/// relative tolerance AND by more than `sigmas` standard errors of the difference
/// (sqrt(se_base^2 + se_new^2)).
struct CheckOptions {
  double cost_tol = 0.10;      ///< mean cost (successful runs) may rise by this fraction
  double sim_time_tol = 0.10;  ///< mean sim time may rise by this fraction
  double score_tol = 0.10;     ///< mean score may fall by this fraction
  double sigmas = 2.0;         ///< standard errors the difference must exceed
  /// Throws InputError unless every tolerance is >= 0 (finite) and sigmas >= 0.
  void validate() const;
};

/// One line of the check's report.
struct Finding {
  bool regression = false;  ///< false: information only (e.g. a group new in NEW)
  std::string order, engine, metric;
  std::string baseline, current;  ///< the values, formatted
  std::string why;
};

/// The outcome of a check.
struct CheckReport {
  int compared = 0;               ///< groups present in both summaries
  std::vector<Finding> findings;  ///< regressions and information, in group order
  [[nodiscard]] int regressions() const;
  [[nodiscard]] bool ok() const { return regressions() == 0; }
};

/// Compare `current` with `baseline`, group by group ((order, engine)): worse when the success
/// rate is below the baseline's Wilson interval (rate < lo), mean cost or sim time rose, or mean
/// score fell, beyond the tolerances (CheckOptions). A baseline group missing from `current` is
/// a regression; a group only in `current` is information.
[[nodiscard]] CheckReport check_regressions(const std::vector<GroupStats>& baseline,
                                            const std::vector<GroupStats>& current,
                                            const CheckOptions& opts = {});

/// A readable report: a first line with the verdict, then a table of the findings.
[[nodiscard]] std::string format_check_report(const CheckReport& report);

/// `raekit check`: read both summaries (read_summary: a file or a sweep directory), print the
/// report to `out`, return 1 when something got worse, 0 otherwise. Throws InputError on a
/// missing or invalid summary or bad options.
int run_check(const std::filesystem::path& baseline, const std::filesystem::path& current,
              const CheckOptions& opts, std::ostream& out);

}  // namespace raekit::metrics
