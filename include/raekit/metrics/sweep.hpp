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
  [[nodiscard]] double success_rate() const { return runs ? double(successes) / runs : 0.0; }
};

/// Group `runs` by (order, engine), sorted by order then engine.
[[nodiscard]] std::vector<GroupStats> aggregate_runs(const std::vector<RunResult>& runs);

[[nodiscard]] nlohmann::json to_json(const GroupStats& g);
[[nodiscard]] nlohmann::json to_json(const std::vector<GroupStats>& groups);

}  // namespace raekit::metrics
