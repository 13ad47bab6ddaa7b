// `raekit sweep` / `raekit check` through the binary, with the fake runner (RAEKIT_FAKE_RUNNER=1)
// so no simulation is needed: progress lines, resume, run errors, a SIGKILLed sweep resumed,
// shards via scripts/sweep_parallel (GNU parallel) and scripts/slurm_sweep.sh, plot_sweep.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cli/shell.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/result.hpp"
#include "raekit/metrics/sweep_runner.hpp"
#include "run_process.hpp"

namespace fs = std::filesystem;

namespace {

using raekit::test::kBin;
using raekit::test::Outcome;
using raekit::test::q;
using raekit::test::run;
const std::string kScripts = std::string(RAEKIT_SOURCE_DIR) + "/scripts";

using raekit::test::slurp;

using Key = std::tuple<std::string, std::string, std::uint64_t>;

/// Keys of the complete lines of a runs.jsonl (or of a fake-runner log: "order engine seed").
std::multiset<Key> keys_of_jsonl(const fs::path& p) {
  std::multiset<Key> out;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    if (in.eof()) break;  // no newline: a partial line
    const auto j = nlohmann::json::parse(line);
    out.insert(Key{j.at("order").get<std::string>(), j.at("engine").get<std::string>(),
                   j.at("seed").get<std::uint64_t>()});
  }
  return out;
}

std::multiset<Key> keys_of_log(const fs::path& p) {
  std::multiset<Key> out;
  std::istringstream in(slurp(p));
  std::string o, e;
  std::uint64_t s;
  while (in >> o >> e >> s) out.insert({o, e, s});
  return out;
}

std::set<Key> all_keys(int seeds) {
  std::set<Key> out;
  for (const char* o : {"a.yaml", "b.yaml"})
    for (const char* e : {"rae", "rae-plan"})
      for (int s = 1; s <= seeds; ++s) out.insert({o, e, std::uint64_t(s)});
  return out;
}

/// A temp directory with two (empty) order files; the sweep commands run inside it.
struct Sandbox {
  fs::path dir;
  Sandbox() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("raekit-sweep-cli-" + std::to_string(rd()));
    fs::create_directories(dir);
    std::ofstream(dir / "a.yaml") << "# stand-in\n";
    std::ofstream(dir / "b.yaml") << "# stand-in\n";
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  /// `cd DIR && RAEKIT_FAKE_RUNNER=1 CMDLINE 2>&1`
  [[nodiscard]] Outcome shell(const std::string& cmdline) const {
    return run("cd " + q(dir.string()) + " && RAEKIT_FAKE_RUNNER=1 " + cmdline + " 2>&1");
  }
  /// `cd DIR && ENV raekit ARGS 2>&1`
  [[nodiscard]] Outcome raekit(const std::string& args, const std::string& env = "") const {
    return run("cd " + q(dir.string()) + " && RAEKIT_FAKE_RUNNER=1 " + env + " " + q(kBin) +
               " " + args + " 2>&1");
  }
};

}  // namespace

TEST(CliSweep, ProgressResumeAndCheck) {
  Sandbox sb;
  const std::string cmd = "sweep --orders a.yaml b.yaml --seeds 1-4 --jobs 2 --out out";
  const Outcome first = sb.raekit(cmd);
  ASSERT_EQ(first.rc, 0) << first.output;
  // Not a terminal: plain lines, no '\r'.
  EXPECT_EQ(first.output.rfind("sweep: 0/16 runs (0%), 0 unsuccessful, 0 errors, elapsed 0s, "
                               "ETA ?\n",
                               0),
            0u)
      << first.output;
  EXPECT_NE(first.output.find("sweep: 16/16 runs (100%), "), std::string::npos) << first.output;
  EXPECT_EQ(first.output.find('\r'), std::string::npos);
  EXPECT_NE(first.output.find("sweep: out: 16 run(s) recorded (16 run now, 0 already done, "),
            std::string::npos)
      << first.output;
  for (const char* f : {"runs.jsonl", "summary.json", "summary.csv", "summary.md", "sweep.json"})
    EXPECT_TRUE(fs::exists(sb.dir / "out" / f)) << f;
  EXPECT_EQ(keys_of_jsonl(sb.dir / "out" / "runs.jsonl").size(), 16u);

  const Outcome again = sb.raekit(cmd);
  EXPECT_EQ(again.rc, 0);
  EXPECT_NE(again.output.find("16 run(s) recorded (0 run now, 16 already done"), std::string::npos)
      << again.output;
  EXPECT_EQ(sb.raekit("sweep --orders a.yaml --engines rae --seeds 1-4,9 --out out -q").rc, 0);
  EXPECT_EQ(keys_of_jsonl(sb.dir / "out" / "runs.jsonl").size(), 17u);

  // check: equal passes; a worse success rate and a missing group fail with a table.
  const Outcome same = sb.raekit("check --baseline out/summary.json out/summary.json");
  EXPECT_EQ(same.rc, 0) << same.output;
  EXPECT_EQ(same.output, "check: ok: 4 group(s) compared, nothing got worse\n");
  auto worse = nlohmann::json::parse(slurp(sb.dir / "out" / "summary.json"));
  worse["groups"][0]["successes"] = 0;
  worse["groups"][0]["success_rate"] = 0.0;
  worse["groups"].erase(3);
  std::ofstream(sb.dir / "worse.json") << worse.dump(2);
  const Outcome bad = sb.raekit("check --baseline out worse.json");
  EXPECT_EQ(bad.rc, 1) << bad.output;
  EXPECT_EQ(bad.output.rfind("check: FAILED: 2 regression(s) (3 group(s) compared)\n", 0), 0u)
      << bad.output;
  EXPECT_NE(bad.output.find("WORSE  a.yaml  rae "), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("success rate"), std::string::npos);
  EXPECT_NE(bad.output.find("no runs of this order and engine in NEW"), std::string::npos);
  // The other way round: the missing group is new (info), the better rate passes.
  const Outcome info = sb.raekit("check --baseline worse.json out/summary.json");
  EXPECT_EQ(info.rc, 0) << info.output;
  EXPECT_NE(info.output.find("new group (not in the baseline)"), std::string::npos);

  const Outcome missing = sb.raekit("check --baseline nope.json out/summary.json");
  EXPECT_EQ(missing.rc, 2);
  EXPECT_EQ(missing.output, "nope.json: cannot read the summary (no such file?)\n");
  std::ofstream(sb.dir / "garbage.json") << "{not json";
  const Outcome garbage = sb.raekit("check --baseline out garbage.json");
  EXPECT_EQ(garbage.rc, 2);
  EXPECT_EQ(garbage.output.rfind("garbage.json:1: not a sweep summary: ", 0), 0u)
      << garbage.output;
  EXPECT_EQ(sb.raekit("check --baseline out out --cost-tol -1").rc, 2);
}

TEST(CliSweep, BadInputExitsTwo) {
  Sandbox sb;
  const auto expect2 = [&](const std::string& args, const std::string& says) {
    const Outcome r = sb.raekit(args);
    EXPECT_EQ(r.rc, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << ": " << r.output;
  };
  expect2("sweep --orders a.yaml --seeds 1-3 --shard 3/3 --out o",
          "--shard: shard index 3 not in 0..2 (0-based)");
  expect2("sweep --orders a.yaml --seeds 1-3 --shard 1 --out o", "--shard: '1' is not i/N");
  expect2("sweep --orders a.yaml --seeds 3-1 --out o", "--seeds: reversed seed range '3-1'");
  expect2("sweep --orders a.yaml --out o", "--seeds is required");
  expect2("sweep --seeds 1 --out o", "--orders is required");
  expect2("sweep --orders a.yaml --seeds 1 --jobs 0 --out o", "--jobs: 0 not in 1..1024");
  expect2("sweep --orders nope.yaml --seeds 1 --out o", "nope.yaml: cannot open");
  expect2("sweep --orders a.yaml --engines rae,,x --seeds 1 --out o", "--engines: empty name");
  expect2("sweep --merge nowhere --out o", "nowhere: no runs.jsonl (not a sweep directory)");
  expect2("sweep --merge nowhere --seeds 1 --out o", "--merge takes only --out");
  EXPECT_FALSE(fs::exists(sb.dir / "o" / "runs.jsonl"));
}

TEST(CliSweep, RunErrorsExitOneAndAreRetried) {
  Sandbox sb;
  const std::string cmd = "sweep --orders a.yaml --engines rae --seeds 1-3 --out out";
  const Outcome r = sb.raekit(cmd, "RAEKIT_FAKE_FAIL=2");
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("sweep: run error: a.yaml rae 2: fake failure of seed 2"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("rerun the same command to retry"), std::string::npos);
  const Outcome again = sb.raekit(cmd + " --run-arg=--threads=1");
  EXPECT_EQ(again.rc, 0) << again.output;
  EXPECT_NE(again.output.find("3 run(s) recorded (1 run now, 2 already done"), std::string::npos)
      << again.output;
}

TEST(CliSweepSlow, KilledSweepResumesExactlyTheMissingRuns) {
  Sandbox sb;
  const fs::path jsonl = sb.dir / "out" / "runs.jsonl";
  const std::string args =
      " sweep --orders a.yaml b.yaml --seeds 1-30 --jobs 2 --out out --quiet";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string sh = "cd " + q(sb.dir.string()) +
                           " && RAEKIT_FAKE_RUNNER=1 RAEKIT_FAKE_DELAY=0.1 RAEKIT_FAKE_LOG=log1"
                           " exec " + q(kBin) + args;
    execl("/bin/sh", "sh", "-c", sh.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  struct Reaper {  // never leave the sweep running when an assertion ends the test early
    pid_t pid;
    bool reaped = false;
    ~Reaper() {
      if (!reaped) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
      }
    }
  } reaper{pid};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (keys_of_jsonl(jsonl).size() < 20 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  reaper.reaped = true;
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before the kill";
  const auto recorded = keys_of_jsonl(jsonl);
  ASSERT_GE(recorded.size(), 20u);
  ASSERT_LT(recorded.size(), 120u);
  // As if a write had been cut short, too: a partial last line is ignored.
  std::ofstream(jsonl, std::ios::app) << "{\"schema\": 1, \"order\": \"a.y";

  const Outcome resume = run("cd " + q(sb.dir.string()) +
                         " && RAEKIT_FAKE_RUNNER=1 RAEKIT_FAKE_LOG=log2 " + q(kBin) + args +
                         " 2>&1");
  ASSERT_EQ(resume.rc, 0) << resume.output;
  std::multiset<Key> missing;
  for (const auto& k : all_keys(30))
    if (!recorded.count(k)) missing.insert(k);
  EXPECT_EQ(keys_of_log(sb.dir / "log2"), missing);  // exactly the missing runs, each once
  const auto final_keys = keys_of_jsonl(jsonl);
  EXPECT_EQ(final_keys.size(), 120u);
  EXPECT_EQ(std::set<Key>(final_keys.begin(), final_keys.end()), all_keys(30));
  // The killed sweep started at most the recorded runs plus the 2 in flight.
  EXPECT_LE(keys_of_log(sb.dir / "log1").size(), recorded.size() + 2);
}

TEST(CliSweepSlow, ShardsWithGnuParallelAndSlurmEqualTheWholeSweep) {
  if (run("command -v parallel >/dev/null 2>&1").rc != 0) GTEST_SKIP() << "no GNU parallel";
  Sandbox sb;
  const std::string sweep = " --orders a.yaml b.yaml --seeds 1-10 --quiet";
  ASSERT_EQ(sb.raekit("sweep" + sweep + " --jobs 2 --out whole").rc, 0);

  const Outcome par = sb.shell("RAEKIT=" + q(kBin) + " " + q(kScripts + "/sweep_parallel") +
                                    " -n 3 -- " + sweep + " --out par");
  ASSERT_EQ(par.rc, 0) << par.output;
  EXPECT_NE(par.output.find("sweep: merged 40 run(s) from 3 directories into par"),
            std::string::npos)
      << par.output;
  const std::string whole = slurp(sb.dir / "whole" / "summary.json");
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(slurp(sb.dir / "par" / "summary.json"), whole);
  EXPECT_EQ(keys_of_jsonl(sb.dir / "par" / "runs.jsonl"),
            keys_of_jsonl(sb.dir / "whole" / "runs.jsonl"));
  for (int i = 0; i < 3; ++i) {
    const auto part = keys_of_jsonl(sb.dir / "par" / "shards" / std::to_string(i) / "runs.jsonl");
    EXPECT_GE(part.size(), 13u);
    EXPECT_LE(part.size(), 14u);
  }
  // Rerunning resumes: nothing new, same summary.
  ASSERT_EQ(sb.shell("RAEKIT=" + q(kBin) + " " + q(kScripts + "/sweep_parallel") +
                              " -n 3 -- " + sweep + " --out par")
                .rc,
            0);
  EXPECT_EQ(slurp(sb.dir / "par" / "summary.json"), whole);

  // The Slurm array script, its tasks run one after the other here.
  for (int i = 0; i < 2; ++i) {
    const Outcome task = sb.shell("RAEKIT=" + q(kBin) + " SHARDS=2 SLURM_ARRAY_TASK_ID=" +
                                       std::to_string(i) + " " +
                                       q(kScripts + "/slurm_sweep.sh") + sweep +
                                       " --out slurm");
    ASSERT_EQ(task.rc, 0) << task.output;
  }
  const Outcome merge = sb.raekit("sweep --merge slurm/shards/0 slurm/shards/1 --out slurm");
  ASSERT_EQ(merge.rc, 0) << merge.output;
  EXPECT_EQ(slurp(sb.dir / "slurm" / "summary.json"), whole);
  // Without an array task id the script refuses.
  EXPECT_EQ(run("env -u SLURM_ARRAY_TASK_ID " + q(kScripts + "/slurm_sweep.sh") +
                " --out x >/dev/null 2>&1")
                .rc,
            2);
}

TEST(CliSweepSlow, PlotSweepWritesPngs) {
  if (run("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1").rc != 0)
    GTEST_SKIP() << "no matplotlib for /usr/bin/python3";
  Sandbox sb;
  ASSERT_EQ(sb.raekit("sweep --orders a.yaml b.yaml --seeds 1-5 --out s --quiet").rc, 0);
  const Outcome plot =
      run("cd " + q(sb.dir.string()) + " && " + q(kScripts + "/plot_sweep") +
          " s/summary.json -o plots 2>&1");
  ASSERT_EQ(plot.rc, 0) << plot.output;
  for (const char* f : {"success_rate.png", "cost.png", "sim_time.png", "planning_time.png"}) {
    const std::string png = slurp(sb.dir / "plots" / f);
    ASSERT_GT(png.size(), 1000u) << f;
    EXPECT_EQ(png.substr(1, 3), "PNG") << f;
  }
  EXPECT_EQ(run(q(kScripts + "/plot_sweep") + " " + q((sb.dir / "nope.json").string()) +
                " -o " + q((sb.dir / "p2").string()) + " 2>/dev/null")
                .rc,
            2);
}

// The app's production runner (apps/run_process.cpp) over a stand-in executable: the command
// line it passes, the result it reads, exit 2 as bad input, other failures as run errors.
TEST(CliSweep, SubprocessRunnerRunsTheExecutableAndReadsItsResult) {
  using namespace raekit::metrics;
  Sandbox t;
  // A stand-in for `raekit`: `run ORDER --engine E --seed S --out PATH --quiet [ARGS]`.
  const fs::path exe = t.dir / "fake-raekit";
  {
    std::ofstream f(exe);
    f << "#!/bin/sh\n"
         "[ \"$1\" = run ] && [ \"$3\" = --engine ] && [ \"$5\" = --seed ] && [ \"$7\" = --out ] "
         "&& [ \"$9\" = --quiet ] || { echo bad args; exit 3; }\n"
         "case $6 in 3) echo 'order.yaml:4: bad thing' >&2; exit 2;; 4) echo boom; exit 1;; esac\n"
         "[ \"${10}\" = --threads=1 ] || { echo no run-arg; exit 3; }\n"
         "cp \"" << (t.dir / "result-") << "$6.json\" \"$8\"\n";
  }
  fs::permissions(exe, fs::perms::owner_all);
  const auto runner = raekit::app::subprocess_runner(exe, t.dir / "tmp");
  RunSpec s{"order.yaml", "rae", 1, {"--threads=1"}};
  RunResult want = fake_result(s);
  want.order = "elsewhere/order.yaml";  // the runner reports the order as the sweep named it
  write_result_atomic(t.dir / "result-1.json", want);
  const RunResult got = runner(s);
  EXPECT_EQ(got.order, "order.yaml");
  EXPECT_TRUE(same_outcome(got, fake_result(s)));
  EXPECT_TRUE(fs::is_empty(t.dir / "tmp"));  // temp files of a good run are removed

  s.seed = 3;
  try {
    (void)runner(s);
    FAIL();
  } catch (const raekit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exited 2 (bad input) | order.yaml:4: bad thing"),
              std::string::npos)
        << e.what();
  }
  s.seed = 4;
  try {
    (void)runner(s);
    FAIL();
  } catch (const raekit::InputError&) {
    FAIL() << "exit 1 is a run error, not bad input";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("exited 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("boom"), std::string::npos) << e.what();
  }
  s.seed = 5;  // exits 0 without writing a result
  EXPECT_THROW((void)runner(s), std::runtime_error);
  s.seed = 1;
  want.engine = "rae-plan";  // a result for another run
  write_result_atomic(t.dir / "result-1.json", want);
  EXPECT_THROW((void)runner(s), std::runtime_error);
}
