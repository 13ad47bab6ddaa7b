#pragma once
// Whole runs on the simulated cell for the challenge tests: run an order with a trace, read the
// trace back, describe a result.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "raekit/domain/run.hpp"

namespace raekit::domain::testing {

inline std::string order_path(const std::string& name) {
  return std::string(RAEKIT_SOURCE_DIR) + "/orders/" + name;
}

/// A trace path in the temp directory, unique per test name and seed.
inline std::string trace_path(const std::string& name, std::uint64_t seed) {
  const auto dir = std::filesystem::temp_directory_path() / "raekit_domain_challenges";
  std::filesystem::create_directories(dir);
  return (dir / fmt::format("{}_{}.jsonl", name, seed)).string();
}

inline metrics::RunResult run_with_trace(const std::string& order, std::uint64_t seed,
                                         const std::string& trace, const RunHooks& hooks = {}) {
  RunOptions o;
  o.order = order;
  o.seed = seed;
  o.quiet = true;
  o.trace = trace;
  return run_order(o, hooks);
}

/// Every line of a JSONL trace.
inline std::vector<nlohmann::json> read_trace(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

/// A planning engine's decisions in a trace: the plan_decision and plan_outcome events by
/// decision index.
struct PlannedDecisions {
  std::map<std::uint64_t, nlohmann::json> decided, happened;
};
inline PlannedDecisions planned_decisions(const std::vector<nlohmann::json>& trace) {
  PlannedDecisions p;
  for (const auto& e : trace) {
    if (e.value("k", "") != "event") continue;
    if (e["event"] == "plan_decision") p.decided[e["decision"].get<std::uint64_t>()] = e;
    if (e["event"] == "plan_outcome") p.happened[e["decision"].get<std::uint64_t>()] = e;
  }
  return p;
}

/// Two runs' reproducible metrics are equal (the wall and planning times aside).
inline void expect_same_metrics(const metrics::RunResult& a, const metrics::RunResult& b) {
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.sim_time, b.sim_time);
  EXPECT_EQ(a.retries, b.retries);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_EQ(a.rollouts, b.rollouts);
  EXPECT_EQ(a.planned_decisions, b.planned_decisions);
}

inline std::string describe(const metrics::RunResult& r) {
  std::string s = fmt::format("score {}/{} sim {:.1f} s cost {:.1f} retries {}", r.score,
                              r.max_score, r.sim_time, r.cost, r.retries);
  for (const auto& l : r.lost) s += "\n  lost: " + l;
  for (const auto& w : r.warnings) s += "\n  warning: " + w;
  return s;
}

}  // namespace raekit::domain::testing
