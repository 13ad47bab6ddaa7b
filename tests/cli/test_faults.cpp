// Faults during a sweep (issue 23), through the binary with the fake runner (RAEKIT_FAKE_RUNNER=1:
// the sweep machinery is real, the runs are deterministic stand-ins): SIGKILLs at random points
// then resumes, a full disk, --max-wall, a truncated summary given to `raekit check`; and a
// one-node Slurm cluster on localhost running scripts/slurm_sweep.sh (CliSlurmSlow).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cli/shell.hpp"

namespace fs = std::filesystem;

namespace {

using raekit::test::kBin;
using raekit::test::Outcome;
using raekit::test::q;
using raekit::test::run;
using raekit::test::slurp;
const std::string kScripts = std::string(RAEKIT_SOURCE_DIR) + "/scripts";
const std::string kSweep = " sweep --orders a.yaml b.yaml --seeds 1-25 --jobs 2 --quiet";

using Key = std::tuple<std::string, std::string, std::uint64_t>;

/// A runs.jsonl checked line by line: every line a whole record that parses, the file ending
/// in a newline; returns the keys, counting duplicates.
std::multiset<Key> checked_keys(const fs::path& p, std::string* problem) {
  std::multiset<Key> out;
  const std::string text = slurp(p);
  if (!text.empty() && text.back() != '\n') *problem = "does not end in a newline";
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    try {
      const auto j = nlohmann::json::parse(line);
      out.insert(Key{j.at("order").get<std::string>(), j.at("engine").get<std::string>(),
                     j.at("seed").get<std::uint64_t>()});
    } catch (const std::exception& e) {
      *problem = "line " + std::to_string(n) + ": " + e.what();
    }
  }
  return out;
}

std::set<Key> all_keys(int seeds) {
  std::set<Key> out;
  for (const char* o : {"a.yaml", "b.yaml"})
    for (const char* e : {"rae", "rae-plan"})
      for (int s = 1; s <= seeds; ++s) out.insert({o, e, std::uint64_t(s)});
  return out;
}

/// Leftovers of write_file_atomic (".NAME.tmpXXXXXXXX") in a directory.
std::vector<std::string> temp_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp") != std::string::npos)
      out.push_back(e.path().filename().string());
  return out;
}

struct Sandbox {
  fs::path dir;
  Sandbox() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("raekit-faults-" + std::to_string(rd()));
    fs::create_directories(dir);
    std::ofstream(dir / "a.yaml") << "# stand-in\n";
    std::ofstream(dir / "b.yaml") << "# stand-in\n";
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  [[nodiscard]] Outcome raekit(const std::string& args, const std::string& env = "") const {
    return run("cd " + q(dir.string()) + " && RAEKIT_FAKE_RUNNER=1 " + env + " " + q(kBin) +
               " " + args + " 2>&1");
  }
};

/// Start `raekit ARGS` (fake runner, in `dir`) as a child; kill it with SIGKILL after `after`.
/// Returns true when it had already finished (exit 0) before the kill.
bool run_and_kill(const fs::path& dir, const std::string& args, std::chrono::milliseconds after,
                  const std::string& env) {
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    const std::string sh = "cd " + q(dir.string()) + " && RAEKIT_FAKE_RUNNER=1 " + env +
                           " exec " + q(kBin) + args + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", sh.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + after;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

TEST(CliFaults, CheckOnATruncatedSummarySaysSoWithItsLine) {
  Sandbox sb;
  ASSERT_EQ(sb.raekit(kSweep + " --out whole").rc, 0);
  const std::string full = slurp(sb.dir / "whole" / "summary.json");
  ASSERT_GT(full.size(), 2000u);
  // Cut at 60%: the JSON ends inside a group.
  const std::string cut = full.substr(0, full.size() * 6 / 10);
  std::ofstream(sb.dir / "cut.json") << cut;
  const int lines = 1 + static_cast<int>(std::count(cut.begin(), cut.end(), '\n'));
  for (const std::string& args : {std::string("check --baseline whole cut.json"),
                                  std::string("check --baseline cut.json whole")}) {
    const Outcome o = sb.raekit(args);
    EXPECT_EQ(o.rc, 2) << o.output;
    EXPECT_EQ(o.output.rfind("cut.json:" + std::to_string(lines) +
                                 ": truncated sweep summary: the JSON ends after " +
                                 std::to_string(cut.size()) + " bytes",
                             0),
              0u)
        << o.output;
  }
  // Not truncated but broken (a stray character inside): a located syntax error, also exit 2.
  std::string broken = full;
  broken[full.find("\"groups\"")] = '#';
  std::ofstream(sb.dir / "broken.json") << broken;
  const Outcome o = sb.raekit("check --baseline whole broken.json");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_EQ(o.output.rfind("broken.json:2: not a sweep summary: ", 0), 0u) << o.output;
}

TEST(CliFaults, MaxWallStopsARunAndRecordsIt) {
  Sandbox sb;
  // Fake runs of 0.3 s under a 0.1 s cap: each stops at the cap and is recorded as stopped.
  const Outcome o = sb.raekit("sweep --orders a.yaml --engines rae --seeds 1-3 --max-wall 0.1 "
                              "--out capped --quiet",
                              "RAEKIT_FAKE_DELAY=0.3");
  ASSERT_EQ(o.rc, 0) << o.output;
  std::istringstream in(slurp(sb.dir / "capped" / "runs.jsonl"));
  int n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("stopped"), "max_wall");
    EXPECT_EQ(j.at("success"), false);
  }
  EXPECT_EQ(n, 3);
  const auto sweep = nlohmann::json::parse(slurp(sb.dir / "capped" / "sweep.json"));
  EXPECT_NE(sweep.dump().find("--max-wall=0.1"), std::string::npos) << sweep.dump();
  // Under the cap nothing is stopped; a bad value is bad input.
  ASSERT_EQ(sb.raekit("sweep --orders a.yaml --engines rae --seeds 1 --max-wall 5 --out free "
                      "--quiet")
                .rc,
            0);
  EXPECT_EQ(nlohmann::json::parse(slurp(sb.dir / "free" / "runs.jsonl")).at("stopped"), "");
  EXPECT_EQ(sb.raekit("sweep --orders a.yaml --seeds 1 --max-wall -1 --out bad --quiet").rc, 2);
  EXPECT_EQ(sb.raekit("run a.yaml --max-wall -1").rc, 2);
}

/// A full disk: a small tmpfs (root can mount one; otherwise RLIMIT_FSIZE, the file-size limit
/// of the process, which fails writes the same way, EFBIG instead of ENOSPC).
TEST(CliFaults, AFullDiskStopsTheSweepWithAClearErrorAndNothingHalfWritten) {
  Sandbox sb;
  ASSERT_EQ(sb.raekit(kSweep + " --out whole").rc, 0);
  const fs::path disk = sb.dir / "disk";
  fs::create_directories(disk);
  const bool tmpfs = ::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=64k") == 0;
  struct Unmount {
    fs::path p;
    bool on;
    ~Unmount() {
      if (on) ::umount2(p.c_str(), MNT_DETACH);
    }
  } unmount{disk, tmpfs};
  std::string env, limit;
  if (tmpfs) {
    // Leave about 20 kB: sweep.json and some 15 of the 100 run records fit.
    std::ofstream(disk / "filler") << std::string(44 * 1024, 'x');
  } else {
    limit = "trap '' XFSZ; ulimit -f 20; ";  // 20 kB per file; SIGXFSZ ignored: EFBIG
  }
  RecordProperty("full_disk", tmpfs ? "tmpfs 64k" : "RLIMIT_FSIZE 20k");
  const Outcome full = run("cd " + q(sb.dir.string()) + " && " + limit + "RAEKIT_FAKE_RUNNER=1 " +
                           q(kBin) + kSweep + " --out disk/s 2>&1");
  EXPECT_EQ(full.rc, 1) << full.output;
  EXPECT_NE(full.output.find(tmpfs ? "No space left on device" : "File too large"),
            std::string::npos)
      << full.output;
  EXPECT_NE(full.output.find("the sweep stopped (rerun the same command to resume)"),
            std::string::npos)
      << full.output;
  std::string problem;
  const auto keys = checked_keys(disk / "s" / "runs.jsonl", &problem);
  EXPECT_EQ(problem, "");
  EXPECT_GT(keys.size(), 0u);
  EXPECT_LT(keys.size(), 100u);
  EXPECT_EQ(std::set<Key>(keys.begin(), keys.end()).size(), keys.size());
  EXPECT_FALSE(fs::exists(disk / "s" / "summary.json"));
  EXPECT_EQ(temp_files(disk / "s"), std::vector<std::string>{});

  // A merge into the full disk: an error, and no half-written runs.jsonl or summary.
  const Outcome merge = run("cd " + q(sb.dir.string()) + " && " + limit + q(kBin) +
                            " sweep --merge whole --out disk/m 2>&1");
  EXPECT_EQ(merge.rc, 1) << merge.output;
  EXPECT_FALSE(fs::exists(disk / "m" / "runs.jsonl"));
  EXPECT_EQ(temp_files(disk / "m"), std::vector<std::string>{});

  // Room again: the same command resumes and the summary is the uninterrupted sweep's.
  fs::remove(disk / "filler");
  fs::remove_all(disk / "m");
  if (tmpfs) {
    ASSERT_EQ(::mount("tmpfs", disk.c_str(), "tmpfs", MS_REMOUNT, "size=1m"), 0);
  }
  const Outcome again = sb.raekit(kSweep + " --out disk/s");
  ASSERT_EQ(again.rc, 0) << again.output;
  EXPECT_EQ(slurp(disk / "s" / "summary.json"), slurp(sb.dir / "whole" / "summary.json"));
}

TEST(CliFaultsSlow, RandomSigkillsThenResumeLoseAndDuplicateNothing) {
  Sandbox sb;
  ASSERT_EQ(sb.raekit(kSweep + " --out whole").rc, 0);
  const std::string whole = slurp(sb.dir / "whole" / "summary.json");
  std::mt19937 rng(23);  // the kill schedule is fixed; where each kill lands is up to timing
  std::uniform_int_distribution<int> ms(20, 400);
  int kills = 0;
  bool finished = false;
  for (int i = 0; i < 40 && !finished; ++i) {
    finished = run_and_kill(sb.dir, kSweep + " --out s", std::chrono::milliseconds(ms(rng)),
                            "RAEKIT_FAKE_DELAY=0.03");
    kills += !finished;
    std::string problem;
    const auto keys = checked_keys(sb.dir / "s" / "runs.jsonl", &problem);
    ASSERT_EQ(problem, "") << "after kill " << kills;
    ASSERT_EQ(std::set<Key>(keys.begin(), keys.end()).size(), keys.size()) << "a duplicate";
    if (fs::exists(sb.dir / "s" / "summary.json")) {  // a summary, if any, is whole
      EXPECT_TRUE(nlohmann::json::accept(slurp(sb.dir / "s" / "summary.json")));
    }
  }
  EXPECT_GE(kills, 5);
  const Outcome last = sb.raekit(kSweep + " --out s");
  ASSERT_EQ(last.rc, 0) << last.output;
  std::string problem;
  const auto keys = checked_keys(sb.dir / "s" / "runs.jsonl", &problem);
  EXPECT_EQ(problem, "");
  EXPECT_EQ(keys.size(), 100u);
  EXPECT_EQ(std::set<Key>(keys.begin(), keys.end()), all_keys(25));
  EXPECT_EQ(slurp(sb.dir / "s" / "summary.json"), whole);
  EXPECT_EQ(temp_files(sb.dir / "s"), std::vector<std::string>{});
}

TEST(CliSlurmSlow, ArrayOfTwoShardsAndTheMergeJobEqualTheLocalSweep) {
  Sandbox sb;
  ASSERT_EQ(sb.raekit(" sweep --orders a.yaml b.yaml --seeds 1-6 --jobs 2 --quiet --out whole").rc,
            0);
  // As scripts/slurm_sweep.sh's header says: the array, then the merge after it (afterany).
  // The jobs inherit this environment (sbatch's default --export=ALL): RAEKIT, the fake runner.
  std::ofstream(sb.dir / "job.sh")
      << "set -e\n"
         "jid=$(sbatch --parsable --array=0-1 -o slurm-%A_%a.out " << kScripts
      << "/slurm_sweep.sh --orders a.yaml b.yaml --seeds 1-6 --quiet --out slurm)\n"
         "mid=$(sbatch --parsable --dependency=afterany:$jid -o merge.out --wrap \"$RAEKIT "
         "sweep --merge slurm/shards/0 slurm/shards/1 --out slurm\")\n"
         "for i in $(seq 1 240); do\n"
         "  squeue -h -j $jid,$mid 2>/dev/null | grep -q . || break\n"
         "  sleep 0.5\n"
         "done\n"
         "squeue -h -j $jid,$mid\n"
         "cat slurm-*.out merge.out\n";
  const Outcome o = run("cd " + q(sb.dir.string()) + " && RAEKIT_FAKE_RUNNER=1 RAEKIT=" + q(kBin) +
                        " " + q(std::string(RAEKIT_SOURCE_DIR) + "/tests/cli/local_slurm.sh") +
                        " " + q((sb.dir / "cluster").string()) + " bash job.sh 2>&1");
  if (o.rc == 77) GTEST_SKIP() << o.output;
  ASSERT_EQ(o.rc, 0) << o.output;
  EXPECT_NE(o.output.find("sweep: merged 24 run(s) from 2 directories into slurm"),
            std::string::npos)
      << o.output;
  const std::string whole = slurp(sb.dir / "whole" / "summary.json");
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(slurp(sb.dir / "slurm" / "summary.json"), whole);
  for (int i = 0; i < 2; ++i)
    EXPECT_TRUE(fs::exists(sb.dir / "slurm" / "shards" / std::to_string(i) / "runs.jsonl"));
}

TEST(CliFaultsSlow, ARealRunStopsAtMaxWallAndSaysSo) {
  Sandbox sb;
  const std::string order = std::string(RAEKIT_SOURCE_DIR) + "/orders/default.yaml";
  const Outcome o = run("cd " + q(sb.dir.string()) + " && " + q(kBin) + " run " + q(order) +
                        " --max-wall 2 --quiet --out r.json 2>&1");
  ASSERT_EQ(o.rc, 0) << o.output;
  const auto j = nlohmann::json::parse(slurp(sb.dir / "r.json"));
  EXPECT_EQ(j.at("stopped"), "max_wall");
  EXPECT_EQ(j.at("success"), false);
  EXPECT_GE(j.at("wall_time").get<double>(), 2.0);
  // Stopped long before the order could be done (a whole run takes minutes of sim time).
  EXPECT_LT(j.at("sim_time").get<double>(), 60.0);
  EXPECT_NE(j.at("warnings").dump().find("--max-wall 2 s of wall-clock time"), std::string::npos)
      << j.at("warnings").dump();
  EXPECT_GT(j.at("peak_rss_mb").get<double>(), 0.0);  // bounded resources: recorded per run
}

// Found by fuzz/fuzz_results (tests/data/results/bad/): a summary with a number beyond double's
// range. nlohmann reports it as out_of_range, not parse_error; `check` must still say where,
// exit 2 (it was an uncaught exception, exit 1, once the readers took text).
TEST(CliFaults, CheckOnASummaryWithAnOverflowingNumberNamesItsLine) {
  Sandbox sb;
  ASSERT_EQ(sb.raekit(kSweep + " --out whole").rc, 0);
  const std::string bad =
      std::string(RAEKIT_SOURCE_DIR) + "/tests/data/results/bad/summary_number_overflow.json";
  const Outcome o = sb.raekit("check --baseline whole " + q(bad));
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_EQ(o.output.rfind(bad + ":11: not a sweep summary: [json.exception.out_of_range.406] "
                                 "number overflow parsing '104.0E901178432416'",
                           0),
            0u)
      << o.output;
}
