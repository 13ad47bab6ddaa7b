// `raekit validate ORDER...`: parse and check order files (exit 0 all valid, 2 otherwise), and
// print each valid file's achievable score (metrics/achievable.hpp).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/orders/parse.hpp"

namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  bool quiet = false;
};

/// "  achievable: 22 of 36 (piston_rod_part: 6 wanted, 4 good)" for a file validate accepted.
std::string achievable_line(const std::string& path) {
  const raekit::orders::Trial t = raekit::orders::load_trial(path);
  // Seed 1: parts differ by seed only through raekit.faulty_fraction and belt jitter.
  const auto a = raekit::metrics::achievable_score(t, raekit::orders::plan_parts(t, 1));
  std::string why;
  for (const auto& s : a.shortages)
    why += fmt::format("{}{}: {} wanted, {} good", why.empty() ? "" : "; ", s.kind, s.wanted,
                       s.available);
  return fmt::format("  achievable: {} of {}{}\n", a.score, a.max,
                     why.empty() ? "" : " (" + why + ")");
}

int validate(const ValidateArgs& args) {
  raekit::orders::ValidateOptions opts;
  opts.quiet = args.quiet;
  int rc = 0;
  for (const auto& path : args.files) {
    const int r = raekit::orders::validate_files({path}, std::cout, std::cerr, opts);
    if (r != 0) {
      rc = r;
      continue;
    }
    if (!args.quiet) std::cout << achievable_line(path) << std::flush;
  }
  return rc;
}

}  // namespace

RAEKIT_COMMAND("validate",
               "Check ARIAC order files: exit 0 when all are valid, 2 otherwise; print each "
               "valid file's achievable score",
               [](CLI::App& sub) -> std::function<int()> {
                 auto args = std::make_shared<ValidateArgs>();
                 sub.add_option("ORDER", args->files, "Order files (ARIAC trial YAML)")
                     ->required();
                 sub.add_flag("-q,--quiet", args->quiet, "Print errors only");
                 return [args] { return validate(*args); };
               });
