#pragma once
/// `raekit generate`: ARIAC 2019 trial files drawn from a profile (gen/profiles.hpp), each
/// determined by its profile and seed alone. The rules (seeds, names, what each profile draws,
/// which checks every file passes): docs/generate.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "raekit/gen/challenges.hpp"
#include "raekit/gen/profiles.hpp"

namespace raekit::gen {

/// One generated trial file.
struct GeneratedTrial {
  std::string profile;
  std::uint64_t seed = 0;
  std::string file_name;    ///< gen_<profile>_<seed>.yaml
  std::string yaml;         ///< the file's text
  ChallengeSet challenges;  ///< what it holds (drawn, and detected on the parsed file)
  int attempts = 1;         ///< draws made: a draw that fails a check is redrawn
};

/// gen_<profile>_<seed>.yaml.
[[nodiscard]] std::string trial_file_name(const Profile& p, std::uint64_t seed);

/// The trial of `profile` and `seed`: the same bytes on every platform. Every returned file
/// parses without warnings (except an order wanting more parts than the cell has, which only
/// too-few trials without faulty parts do, as ARIAC's sample_not_enough_products), names its
/// faulty parts by ARIAC's names, has achievable score == maximum unless it holds too-few, and
/// holds exactly `challenges`. Throws std::logic_error if no draw passes (a generator bug).
[[nodiscard]] GeneratedTrial generate_trial(const Profile& profile, std::uint64_t seed);

/// Options of one `raekit generate` call: files for seeds seed .. seed + count - 1.
struct GenerateOptions {
  std::uint64_t seed = 0;
  std::uint64_t count = 1;
  std::string profile = std::string(kDefaultProfile);
  std::filesystem::path out_dir;  ///< "" = write nothing (describe only)
  /// Throws InputError("generate", 0, ...): unknown profile, count outside 1..kMaxCount, seed +
  /// count past 2^64.
  void validate() const;
};
inline constexpr std::uint64_t kMaxCount = 100000;

/// Generate the trials of `o` (validated), writing each to out_dir atomically when it is set
/// (the directory is created; InputError when it cannot be). Calls `done` after each trial.
void generate_files(const GenerateOptions& o,
                    const std::function<void(const GeneratedTrial&)>& done = {});

}  // namespace raekit::gen
