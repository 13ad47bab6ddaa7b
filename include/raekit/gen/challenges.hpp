#pragma once
/// The ARIAC 2019 agility challenges a generated trial can hold (`raekit generate`), and how to
/// tell them from a parsed trial. Each definition is a property of the trial file alone (ground
/// truth: the parts, where they are and which arm reaches them), so a generator's claim can be
/// checked on the file it wrote. docs/generate.md lists them with ARIAC's source of each.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "raekit/orders/trial.hpp"

namespace raekit::gen {

enum class Challenge : std::uint8_t {
  Faulty,        ///< faulty_products marks at least one part
  Flipped,       ///< a product wants a part upside down (roll or pitch pi)
  Drops,         ///< drops.drop_regions is not empty (ARIAC's faulty gripper)
  Blackout,      ///< sensor_blackout after N products
  Update,        ///< an order `<id>_update_<n>` replaces an order
  Interruption,  ///< a second, distinct order (priority 3 in ARIAC 2019) comes later
  TooFew,        ///< the achievable score is below the maximum (too few good parts)
  BeltOnlyType,  ///< a wanted type is on the belt and in no bin or models_to_spawn
  Handoff,       ///< a shipment cannot be built without one arm handing a part to the other
  OppositeAgvs,  ///< one order wants both AGVs, or an update moves a shipment to the other AGV
};
inline constexpr int kNumChallenges = 10;

/// Every challenge, in enum order (the order of every list printed).
[[nodiscard]] const std::vector<Challenge>& all_challenges();
/// "faulty", "flipped", "drops", "blackout", "update", "interruption", "too-few",
/// "belt-only-type", "handoff", "opposite-agvs".
[[nodiscard]] std::string_view challenge_name(Challenge c);
[[nodiscard]] std::optional<Challenge> parse_challenge(std::string_view name);

/// A set of challenges (a bit per challenge).
class ChallengeSet {
 public:
  ChallengeSet() = default;
  void insert(Challenge c) { bits_ |= bit(c); }
  void erase(Challenge c) { bits_ &= ~bit(c); }
  [[nodiscard]] bool has(Challenge c) const { return (bits_ & bit(c)) != 0; }
  [[nodiscard]] bool empty() const { return bits_ == 0; }
  [[nodiscard]] int size() const;
  [[nodiscard]] std::vector<Challenge> items() const;
  /// "faulty, update, handoff" in enum order, or "none".
  [[nodiscard]] std::string to_string() const;
  friend bool operator==(const ChallengeSet&, const ChallengeSet&) = default;

 private:
  static std::uint32_t bit(Challenge c) { return 1u << static_cast<unsigned>(c); }
  std::uint32_t bits_ = 0;
};

/// Which challenges `t` holds, by the definitions above. A hand-off is needed when, for every
/// AGV a shipment may go to, some wanted type has fewer good parts that AGV's arm can reach
/// (domain::can_reach at the part's top; belt parts count for both arms) than the shipment
/// wants of it (or than exist, when there are too few). Costs one achievable_score.
[[nodiscard]] ChallengeSet detect_challenges(const orders::Trial& t);

/// The shipments of `t` that need a hand-off, as "order_0 shipment 1 (agv1): gear_part"
/// (empty: none). detect_challenges's Handoff is `!handoffs(t).empty()`.
[[nodiscard]] std::vector<std::string> handoffs(const orders::Trial& t);

}  // namespace raekit::gen
