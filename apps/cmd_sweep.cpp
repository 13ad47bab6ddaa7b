// `raekit sweep`: run every (order, engine, seed) as its own `raekit run` process, `--jobs` at a
// time, resumably, into DIR (runs.jsonl, summary.{json,csv,md}, sweep.json); or `--merge` the
// directories of shards. See docs/sweeps.md.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "run_process.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/sweep_runner.hpp"

namespace {

struct SweepArgs {
  std::vector<std::string> orders;
  std::string engines = "rae,rae-plan";
  std::string seeds;
  int jobs = 1;
  std::string shard;
  std::string out;
  std::vector<std::string> run_args;
  std::vector<std::string> merge;
  double progress_interval = 10.0;
  double max_wall = 0.0;
  bool quiet = false;
  bool fake = false;
};

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::string(v) != "0";
}

int do_merge(const SweepArgs& a) {
  using raekit::InputError;
  if (!a.orders.empty() || !a.seeds.empty() || !a.shard.empty())
    throw InputError("sweep", 0, "--merge takes only --out (no --orders, --seeds, --shard)");
  std::vector<std::filesystem::path> dirs(a.merge.begin(), a.merge.end());
  const int n = raekit::metrics::merge_sweeps(dirs, a.out);
  if (!a.quiet)
    std::cerr << fmt::format("sweep: merged {} run(s) from {} director{} into {}\n", n,
                             dirs.size(), dirs.size() == 1 ? "y" : "ies", a.out);
  return 0;
}

int do_sweep(const SweepArgs& a) {
  using raekit::InputError;
  namespace m = raekit::metrics;
  if (a.orders.empty()) throw InputError("sweep", 0, "--orders is required");
  if (a.seeds.empty()) throw InputError("sweep", 0, "--seeds is required");
  m::SweepOptions o;
  o.orders = a.orders;
  o.engines = m::parse_name_list(a.engines, "--engines");
  o.seeds = m::parse_seeds(a.seeds, "--seeds");
  o.run_args = a.run_args;
  if (!(a.max_wall >= 0.0) || !std::isfinite(a.max_wall))
    throw InputError("--max-wall", 0, "must be a number of seconds >= 0");
  // Each run stops itself (raekit run --max-wall) and is recorded as stopped, not lost.
  if (a.max_wall > 0) o.run_args.push_back(fmt::format("--max-wall={}", a.max_wall));
  o.jobs = a.jobs;
  if (!a.shard.empty()) o.shard = m::parse_shard(a.shard);
  o.out = a.out;
  o.quiet = a.quiet;
  o.progress.tty = ::isatty(STDERR_FILENO) == 1;
  o.progress.interval = a.progress_interval;
  o.validate();
  for (const auto& order : o.orders)
    if (!std::filesystem::is_regular_file(order))
      throw InputError(order, 0, "cannot open: no such file");

  const bool fake = a.fake || env_set("RAEKIT_FAKE_RUNNER");
  const m::RunFn runner =
      fake ? m::fake_runner(m::FakeRunnerOptions::from_env())
           : raekit::app::subprocess_runner(raekit::app::current_executable(), o.out / "tmp");
  const m::SweepReport rep = m::run_sweep(o, runner, std::cerr);
  std::error_code ec;
  std::filesystem::remove(o.out / "tmp", ec);  // only when empty (no failed run's log)
  if (!a.quiet || rep.errors > 0) {
    for (std::size_t i = 0; i < rep.error_messages.size() && i < 20; ++i)
      std::cerr << "sweep: run error: " << rep.error_messages[i] << "\n";
    if (rep.error_messages.size() > 20)
      std::cerr << fmt::format("sweep: ... and {} more run errors\n",
                               rep.error_messages.size() - 20);
    std::cerr << fmt::format(
        "sweep: {}: {} run(s) recorded ({} run now, {} already done, {} unsuccessful, {} "
        "error(s)){}\n",
        a.out, rep.recorded, rep.executed, rep.skipped, rep.unsuccessful, rep.errors,
        rep.errors > 0 ? "; rerun the same command to retry the errors" : "");
  }
  return rep.errors > 0 ? 1 : 0;
}

}  // namespace

RAEKIT_COMMAND(
    "sweep", "Run orders x engines x seeds as separate runs into a resumable sweep directory",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<SweepArgs>();
      sub.add_option("--orders", a->orders, "Order files (ARIAC trial YAML)")->expected(1, -1);
      sub.add_option("--engines", a->engines, "Comma-separated engines")
          ->capture_default_str();
      sub.add_option("--seeds", a->seeds, "Seeds: a list of numbers and ranges, e.g. 1-50,60");
      sub.add_option("-j,--jobs", a->jobs, "Runs at a time")->capture_default_str();
      sub.add_option("--shard", a->shard,
                     "Run only shard i/N (0-based i): the k-th run of the sorted list, k % N == i");
      sub.add_option("-o,--out", a->out, "Sweep directory")->required();
      sub.add_option("--run-arg", a->run_args,
                     "Extra argument for every `raekit run` (repeatable; use --run-arg=--x=1)");
      sub.add_option("--merge", a->merge, "Merge these sweep directories into --out instead")
          ->expected(1, -1);
      sub.add_option("--progress-interval", a->progress_interval,
                     "Seconds between progress lines when stderr is not a terminal")
          ->capture_default_str();
      sub.add_option("--max-wall", a->max_wall,
                     "Stop each run after this many wall-clock seconds (raekit run --max-wall; "
                     "recorded with stopped: max_wall)")
          ->capture_default_str();
      sub.add_flag("-q,--quiet", a->quiet, "No progress output");
      // For tests only: deterministic fake results instead of `raekit run` (also
      // RAEKIT_FAKE_RUNNER=1; RAEKIT_FAKE_DELAY/FAIL/LOG tune it). Hidden from --help.
      sub.add_flag("--fake-runner", a->fake, "")->group("");
      return [a] { return a->merge.empty() ? do_sweep(*a) : do_merge(*a); };
    });
