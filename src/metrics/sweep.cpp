#include "raekit/metrics/sweep.hpp"

#include <map>
#include <utility>

namespace raekit::metrics {

namespace {

struct GroupAcc {
  int runs = 0, successes = 0, collisions = 0, achievable_runs = 0, full_score = 0;
  long achieved = 0, achievable = 0;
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
    if (r.achievable_score >= 0) {
      ++g.achievable_runs;
      g.achieved += r.score;
      g.achievable += r.achievable_score;
      g.full_score += r.score >= r.achievable_score;
    }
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
    s.achievable_runs = g.achievable_runs;
    s.achieved_points = g.achieved;
    s.achievable_points = g.achievable;
    s.full_score = g.full_score;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<EngineTotals> totals_by_engine(const std::vector<GroupStats>& groups) {
  std::map<std::string, EngineTotals> by;
  for (const auto& g : groups) {
    EngineTotals& t = by[g.engine];
    t.engine = g.engine;
    ++t.orders;
    t.runs += g.runs;
    t.successes += g.successes;
    t.achievable_runs += g.achievable_runs;
    t.full_score += g.full_score;
    t.achieved_points += g.achieved_points;
    t.achievable_points += g.achievable_points;
    t.sim_time += g.sim_time.mean * g.sim_time.n;
    t.wall_time += g.wall_time.mean * g.wall_time.n;
  }
  std::vector<EngineTotals> out;
  for (auto& [e, t] : by) out.push_back(std::move(t));
  return out;
}

nlohmann::json to_json(const EngineTotals& t) {
  return nlohmann::json{{"engine", t.engine},
                        {"orders", t.orders},
                        {"runs", t.runs},
                        {"successes", t.successes},
                        {"achievable_runs", t.achievable_runs},
                        {"achieved_points", t.achieved_points},
                        {"achievable_points", t.achievable_points},
                        {"score_over_achievable", t.score_over_achievable()},
                        {"full_score", t.full_score},
                        {"sim_time", t.sim_time},
                        {"wall_time", t.wall_time}};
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
                        {"arm_collisions", g.arm_collisions},
                        {"achievable_runs", g.achievable_runs},
                        {"achieved_points", g.achieved_points},
                        {"achievable_points", g.achievable_points},
                        {"score_over_achievable", g.score_over_achievable()},
                        {"full_score", g.full_score}};
}

nlohmann::json to_json(const std::vector<GroupStats>& groups) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& g : groups) a.push_back(to_json(g));
  return a;
}

}  // namespace raekit::metrics
