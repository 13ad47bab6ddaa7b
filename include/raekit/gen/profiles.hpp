#pragma once
/// Profiles of `raekit generate`: what a trial of each profile draws. One table (profiles()),
/// one row per profile; the generator reads the row, never the profile's name.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "raekit/gen/challenges.hpp"

namespace raekit::gen {

/// An inclusive integer range.
struct IntRange {
  int lo = 1, hi = 1;
};

struct Profile {
  std::string name;     ///< "ariac2019-finals"
  std::string summary;  ///< one line for --list-profiles
  /// Probability that a trial holds each challenge (index: Challenge), drawn independently.
  std::array<double, kNumChallenges> chance{};
  IntRange shipments{1, 2};  ///< per order
  IntRange products{1, 8};   ///< per shipment (all shipments of an order want the same products)
  /// Probabilities of the trial's other features.
  double belt = 0.0;         ///< belt parts (always with the belt-only-type challenge)
  double stragglers = 0.0;   ///< models_to_spawn parts loose in the bins
  double distractors = 0.0;  ///< each free bin gets a grid of a type no order needs more of
  double fixed_agv = 0.0;    ///< an order's shipments name an AGV instead of `any`
  double aliases = 0.0;      ///< products name their types through model_type_aliases
  double random_seed = 0.0;  ///< the file sets random_seed (ARIAC then randomises part ids)
  int max_types = 4;         ///< distinct part types per order

  [[nodiscard]] double chance_of(Challenge c) const { return chance[static_cast<int>(c)]; }
  /// Throws std::invalid_argument naming the bad field (a probability outside [0, 1], an empty
  /// or out-of-spec range: 1..2 shipments, 1..8 products, 1..5 types).
  void validate() const;
};

/// Every profile: ariac2019-finals (the default), easy, stress, then one per challenge named
/// as the challenge (faulty, flipped, drops, ...), which holds it and nothing else.
[[nodiscard]] const std::vector<Profile>& profiles();
/// The profile named `name`, or nullptr.
[[nodiscard]] const Profile* find_profile(std::string_view name);
inline constexpr std::string_view kDefaultProfile = "ariac2019-finals";

}  // namespace raekit::gen
