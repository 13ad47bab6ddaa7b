// `raekit generate --seed N [--count K] [--profile P] -o DIR [--describe]`: ARIAC 2019 trial
// files gen_<profile>_<seed>.yaml for seeds N .. N+K-1, each determined by profile and seed
// alone; `--list-profiles` prints what each profile draws. See docs/generate.md.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "raekit/common/error.hpp"
#include "raekit/gen/generate.hpp"

namespace {

namespace gen = raekit::gen;

struct GenerateArgs {
  std::optional<std::uint64_t> seed;
  std::uint64_t count = 1;
  std::string profile = std::string(gen::kDefaultProfile);
  std::string out;
  bool describe = false;
  bool list = false;
};

/// The profile table: name, what it draws, then each challenge's chance.
void list_profiles() {
  std::cout << fmt::format("{:<16} {}\n", "profile", "what a trial draws");
  for (const auto& p : gen::profiles()) {
    std::cout << fmt::format("{:<16} {}{}\n", p.name, p.summary,
                             p.name == gen::kDefaultProfile ? " (default)" : "");
    std::string chances;
    for (gen::Challenge c : gen::all_challenges())
      if (p.chance_of(c) > 0)
        chances += fmt::format("{}{} {:.0f}%", chances.empty() ? "" : ", ", gen::challenge_name(c),
                               100 * p.chance_of(c));
    std::cout << fmt::format("{:<16}   shipments {}-{}, products {}-{}; challenges: {}\n", "",
                             p.shipments.lo, p.shipments.hi, p.products.lo, p.products.hi,
                             chances.empty() ? "none" : chances);
  }
}

int run(const GenerateArgs& a) {
  using raekit::InputError;
  if (a.list) {
    list_profiles();
    return 0;
  }
  if (!a.seed) throw InputError("generate", 0, "--seed is required");
  if (a.out.empty() && !a.describe)
    throw InputError("generate", 0, "-o DIR is required (or --describe to only print)");
  gen::GenerateOptions o;
  o.seed = *a.seed;
  o.count = a.count;
  o.profile = a.profile;
  o.out_dir = a.out;
  std::uint64_t written = 0;
  gen::generate_files(o, [&](const gen::GeneratedTrial& g) {
    ++written;
    if (a.describe) std::cout << fmt::format("{}: {}\n", g.file_name, g.challenges.to_string());
  });
  std::cout.flush();
  if (!a.out.empty())
    std::cerr << fmt::format("generate: wrote {} trial{} to {}\n", written, written == 1 ? "" : "s",
                             a.out);
  return 0;
}

}  // namespace

RAEKIT_COMMAND(
    "generate", "Write ARIAC 2019 trial files drawn from a profile, deterministic by seed",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<GenerateArgs>();
      sub.add_option("--seed", args->seed,
                     "First seed: file i (from 0) of the call uses seed N+i, so each file "
                     "depends on its profile and seed only")
          ->check(raekit::app::at_least(0));
      sub.add_option("--count", args->count, "How many files (default 1)")
          ->check(raekit::app::at_least(1));
      sub.add_option("--profile", args->profile,
                     "What the trials draw (default ariac2019-finals; see --list-profiles)");
      sub.add_option("-o,--out", args->out, "Directory for gen_<profile>_<seed>.yaml (created)");
      sub.add_flag("--describe", args->describe,
                   "Print each file's challenges (`NAME: faulty, update`); without -o, only print");
      sub.add_flag("--list-profiles", args->list, "Print the profiles and what each draws");
      return [args] { return run(*args); };
    });
