// Sweeps: seed/shard parsing, planning, progress output, summary writers, resume after a kill,
// run errors, shard + merge == whole, the subprocess runner (with a stand-in executable).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "raekit/common/atomic_file.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/sweep_runner.hpp"

using namespace raekit::metrics;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// A fresh directory under the system temp dir, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("raekit-sweep-test-" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

SweepOptions options(const fs::path& out, const std::string& seeds = "1-6") {
  SweepOptions o;
  o.orders = {"b.yaml", "a.yaml"};
  o.engines = {"rae", "rae-plan"};
  o.seeds = parse_seeds(seeds);
  o.out = out;
  o.quiet = true;
  return o;
}

/// A fake runner that records which keys it ran.
struct Counting {
  std::mutex mu;
  std::multiset<RunKey> ran;
  RunFn fn() {
    return [this](const RunSpec& s) {
      std::lock_guard<std::mutex> g(mu);
      ran.insert(s.key());
      return fake_result(s);
    };
  }
};

std::set<RunKey> keys_in(const fs::path& jsonl) {
  std::set<RunKey> out;
  for (const auto& line : lines_of(slurp(jsonl)))
    EXPECT_TRUE(out.insert(key_of(run_result_from_json(nlohmann::json::parse(line)))).second)
        << "duplicate line " << line;
  return out;
}

std::set<RunKey> all_keys(const SweepOptions& o) {
  std::set<RunKey> out;
  for (const auto& s : plan_runs(o)) out.insert(s.key());
  return out;
}

RunResult known(const std::string& order, const std::string& engine, std::uint64_t seed,
                bool success, int score, double cost) {
  RunResult r;
  r.order = order;
  r.engine = engine;
  r.seed = seed;
  r.success = success;
  r.score = score;
  r.max_score = 10;
  r.cost = cost;
  r.sim_time = 2.0 * cost;
  r.wall_time = 1.0;
  r.retries = seed % 2 ? 1 : 0;
  r.planning_time = 0.5;
  r.finalize();
  return r;
}

}  // namespace

TEST(SweepParse, SeedsListsAndRanges) {
  EXPECT_EQ(parse_seeds("1-5"), (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_seeds("1,3,7-9"), (std::vector<std::uint64_t>{1, 3, 7, 8, 9}));
  EXPECT_EQ(parse_seeds(" 9, 3 ,3,4-4"), (std::vector<std::uint64_t>{3, 4, 9}));
  EXPECT_EQ(parse_seeds("0"), (std::vector<std::uint64_t>{0}));
  for (const char* bad : {"", "5-3", "a", "1,,2", "1-", "-3", "1.5", "2-x", "1-2-3"})
    EXPECT_THROW((void)parse_seeds(bad), raekit::InputError) << bad;
  EXPECT_EQ(format_seeds(parse_seeds("1-3,7,9-10")), "1-3,7,9-10");
  EXPECT_EQ(format_seeds({5}), "5");
  try {
    (void)parse_seeds("5-3");
    FAIL();
  } catch (const raekit::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--seeds: reversed seed range '5-3'");
  }
}

TEST(SweepParse, NamesAndShards) {
  EXPECT_EQ(parse_name_list("rae,rae-plan,rae"), (std::vector<std::string>{"rae", "rae-plan"}));
  EXPECT_THROW((void)parse_name_list("rae,"), raekit::InputError);
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_TRUE(parse_shard("0/1").whole());
  for (const char* bad : {"5/5", "1/0", "-1/3", "1", "a/b", "1/2/3", ""})
    EXPECT_THROW((void)parse_shard(bad), raekit::InputError) << bad;
}

TEST(SweepPlan, SortedAndShardsPartitionTheFullList) {
  TempDir t;
  auto o = options(t.path, "1-7");
  const auto full = plan_runs(o);
  ASSERT_EQ(full.size(), 2u * 2u * 7u);
  EXPECT_EQ(full.front().key(), (RunKey{"a.yaml", "rae", 1}));
  EXPECT_EQ(full.back().key(), (RunKey{"b.yaml", "rae-plan", 7}));
  for (std::size_t i = 1; i < full.size(); ++i) EXPECT_LT(full[i - 1].key(), full[i].key());
  std::vector<RunKey> joined;
  for (int i = 0; i < 3; ++i) {
    o.shard = {i, 3};
    const auto part = plan_runs(o);
    for (std::size_t k = 0; k < part.size(); ++k)
      EXPECT_EQ(part[k].key(), full[k * 3 + std::size_t(i)].key());  // k-th run with k % 3 == i
    for (const auto& s : part) joined.push_back(s.key());
  }
  std::sort(joined.begin(), joined.end());
  ASSERT_EQ(joined.size(), full.size());
  for (std::size_t i = 0; i < full.size(); ++i) EXPECT_EQ(joined[i], full[i].key());
  o.shard = {3, 3};
  EXPECT_THROW(o.validate(), raekit::InputError);
  o.shard = {};
  o.jobs = 0;
  EXPECT_THROW(o.validate(), raekit::InputError);
}

TEST(SweepProgress, PlainLinesEveryIntervalAndEveryTenPercent) {
  std::ostringstream os;
  ProgressOptions po;
  po.interval = 5.0;
  ProgressReporter p(os, 20, 2, po);
  EXPECT_LT(p.eta(), 0.0);
  p.tick(0.0);  // first line at the start
  EXPECT_EQ(os.str(),
            "sweep: 0/20 runs (0%), 0 unsuccessful, 0 errors, elapsed 0s, ETA ?\n");
  p.run_finished(true, false, 2.0, 1.0);
  p.tick(1.0);  // 5 %: not yet a new tenth, not yet 5 s
  EXPECT_EQ(lines_of(os.str()).size(), 1u);
  p.run_finished(false, false, 4.0, 2.0);
  p.tick(2.0);  // 10 %
  // 18 left x mean 3 s / 2 jobs = 27 s
  EXPECT_DOUBLE_EQ(p.eta(), 27.0);
  EXPECT_EQ(lines_of(os.str()).at(1),
            "sweep: 2/20 runs (10%), 1 unsuccessful, 0 errors, elapsed 2s, ETA 27s");
  p.tick(3.0);  // nothing new, interval not over
  EXPECT_EQ(lines_of(os.str()).size(), 2u);
  p.run_finished(false, true, 0.0, 7.5);
  p.tick(7.5);  // 5 s since the last line
  EXPECT_EQ(lines_of(os.str()).at(2),
            "sweep: 3/20 runs (15%), 1 unsuccessful, 1 errors, elapsed 8s, ETA 17s");
  for (int i = 0; i < 17; ++i) p.run_finished(true, false, 60.0, 8.0);
  p.finish(3725.0);
  EXPECT_EQ(lines_of(os.str()).back(),
            "sweep: 20/20 runs (100%), 1 unsuccessful, 1 errors, elapsed 1h02m05s, ETA 0s");
  EXPECT_EQ(os.str().find('\r'), std::string::npos);
}

TEST(SweepProgress, TtyRewritesOneLine) {
  std::ostringstream os;
  ProgressOptions po;
  po.tty = true;
  po.bar_width = 10;
  ProgressReporter p(os, 4, 1, po);
  p.tick(0.0);
  p.run_finished(true, false, 1.0, 1.0);
  p.tick(1.0);
  p.finish(1.0);
  const std::string s = os.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);  // only the final newline
  EXPECT_EQ(s.back(), '\n');
  EXPECT_NE(s.find("\r[..........] 0/4 runs"), std::string::npos) << s;
  EXPECT_NE(s.find("\r[##........] 1/4 runs (25%), 0 unsuccessful, 0 errors, elapsed 1s, ETA 3s"
                   "\x1b[K"),
            std::string::npos)
      << s;
}

TEST(SweepProgress, Durations) {
  EXPECT_EQ(format_duration(0.4), "0s");
  EXPECT_EQ(format_duration(59.6), "1m00s");
  EXPECT_EQ(format_duration(3600 + 62), "1h01m02s");
  EXPECT_EQ(format_duration(-1), "?");
}

TEST(SweepSummary, WritersFromKnownRuns) {
  std::vector<RunResult> runs;
  // a.yaml/rae: 3 of 4 successful, costs 10, 20, 30 (mean 20, sd 10, se 10/sqrt 3).
  runs.push_back(known("a.yaml", "rae", 1, true, 10, 10.0));
  runs.push_back(known("a.yaml", "rae", 2, true, 10, 20.0));
  runs.push_back(known("a.yaml", "rae", 3, true, 10, 30.0));
  runs.push_back(known("a.yaml", "rae", 4, false, 6, 99.0));
  runs.push_back(known("x,\"y\".yaml", "rae-plan", 1, false, 0, 5.0));
  // a.yaml's runs record an achievable score of 10 (36 of 40 reached, 3 in full); x's does not.
  for (int i = 0; i < 4; ++i) runs[i].achievable_score = 10;
  const auto groups = summarize_runs(runs);
  ASSERT_EQ(groups.size(), 2u);

  const auto csv = lines_of(summary_csv(groups));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0],
            "order,engine,n,successes,success_rate,success_ci_lo,success_ci_hi,score_mean,"
            "score_se,cost_n,cost_mean,cost_se,efficiency_mean,efficiency_se,sim_time_mean,"
            "sim_time_se,wall_time_mean,wall_time_se,retries_mean,retries_se,"
            "planning_time_mean,planning_time_se,arm_collisions,achievable_runs,achieved_points,"
            "achievable_points,score_over_achievable,full_score");
  EXPECT_NE(csv[1].find(",4,36,40,0.9,3"), std::string::npos) << csv[1];
  EXPECT_NE(csv[2].find(",0,0,0,0,0"), std::string::npos) << csv[2];
  const auto ci = wilson_interval(3, 4);
  EXPECT_EQ(csv[1].rfind(fmt::format("a.yaml,rae,4,3,0.75,{},{},9,1,3,20,{},", ci.lo, ci.hi,
                                     10.0 / std::sqrt(3.0)),
                         0),
            0u)
      << csv[1];
  EXPECT_NE(csv[1].find(",0.5,0.28867513459481287,"), std::string::npos) << csv[1];  // retries
  EXPECT_EQ(csv[2].rfind("\"x,\"\"y\"\".yaml\",rae-plan,1,0,0,0,", 0), 0u) << csv[2];

  const auto md = lines_of(summary_markdown(groups));
  ASSERT_GE(md.size(), 4u);
  EXPECT_EQ(md[0].rfind("| order | engine | n | success [95% CI] | score | score / achievable "
                        "| cost",
                        0),
            0u);
  EXPECT_EQ(md[2].rfind(fmt::format("| a.yaml | rae | 4 | 75.0% [{:.1f}, {:.1f}] | 9.00 ± 1.00 "
                                    "| 0.90 (36/40) | 20.00 ± 5.77 |",
                                    100 * ci.lo, 100 * ci.hi),
                        0),
            0u)
      << md[2];
  EXPECT_NE(md[3].find("| rae-plan | 1 | 0.0% [0.0, 79.3] | 0.00 ± 0.00 | n/a | - |"),
            std::string::npos)
      << md[3];
  // The per-engine lines over all orders.
  const std::string all = summary_markdown(groups);
  EXPECT_NE(all.find("| rae | 1 | 4 | 3 of 4 | 0.90 (36/40) | 318 | 4 |"), std::string::npos)
      << all;
  EXPECT_NE(all.find("| rae-plan | 1 | 1 | 0 of 0 | n/a | 10 | 1 |"), std::string::npos) << all;

  const auto j = summary_json(groups);
  EXPECT_EQ(j["schema"], kSweepSchema);
  EXPECT_EQ(j["runs"], 5);
  ASSERT_EQ(j["groups"].size(), 2u);
  EXPECT_EQ(j["groups"][0]["order"], "a.yaml");
  EXPECT_EQ(j["groups"][0]["successes"], 3);
  EXPECT_DOUBLE_EQ(j["groups"][0]["success_ci"]["lo"].get<double>(), ci.lo);
  EXPECT_DOUBLE_EQ(j["groups"][0]["cost"]["mean"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(j["groups"][0]["cost"]["stderr"].get<double>(), 10.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(j["groups"][0]["efficiency"]["mean"].get<double>(),
                   (0.1 + 0.05 + 1.0 / 30.0) / 4.0);
  EXPECT_DOUBLE_EQ(j["groups"][0]["score_over_achievable"].get<double>(), 0.9);
  ASSERT_EQ(j["overall"].size(), 2u);
  EXPECT_EQ(j["overall"][0]["engine"], "rae");
  EXPECT_EQ(j["overall"][0]["achieved_points"], 36);
  EXPECT_EQ(j["overall"][0]["full_score"], 3);
  // Round trip through group_stats_from_json and read_summary.
  TempDir t;
  write_summaries(t.path, groups);
  const auto back = read_summary(t.path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(summary_json(back), j);
  EXPECT_EQ(slurp(t.path / "summary.csv"), summary_csv(groups));
  EXPECT_EQ(slurp(t.path / "summary.md"), summary_markdown(groups));
  // Input order does not matter (runs are sorted by key before aggregation).
  std::reverse(runs.begin(), runs.end());
  EXPECT_EQ(summary_json(summarize_runs(runs)).dump(), j.dump());
}

TEST(SweepRun, RecordsEveryRunOnceAndWritesSummaries) {
  TempDir t;
  auto o = options(t.path);
  o.jobs = 3;
  Counting c;
  const auto rep = run_sweep(o, c.fn(), std::cerr);
  EXPECT_EQ(rep.planned, 24);
  EXPECT_EQ(rep.executed, 24);
  EXPECT_EQ(rep.skipped, 0);
  EXPECT_EQ(rep.errors, 0);
  EXPECT_EQ(rep.recorded, 24);
  EXPECT_EQ(c.ran.size(), 24u);
  EXPECT_EQ(keys_in(t.path / "runs.jsonl"), all_keys(o));
  std::vector<RunResult> expected;
  for (const auto& s : plan_runs(o)) expected.push_back(fake_result(s));
  EXPECT_EQ(nlohmann::json::parse(slurp(t.path / "summary.json")),
            summary_json(summarize_runs(expected)));
  EXPECT_TRUE(fs::exists(t.path / "summary.csv"));
  EXPECT_TRUE(fs::exists(t.path / "summary.md"));
  const auto m = nlohmann::json::parse(slurp(t.path / "sweep.json"));
  EXPECT_EQ(m["seeds"], "1-6");
  EXPECT_EQ(m["engines"], (nlohmann::json{"rae", "rae-plan"}));
  ASSERT_EQ(m["invocations"].size(), 1u);
  EXPECT_EQ(m["invocations"][0]["shard"], "0/1");

  // The same command again runs nothing; more seeds add only the missing runs.
  Counting again;
  EXPECT_EQ(run_sweep(o, again.fn(), std::cerr).executed, 0);
  EXPECT_TRUE(again.ran.empty());
  auto more = options(t.path, "1-8");
  const auto rep2 = run_sweep(more, again.fn(), std::cerr);
  EXPECT_EQ(rep2.skipped, 24);
  EXPECT_EQ(rep2.executed, 8);
  for (const auto& k : again.ran) EXPECT_GE(k.seed, 7u);
  EXPECT_EQ(keys_in(t.path / "runs.jsonl"), all_keys(more));
  const auto m2 = nlohmann::json::parse(slurp(t.path / "sweep.json"));
  EXPECT_EQ(m2["seeds"], "1-8");
  EXPECT_EQ(m2["invocations"].size(), 2u);
}

TEST(SweepRun, TruncatedLastLineIsIgnoredAndRepaired) {
  TempDir t;
  auto o = options(t.path, "1-2");
  const auto plan = plan_runs(o);
  const fs::path jsonl = t.path / "runs.jsonl";
  {
    std::ofstream f(jsonl);
    f << to_json(fake_result(plan[0])).dump() << "\n" << to_json(fake_result(plan[1])).dump()
      << "\n" << to_json(fake_result(plan[2])).dump().substr(0, 40);  // killed mid-write
  }
  EXPECT_EQ(read_runs(jsonl).size(), 2u);
  Counting c;
  const auto rep = run_sweep(o, c.fn(), std::cerr);
  EXPECT_EQ(rep.skipped, 2);
  EXPECT_EQ(rep.executed, 6);
  EXPECT_EQ(c.ran.count(plan[2].key()), 1u);
  EXPECT_EQ(keys_in(jsonl), all_keys(o));  // every line parses: the partial line is gone

  // A bad line that is not the last one is an error with its line number.
  {
    std::ofstream f(jsonl);
    f << "{garbage\n" << to_json(fake_result(plan[0])).dump() << "\n";
  }
  try {
    (void)read_runs(jsonl);
    FAIL();
  } catch (const raekit::InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.file(), jsonl.string());
  }
  // So is a bad last line that has its newline (a writer appends the newline last: the line is
  // complete, and damaged), and a number no integer field can take (found by fuzz/fuzz_results).
  nlohmann::json huge = to_json(fake_result(plan[1]));
  huge["retries"] = 7.77778e+110;
  for (const std::string& second : {std::string("{garbage"), huge.dump()}) {
    {
      std::ofstream f(jsonl);
      f << to_json(fake_result(plan[0])).dump() << "\n" << second << "\n";
    }
    try {
      (void)read_runs(jsonl);
      ADD_FAILURE() << "read: " << second;
    } catch (const raekit::InputError& e) {
      EXPECT_EQ(e.line(), 2);
    }
  }
}

TEST(SweepRun, ResumeAfterKillRunsExactlyTheMissingRuns) {
  TempDir t;
  auto o = options(t.path, "1-5");
  o.jobs = 2;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the sweep to kill: SIGKILL itself when the 8th run starts
    std::atomic<int> started{0};
    RunFn dying = [&](const RunSpec& s) {
      if (++started == 8) raise(SIGKILL);
      usleep(2000);
      return fake_result(s);
    };
    try {
      (void)run_sweep(o, dying, std::cerr);
    } catch (...) {
    }
    _exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
  const auto before = keys_in(t.path / "runs.jsonl");
  EXPECT_GE(before.size(), 6u);  // the 7 started before the kill, minus at most 1 in flight
  EXPECT_LE(before.size(), 7u);

  Counting c;
  const auto rep = run_sweep(o, c.fn(), std::cerr);
  EXPECT_EQ(rep.skipped, int(before.size()));
  std::set<RunKey> missing;
  for (const auto& k : all_keys(o))
    if (!before.count(k)) missing.insert(k);
  EXPECT_EQ(std::set<RunKey>(c.ran.begin(), c.ran.end()), missing);
  EXPECT_EQ(c.ran.size(), missing.size());  // each once
  EXPECT_EQ(keys_in(t.path / "runs.jsonl"), all_keys(o));
}

TEST(SweepRun, RunErrorsAreNotRecordedAndRetriedOnResume) {
  TempDir t;
  auto o = options(t.path, "1-4");
  o.jobs = 2;
  FakeRunnerOptions fo;
  fo.fail_seeds = {3};
  const auto rep = run_sweep(o, fake_runner(fo), std::cerr);
  EXPECT_EQ(rep.errors, 4);  // 2 orders x 2 engines
  EXPECT_EQ(rep.executed, 12);
  ASSERT_EQ(rep.error_messages.size(), 4u);
  EXPECT_NE(rep.error_messages[0].find("fake failure of seed 3"), std::string::npos);
  for (const auto& k : keys_in(t.path / "runs.jsonl")) EXPECT_NE(k.seed, 3u);
  EXPECT_EQ(nlohmann::json::parse(slurp(t.path / "summary.json"))["runs"], 12);
  Counting c;
  EXPECT_EQ(run_sweep(o, c.fn(), std::cerr).executed, 4);
  for (const auto& k : c.ran) EXPECT_EQ(k.seed, 3u);
}

TEST(SweepRun, InputErrorFromARunAbortsTheSweep) {
  TempDir t;
  auto o = options(t.path, "1-20");
  RunFn bad = [](const RunSpec& s) -> RunResult {
    if (s.seed == 2) throw raekit::InputError(s.order, 0, "bad order");
    return fake_result(s);
  };
  EXPECT_THROW((void)run_sweep(o, bad, std::cerr), raekit::InputError);
  EXPECT_LT(keys_in(t.path / "runs.jsonl").size(), 80u);
}

TEST(SweepRun, ADirectoryTakesOneSweepAtATime) {
  TempDir t;
  auto o = options(t.path, "1");
  std::atomic<int> refused{0};
  RunFn nested = [&](const RunSpec& s) {
    try {
      Counting c;
      (void)run_sweep(o, c.fn(), std::cerr);
    } catch (const raekit::InputError& e) {
      if (std::string(e.what()).find("another sweep is using this directory") != std::string::npos)
        ++refused;
    }
    return fake_result(s);
  };
  (void)run_sweep(o, nested, std::cerr);
  EXPECT_EQ(refused.load(), 4);
}

TEST(SweepMerge, ShardsMergedEqualTheWholeSweep) {
  TempDir t;
  auto whole = options(t.path / "whole", "1-9");
  whole.jobs = 2;
  (void)run_sweep(whole, fake_runner(), std::cerr);
  std::vector<fs::path> shards;
  for (int i = 0; i < 4; ++i) {
    auto o = options(t.path / ("shard" + std::to_string(i)), "1-9");
    o.shard = {i, 4};
    (void)run_sweep(o, fake_runner(), std::cerr);
    shards.push_back(o.out);
  }
  EXPECT_EQ(merge_sweeps(shards, t.path / "merged"), 36);
  EXPECT_EQ(slurp(t.path / "merged" / "summary.json"), slurp(t.path / "whole" / "summary.json"));
  EXPECT_EQ(slurp(t.path / "merged" / "summary.csv"), slurp(t.path / "whole" / "summary.csv"));
  EXPECT_EQ(keys_in(t.path / "merged" / "runs.jsonl"), all_keys(whole));
  const auto m = nlohmann::json::parse(slurp(t.path / "merged" / "sweep.json"));
  EXPECT_EQ(m["invocations"].size(), 4u);
  EXPECT_EQ(m["seeds"], "1-9");
  // Overlapping inputs (identical duplicates) are fine; a missing shard just gives fewer runs.
  EXPECT_EQ(merge_sweeps({shards[0], shards[0], t.path / "whole"}, t.path / "m2"), 36);
  EXPECT_EQ(merge_sweeps({shards[1]}, t.path / "m3"), 9);
  EXPECT_THROW((void)merge_sweeps({t.path / "nope"}, t.path / "m4"), raekit::InputError);
}

TEST(SweepMerge, ConflictingDuplicatesAreAnError) {
  TempDir t;
  auto o = options(t.path / "a", "1-2");
  (void)run_sweep(o, fake_runner(), std::cerr);
  fs::create_directories(t.path / "b");
  RunResult r = fake_result(plan_runs(o)[0]);
  r.wall_time += 5.0;  // wall-clock differences are not conflicts
  raekit::append_line_durable(t.path / "b" / "runs.jsonl", to_json(r).dump());
  EXPECT_EQ(merge_sweeps({o.out, t.path / "b"}, t.path / "m"), 8);
  r.score += 1;
  fs::create_directories(t.path / "c");
  raekit::append_line_durable(t.path / "c" / "runs.jsonl", to_json(r).dump());
  try {
    (void)merge_sweeps({o.out, t.path / "c"}, t.path / "m2");
    FAIL();
  } catch (const raekit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("conflicting results for a.yaml rae 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepRun, ProgressGoesToTheGivenStream) {
  TempDir t;
  auto o = options(t.path, "1-2");
  o.quiet = false;
  std::ostringstream os;
  (void)run_sweep(o, fake_runner(), os);
  const auto lines = lines_of(os.str());
  ASSERT_GE(lines.size(), 2u) << os.str();
  EXPECT_EQ(lines.front(), "sweep: 0/8 runs (0%), 0 unsuccessful, 0 errors, elapsed 0s, ETA ?");
  EXPECT_EQ(lines.back().rfind("sweep: 8/8 runs (100%), ", 0), 0u) << os.str();
  EXPECT_EQ(os.str().find('\r'), std::string::npos);
  // Quiet: nothing.
  std::ostringstream silent;
  o.quiet = true;
  o.seeds = parse_seeds("3");
  (void)run_sweep(o, fake_runner(), silent);
  EXPECT_EQ(silent.str(), "");
}

// fuzz/fuzz_results: `raekit check` read the schema and counts with a float-to-int cast.
TEST(SweepSummary, AFloatNoIntegerFieldCanTakeIsAnInputError) {
  for (const char* text : {R"({"schema": 1e300, "groups": []})",
                           R"([{"order": "a", "engine": "rae", "runs": -4e19}])"}) {
    try {
      (void)parse_summary(text, "s.json");
      ADD_FAILURE() << "read: " << text;
    } catch (const raekit::InputError& e) {
      EXPECT_EQ(e.file(), "s.json");
      EXPECT_NE(std::string(e.what()).find("is not an integer in"), std::string::npos) << e.what();
    }
  }
}

// fuzz/fuzz_results (a 1 h run, found at 390 s, when every float beyond 2^31 was refused): a run
// with a cost of 1.5e17 (written as an integer) is readable, so its summary (the mean, a float)
// must read back too; and long counts beyond int's range.
TEST(SweepSummary, LargeValuesReadBackFromTheSummary) {
  RunResult r;
  r.order = "o.yaml";
  r.engine = "rae-plan";
  r.rollouts = 30271363608226544L;
  r.decisions = 1L << 40;
  r.sim_time = 3.0e16;
  nlohmann::json line = to_json(r);
  line["cost"] = 151356818041132908ULL;
  const RunsText runs = parse_runs(line.dump() + "\n", "runs.jsonl");
  ASSERT_EQ(runs.runs.size(), 1u);
  EXPECT_EQ(runs.runs[0].rollouts, 30271363608226544L);
  const auto groups = summarize_runs(runs.runs);
  const auto back = parse_summary(summary_json(groups).dump(2), "summary.json");
  EXPECT_EQ(summary_json(back), summary_json(groups));
}
