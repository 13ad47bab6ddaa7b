// `raekit check --baseline BASE/summary.json NEW/summary.json`: exit 1 with a table of what got
// worse, 0 otherwise, 2 on a bad or missing file.
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "raekit/metrics/regression.hpp"

namespace {

struct CheckArgs {
  std::string baseline;
  std::string current;
  raekit::metrics::CheckOptions opts;
};

}  // namespace

RAEKIT_COMMAND(
    "check", "Compare a sweep summary with a baseline: exit 1 when something got worse",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<CheckArgs>();
      sub.add_option("--baseline", a->baseline, "Baseline summary.json (or its sweep directory)")
          ->required();
      sub.add_option("NEW", a->current, "New summary.json (or its sweep directory)")->required();
      sub.add_option("--cost-tol", a->opts.cost_tol, "Allowed relative rise of the mean cost")
          ->capture_default_str();
      sub.add_option("--time-tol", a->opts.sim_time_tol,
                     "Allowed relative rise of the mean sim time")
          ->capture_default_str();
      sub.add_option("--score-tol", a->opts.score_tol,
                     "Allowed relative fall of the mean score")
          ->capture_default_str();
      sub.add_option("--sigmas", a->opts.sigmas,
                     "Standard errors a change must also exceed to count")
          ->capture_default_str();
      return [a] {
        return raekit::metrics::run_check(a->baseline, a->current, a->opts, std::cout);
      };
    });
