// `raekit run` exit codes for bad input (fast: they fail before any simulation), and the
// rae-plan options reaching the result (slow: one short run).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace {

/// Exit code and stderr of `raekit ARGS`.
struct Outcome {
  int code = -1;
  std::string err;
};

Outcome run_err(const std::string& args) {
  // One file per process and call: ctest runs these tests in parallel processes.
  static int calls = 0;
  const auto err = std::filesystem::temp_directory_path() /
                   ("raekit_cli_run." + std::to_string(::getpid()) + "." +
                    std::to_string(calls++) + ".err");
  const std::string cmd =
      std::string(RAEKIT_BINARY) + " " + args + " > /dev/null 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(err);
  o.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::filesystem::remove(err);
  return o;
}

/// Exit code of `raekit ARGS`.
int run(const std::string& args) { return run_err(args).code; }

const std::string kDefault = std::string(RAEKIT_SOURCE_DIR) + "/orders/default.yaml";

}  // namespace

TEST(RunCli, MissingOrderFileIsBadInput) {
  EXPECT_EQ(run("run /nonexistent/order.yaml --quiet"), 2);
}

TEST(RunCli, UnknownEngineIsBadInput) {
  EXPECT_EQ(run(std::string("run ") + RAEKIT_SOURCE_DIR "/orders/default.yaml --engine bogus"), 2);
}

TEST(RunCli, NegativeMaxTimeIsBadInput) {
  EXPECT_EQ(run(std::string("run ") + RAEKIT_SOURCE_DIR "/orders/default.yaml --max-time -1"), 2);
}

// Every bad rae-plan option is refused before the cell is built: exit 2, the option named, no
// result written. "-1" must not wrap around an unsigned option (it once meant "all candidates").
TEST(RunCli, BadPlanningOptionsAreBadInput) {
  const auto out = std::filesystem::temp_directory_path() / "raekit_cli_bad.json";
  for (const char* bad : {"--threads 0", "--samples 0", "--samples 1.5", "--breadth -1",
                          "--depth 0", "--horizon -1", "--horizon nan", "--budget inf",
                          "--max-rollouts x", "--max-rollouts -2", "--utility bogus",
                          "--seed -3"}) {
    std::filesystem::remove(out);
    const Outcome o =
        run_err("run " + kDefault + " --engine rae-plan --quiet --out " + out.string() + " " + bad);
    EXPECT_EQ(o.code, 2) << bad << ": " << o.err;
    const std::string name = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(o.err.find(name), std::string::npos) << bad << ": " << o.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
  }
}

// A timestep that does not divide the 10 ms control period, or an unknown physics preset, is
// refused before anything runs: exit 2, the option named.
TEST(RunCli, BadPhysicsOptionsAreBadInput) {
  for (const char* bad : {"--timestep 0.003", "--timestep 0", "--timestep 0.02", "--physics bogus"}) {
    const Outcome o = run_err("run " + kDefault + " --quiet " + bad);
    EXPECT_EQ(o.code, 2) << bad << ": " << o.err;
    const std::string name = std::string(bad).substr(2, std::string(bad).find(' ') - 2);
    EXPECT_NE(o.err.find(name), std::string::npos) << bad << ": " << o.err;
  }
  EXPECT_EQ(run("scene " + kDefault + " --timestep 0.003 -o /dev/null"), 2);
}

// Engine parameters are the engine's own: `raekit engines` lists rae-plan's, --param sets them,
// and a name the engine does not declare (or a bad value) is refused before the cell is built.
TEST(RunCli, EngineParametersAreDeclaredByTheEngine) {
  const auto out = std::filesystem::temp_directory_path() / "raekit_cli_engines.txt";
  ASSERT_EQ(std::system((std::string(RAEKIT_BINARY) + " engines > " + out.string()).c_str()), 0);
  std::ifstream in(out);
  const std::string listing((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* p : {"rae-plan:", "samples", "max_rollouts", "utility", "belt_prior",
                        "drop_prior", "rae:", "(no parameters)"})
    EXPECT_NE(listing.find(p), std::string::npos) << p << " in\n" << listing;
  for (const auto& [args, needle] :
       {std::pair<std::string, std::string>{"--engine rae-plan --param sample=3",
                                            "unknown parameter sample (known: samples"},
        {"--engine rae-plan --param samples=-1", "parameter samples: '-1'"},
        {"--engine rae-plan --param samples=0", "samples"},  // RaePlanOptions::validate
        {"--engine rae-plan --param utility=best", "unknown utility"},
        {"--engine rae --param samples=2", "this engine has none"},
        {"--engine rae-plan --param samples", "expected NAME=VALUE"}}) {
    const Outcome o = run_err("run " + kDefault + " --quiet " + args);
    EXPECT_EQ(o.code, 2) << args << ": " << o.err;
    EXPECT_NE(o.err.find(needle), std::string::npos) << args << ": " << o.err;
  }
}

// The physics a run used is in its result: the default (fast) and --physics full.
TEST(RunCliSlow, PhysicsReachesTheResult) {
  const auto out = std::filesystem::temp_directory_path() / "raekit_cli_physics.json";
  for (const auto& [args, sleep] : {std::pair<std::string, bool>{"", true}, {"--physics full", false}}) {
    std::filesystem::remove(out);
    const Outcome o = run_err("run " + kDefault + " --max-time 1 --quiet --out " + out.string() + " " + args);
    ASSERT_EQ(o.code, 0) << o.err;
    std::ifstream in(out);
    const auto r = nlohmann::json::parse(in);
    EXPECT_EQ(r["physics"], (nlohmann::json{{"timestep", 0.002}, {"sleep", sleep}})) << args;
  }
}

// The rae-plan options reach the planner: a short run (2 simulated seconds, one decision with
// candidates) reports its rollouts, decisions and planning time, and --max-rollouts caps them.
TEST(RunCliSlow, PlanningOptionsReachTheResult) {
  const auto out = std::filesystem::temp_directory_path() / "raekit_cli_plan.json";
  std::filesystem::remove(out);
  const Outcome o = run_err("run " + kDefault +
                            " --engine rae-plan --threads 1 --samples 3 --max-rollouts 2 "
                            "--breadth 2 --max-time 2 --seed 4 --quiet --out " +
                            out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  std::ifstream in(out);
  const auto r = nlohmann::json::parse(in);
  EXPECT_EQ(r["engine"], "rae-plan");
  EXPECT_EQ(r["seed"], 4);
  EXPECT_GE(r["decisions"].get<int>(), 1);
  // The first get_part has 9 candidates: breadth 2, 3 samples each, capped at 2 rollouts.
  EXPECT_EQ(r["rollouts"].get<int>(), 2) << r.dump();
  EXPECT_GT(r["planning_time"].get<double>(), 0.0);
  // That one planned decision, and the process's peak memory (a run must stay under 1 GiB).
  EXPECT_EQ(r["planned_decisions"].get<int>(), 1) << r.dump();
  EXPECT_GT(r["peak_rss_mb"].get<double>(), 10.0);
  EXPECT_LT(r["peak_rss_mb"].get<double>(), 1024.0);
  // The same options as declared parameters: the same run.
  std::filesystem::remove(out);
  const Outcome p = run_err("run " + kDefault +
                            " --engine rae-plan --param threads=1 --param samples=3 "
                            "--param max_rollouts=2 --param breadth=2 --max-time 2 --seed 4 "
                            "--quiet --out " + out.string());
  ASSERT_EQ(p.code, 0) << p.err;
  std::ifstream in2(out);
  const auto q = nlohmann::json::parse(in2);
  EXPECT_EQ(q["rollouts"], r["rollouts"]);
  EXPECT_EQ(q["cost"], r["cost"]);
  EXPECT_EQ(q["planned_decisions"], r["planned_decisions"]);
}

// upom's options: its own flags, the shared ones (--threads, --depth, --utility, ...) and
// --param; bad values are refused before the cell is built (exit 2, the option named).
TEST(RunCli, BadUpomOptionsAreBadInput) {
  for (const auto& [args, needle] :
       {std::pair<std::string, std::string>{"--engine upom --utility expected_efficiency",
                                            "unknown utility 'expected_efficiency'"},
        {"--engine upom --utility best", "--utility"},
        {"--engine upom --param rollouts=0", "rollouts must be at least 1"},
        {"--engine upom --param heuristic=zero", "unknown heuristic 'zero'"},
        {"--engine upom --heuristic zero", "--heuristic"},
        {"--engine upom --rollouts 0", "--rollouts"},
        {"--engine upom --batch 0", "--batch"},
        {"--engine upom --exploration -1", "--exploration"},
        {"--engine upom --param samples=2", "unknown parameter samples (known: rollouts"}}) {
    const Outcome o = run_err("run " + kDefault + " --quiet " + args);
    EXPECT_EQ(o.code, 2) << args << ": " << o.err;
    EXPECT_NE(o.err.find(needle), std::string::npos) << args << ": " << o.err;
  }
  // rae-plan's own utility names stay rae-plan's; rae ignores both.
  const Outcome o = run_err("run " + kDefault + " --quiet --engine rae-plan --utility success");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("unknown utility 'success'"), std::string::npos) << o.err;
}

// The upom options reach the planner: the short run of PlanningOptionsReachTheResult (one
// planned get_part decision) with 3 rollouts, by flags and by --param alike.
TEST(RunCliSlow, UpomOptionsReachTheResult) {
  const auto out = std::filesystem::temp_directory_path() / "raekit_cli_upom.json";
  nlohmann::json first;
  for (const std::string args :
       {"--threads 1 --rollouts 3 --depth 8 --utility success --heuristic cost-to-go",
        "--param threads=1 --param rollouts=3 --param depth=8 --param utility=success "
        "--param heuristic=cost-to-go"}) {
    std::filesystem::remove(out);
    const Outcome o = run_err("run " + kDefault + " --engine upom --max-time 2 --seed 4 --quiet "
                              "--out " + out.string() + " " + args);
    ASSERT_EQ(o.code, 0) << o.err;
    std::ifstream in(out);
    const auto r = nlohmann::json::parse(in);
    EXPECT_EQ(r["engine"], "upom");
    EXPECT_EQ(r["rollouts"].get<int>(), 3) << r.dump();
    EXPECT_EQ(r["planned_decisions"].get<int>(), 1) << r.dump();
    EXPECT_GT(r["planning_time"].get<double>(), 0.0);
    if (first.is_null()) {
      first = r;
    } else {
      EXPECT_EQ(r["cost"], first["cost"]);
      EXPECT_EQ(r["sim_time"], first["sim_time"]);
    }
  }
}
