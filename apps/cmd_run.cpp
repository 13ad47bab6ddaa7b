// `raekit run ORDER [--engine rae] [--seed N] [--out result.json] [--trace trace.jsonl] [--quiet]
// [--max-time S]`: one run of RAE on the simulated cell; prints a short summary and writes the
// result JSON. Exit 0 when the run completed (succeeded or not), 2 for bad input, 1 for an
// internal failure (main() maps the exceptions).
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "raekit/domain/engines.hpp"
#include "raekit/domain/run.hpp"
#include "raekit/metrics/result.hpp"

namespace {

struct RunArgs {
  raekit::domain::RunOptions opts;
  std::string out;
};

}  // namespace

RAEKIT_COMMAND(
    "run", "Run an order on the simulated cell with RAE and score it",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<RunArgs>();
      sub.add_option("ORDER", a->opts.order, "Order file (ARIAC trial YAML)")->required();
      sub.add_option("--engine", a->opts.engine, "Method selector (rae, ...)")
          ->capture_default_str();
      sub.add_option("--seed", a->opts.seed, "Seed of the world, sensors, planner and selector")
          ->capture_default_str();
      sub.add_option("--out", a->out, "Write the result JSON here");
      sub.add_option("--trace", a->opts.trace, "Write a JSONL trace of decisions and commands");
      sub.add_flag("-q,--quiet", a->opts.quiet, "No progress on stderr");
      sub.add_option("--max-time", a->opts.max_time,
                     "Maximum simulated seconds (0: the time limit + 5 s, or 1500 s)")
          ->capture_default_str();
      return [a] {
        const raekit::metrics::RunResult r = raekit::domain::run_order(a->opts);
        if (!a->out.empty()) raekit::metrics::write_result_atomic(a->out, r);
        std::cout << fmt::format(
            "{}: score {}/{} {} | sim {:.1f} s, wall {:.1f} s | cost {:.1f} | retries {}, "
            "failed commands {}\n",
            r.order, r.score, r.max_score, r.success ? "SUCCESS" : "incomplete", r.sim_time,
            r.wall_time, r.cost, r.retries, r.failed_commands);
        for (const auto& l : r.lost) std::cout << "  lost: " << l << "\n";
        return 0;
      };
    });
