#include "raekit/metrics/sweep.hpp"

#include <map>
#include <utility>

namespace raekit::metrics {

namespace {

struct GroupAcc {
  int runs = 0, successes = 0, collisions = 0;
  Accumulator score, normalized, efficiency, cost, sim_time, wall_time, planning_time, retries,
      failed_commands;
};

}  // namespace

std::vector<GroupStats> aggregate_runs(const std::vector<RunResult>& runs) {
  std::map<std::pair<std::string, std::string>, GroupAcc> groups;
  for (const auto& r : runs) {
    GroupAcc& g = groups[{r.order, r.engine}];
    ++g.runs;
    if (r.success) {
      ++g.successes;
      g.cost.add(r.cost);
    }
    if (r.arm_collision) ++g.collisions;
    g.score.add(r.score);
    g.normalized.add(r.max_score > 0 ? double(r.score) / r.max_score : 0.0);
    g.efficiency.add(r.efficiency);
    g.sim_time.add(r.sim_time);
    g.wall_time.add(r.wall_time);
    g.planning_time.add(r.planning_time);
    g.retries.add(r.retries);
    g.failed_commands.add(r.failed_commands);
  }
  std::vector<GroupStats> out;
  for (const auto& [key, g] : groups) {
    GroupStats s;
    s.order = key.first;
    s.engine = key.second;
    s.runs = g.runs;
    s.successes = g.successes;
    s.success_ci = wilson_interval(g.successes, g.runs);
    s.score = g.score.summary();
    s.normalized_score = g.normalized.summary();
    s.efficiency = g.efficiency.summary();
    s.cost = g.cost.summary();
    s.sim_time = g.sim_time.summary();
    s.wall_time = g.wall_time.summary();
    s.planning_time = g.planning_time.summary();
    s.retries = g.retries.summary();
    s.failed_commands = g.failed_commands.summary();
    s.arm_collisions = g.collisions;
    out.push_back(std::move(s));
  }
  return out;
}

nlohmann::json to_json(const GroupStats& g) {
  return nlohmann::json{{"order", g.order},
                        {"engine", g.engine},
                        {"runs", g.runs},
                        {"successes", g.successes},
                        {"success_rate", g.success_rate()},
                        {"success_ci", to_json(g.success_ci)},
                        {"score", to_json(g.score)},
                        {"normalized_score", to_json(g.normalized_score)},
                        {"efficiency", to_json(g.efficiency)},
                        {"cost", to_json(g.cost)},
                        {"sim_time", to_json(g.sim_time)},
                        {"wall_time", to_json(g.wall_time)},
                        {"planning_time", to_json(g.planning_time)},
                        {"retries", to_json(g.retries)},
                        {"failed_commands", to_json(g.failed_commands)},
                        {"arm_collisions", g.arm_collisions}};
}

nlohmann::json to_json(const std::vector<GroupStats>& groups) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& g : groups) a.push_back(to_json(g));
  return a;
}

}  // namespace raekit::metrics
