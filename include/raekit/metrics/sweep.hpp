#pragma once
/// Aggregation of benchmark sweeps: many RunResults -> per (order, engine) statistics.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "raekit/metrics/result.hpp"
#include "raekit/metrics/stats.hpp"

namespace raekit::metrics {

/// Statistics of the runs of one (order, engine) pair.
struct GroupStats {
  std::string order;
  std::string engine;
  int runs = 0;
  int successes = 0;
  Interval success_ci;        ///< Wilson 95 % interval of successes / runs
  Summary score;
  Summary normalized_score;   ///< score / max_score (0 when max_score is 0)
  Summary efficiency;         ///< over all runs (failures count as 0)
  Summary cost;               ///< over successful runs only
  Summary sim_time, wall_time, planning_time;
  Summary retries, failed_commands;
  int arm_collisions = 0;
  /// Runs whose result carries achievable_score (results written before it do not), their
  /// summed score and achievable score, and how many of them reached it.
  int achievable_runs = 0;
  long achieved_points = 0, achievable_points = 0;
  int full_score = 0;
  [[nodiscard]] double success_rate() const { return runs ? double(successes) / runs : 0.0; }
  /// Sum of scores / sum of achievable scores over achievable_runs (0 when none or all 0).
  [[nodiscard]] double score_over_achievable() const {
    return achievable_points > 0 ? double(achieved_points) / achievable_points : 0.0;
  }
};

/// Group `runs` by (order, engine), sorted by order then engine.
[[nodiscard]] std::vector<GroupStats> aggregate_runs(const std::vector<RunResult>& runs);

/// One engine's runs over every order: the sums behind a sweep's "overall" line.
struct EngineTotals {
  std::string engine;
  int runs = 0, successes = 0, orders = 0;
  int achievable_runs = 0, full_score = 0;
  long achieved_points = 0, achievable_points = 0;
  double sim_time = 0.0, wall_time = 0.0;  ///< summed over runs (s)
  [[nodiscard]] double score_over_achievable() const {
    return achievable_points > 0 ? double(achieved_points) / achievable_points : 0.0;
  }
};
/// Pool `groups` per engine (sorted by engine).
[[nodiscard]] std::vector<EngineTotals> totals_by_engine(const std::vector<GroupStats>& groups);
[[nodiscard]] nlohmann::json to_json(const EngineTotals& t);

[[nodiscard]] nlohmann::json to_json(const GroupStats& g);
[[nodiscard]] nlohmann::json to_json(const std::vector<GroupStats>& groups);

}  // namespace raekit::metrics
