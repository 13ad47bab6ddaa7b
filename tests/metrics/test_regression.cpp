// `raekit check` logic: a summary against a baseline summary.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "raekit/common/error.hpp"
#include "raekit/metrics/regression.hpp"
#include "raekit/metrics/sweep_runner.hpp"

using namespace raekit::metrics;
namespace fs = std::filesystem;

namespace {

/// A group of `n` runs, `successes` of them successful with costs `cost` +- `spread` (alternating)
/// and sim time 2 x cost; scores 10 on success, `fail_score` otherwise.
GroupStats group(const std::string& order, const std::string& engine, int n, int successes,
                 double cost, double spread = 1.0, int fail_score = 0) {
  std::vector<RunResult> runs;
  for (int i = 0; i < n; ++i) {
    RunResult r;
    r.order = order;
    r.engine = engine;
    r.seed = std::uint64_t(i);
    r.success = i < successes;
    r.max_score = 10;
    r.score = r.success ? 10 : fail_score;
    r.cost = cost + (i % 2 ? spread : -spread);
    r.sim_time = 2.0 * r.cost;
    r.finalize();
    runs.push_back(r);
  }
  return summarize_runs(runs).at(0);
}

std::vector<GroupStats> baseline() {
  return {group("a.yaml", "rae", 50, 40, 50.0), group("a.yaml", "rae-plan", 50, 45, 40.0)};
}

bool has(const CheckReport& r, const std::string& engine, const std::string& metric,
         bool regression = true) {
  for (const auto& f : r.findings)
    if (f.engine == engine && f.metric == metric && f.regression == regression) return true;
  return false;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("raekit-check-test-" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST(Regression, EqualSummariesPass) {
  const auto r = check_regressions(baseline(), baseline());
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.compared, 2);
  EXPECT_TRUE(r.findings.empty());
  EXPECT_EQ(format_check_report(r), "check: ok: 2 group(s) compared, nothing got worse\n");
}

TEST(Regression, SuccessRateBelowTheBaselineInterval) {
  // rae baseline 40/50: Wilson lo = 0.6696; 34/50 = 0.68 passes, 33/50 = 0.66 fails.
  ASSERT_NEAR(wilson_interval(40, 50).lo, 0.6696, 1e-3);
  auto cur = baseline();
  cur[0] = group("a.yaml", "rae", 50, 34, 50.0);
  EXPECT_TRUE(check_regressions(baseline(), cur).ok());
  cur[0] = group("a.yaml", "rae", 50, 33, 50.0);
  const auto r = check_regressions(baseline(), cur);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.regressions(), 1);
  EXPECT_TRUE(has(r, "rae", "success rate"));
  // Better is never worse.
  cur[0] = group("a.yaml", "rae", 50, 50, 30.0);
  EXPECT_TRUE(check_regressions(baseline(), cur).ok());
}

TEST(Regression, CostAndSimTimeNeedToleranceAndStandardErrors) {
  auto cur = baseline();
  cur[1] = group("a.yaml", "rae-plan", 50, 45, 46.0);  // +15 %, tiny standard errors
  auto r = check_regressions(baseline(), cur);
  EXPECT_TRUE(has(r, "rae-plan", "mean cost"));
  EXPECT_TRUE(has(r, "rae-plan", "mean sim time"));
  EXPECT_EQ(r.regressions(), 2);
  cur[1] = group("a.yaml", "rae-plan", 50, 45, 43.0);  // +7.5 %: within the 10 % tolerance
  EXPECT_TRUE(check_regressions(baseline(), cur).ok());
  CheckOptions strict;
  strict.cost_tol = 0.05;
  r = check_regressions(baseline(), cur, strict);
  EXPECT_TRUE(has(r, "rae-plan", "mean cost"));
  EXPECT_FALSE(has(r, "rae-plan", "mean sim time"));  // its own tolerance, still 10 %
  // +15 % but very noisy (spread 40: SE ~ 6 each): not beyond 2 standard errors.
  auto noisy_base = baseline();
  noisy_base[1] = group("a.yaml", "rae-plan", 50, 45, 40.0, 40.0);
  cur[1] = group("a.yaml", "rae-plan", 50, 45, 46.0, 40.0);
  EXPECT_TRUE(check_regressions(noisy_base, cur).ok());
}

TEST(Regression, ScoreFall) {
  // Failures that used to score 9 now score 0: mean 9.9 -> 9.0 (-9 %); tolerance 5 % catches it.
  std::vector<GroupStats> base = {group("a.yaml", "rae", 50, 45, 50.0, 1.0, 9)};
  std::vector<GroupStats> cur = {group("a.yaml", "rae", 50, 45, 50.0, 1.0, 0)};
  EXPECT_TRUE(check_regressions(base, cur).ok());
  CheckOptions o;
  o.score_tol = 0.05;
  const auto r = check_regressions(base, cur, o);
  EXPECT_TRUE(has(r, "rae", "mean score"));
  EXPECT_EQ(r.regressions(), 1);
}

TEST(Regression, MissingGroupsFailNewGroupsAreInfo) {
  auto cur = baseline();
  cur.pop_back();
  cur.push_back(group("b.yaml", "rae", 10, 10, 30.0));
  const auto r = check_regressions(baseline(), cur);
  EXPECT_EQ(r.compared, 1);
  EXPECT_EQ(r.regressions(), 1);
  EXPECT_TRUE(has(r, "rae-plan", "group"));
  ASSERT_EQ(r.findings.size(), 2u);
  EXPECT_FALSE(r.findings[1].regression);
  EXPECT_EQ(r.findings[1].order, "b.yaml");
  const std::string text = format_check_report(r);
  EXPECT_EQ(text.rfind("check: FAILED: 1 regression(s) (1 group(s) compared)\n", 0), 0u) << text;
  std::istringstream in(text);
  std::string l1, head, row1, row2;
  std::getline(in, l1);
  std::getline(in, head);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_EQ(head.find("order"), row1.find("a.yaml")) << text;  // aligned columns
  EXPECT_EQ(head.find("metric"), row1.find("group")) << text;
  EXPECT_EQ(row1.rfind("WORSE", 0), 0u);
  EXPECT_EQ(row2.rfind("info", 0), 0u);
  EXPECT_NE(row2.find("new group (not in the baseline)"), std::string::npos);
  // New groups alone do not fail.
  auto more = baseline();
  more.push_back(group("b.yaml", "rae", 10, 10, 30.0));
  EXPECT_TRUE(check_regressions(baseline(), more).ok());
}

TEST(Regression, RunCheckOnFiles) {
  TempDir t;
  fs::create_directories(t.path / "base");
  write_summaries(t.path / "base", baseline());
  auto worse = baseline();
  worse[0] = group("a.yaml", "rae", 50, 20, 50.0);
  fs::create_directories(t.path / "new");
  write_summaries(t.path / "new", worse);
  std::ostringstream out;
  EXPECT_EQ(run_check(t.path / "base" / "summary.json", t.path / "base" / "summary.json", {}, out),
            0);
  out.str("");
  EXPECT_EQ(run_check(t.path / "base" / "summary.json", t.path / "new", {}, out), 1);
  EXPECT_NE(out.str().find("success rate"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("0.400 [0.276, 0.538] (20/50)"), std::string::npos) << out.str();

  EXPECT_THROW(run_check(t.path / "nope.json", t.path / "new", {}, out), raekit::InputError);
  {
    std::ofstream f(t.path / "bad.json");
    f << "{\"schema\": 1, \"groups\": [{\"order\": 3}]}";
  }
  try {
    (void)run_check(t.path / "base", t.path / "bad.json", {}, out);
    FAIL();
  } catch (const raekit::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((t.path / "bad.json").string() + ": not a sweep summary",
                                          0),
              0u)
        << e.what();
  }
  CheckOptions bad;
  bad.cost_tol = -1;
  EXPECT_THROW(run_check(t.path / "base", t.path / "base", bad, out), raekit::InputError);
}
