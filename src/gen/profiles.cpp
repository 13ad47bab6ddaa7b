#include "raekit/gen/profiles.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace raekit::gen {

namespace {

using C = Challenge;

std::array<double, kNumChallenges> only(C c) {
  std::array<double, kNumChallenges> a{};
  a[static_cast<int>(c)] = 1.0;
  return a;
}

/// The finals mix. ARIAC's finals drew "any combination of agility challenges" (2019 finals
/// page); final_01 has none, the quals two to four each: on average about 2.5 here.
std::array<double, kNumChallenges> finals_mix() {
  std::array<double, kNumChallenges> a{};
  auto set = [&](C c, double p) { a[static_cast<int>(c)] = p; };
  set(C::Faulty, 0.4);
  set(C::Flipped, 0.25);
  set(C::Drops, 0.25);
  set(C::Blackout, 0.25);
  set(C::Update, 0.25);
  set(C::Interruption, 0.3);
  set(C::TooFew, 0.15);
  set(C::BeltOnlyType, 0.2);
  set(C::Handoff, 0.3);
  set(C::OppositeAgvs, 0.25);
  return a;
}

/// One challenge alone, on small trials of bins only (the belt only for belt-only-type).
Profile isolated(C c, std::string summary) {
  Profile p;
  p.name = std::string(challenge_name(c));
  p.summary = std::move(summary);
  p.chance = only(c);
  p.shipments = {1, 2};
  p.products = {2, 5};
  p.distractors = 0.3;
  p.fixed_agv = 0.3;
  p.random_seed = 0.5;
  p.max_types = 3;
  return p;
}

std::vector<Profile> make_profiles() {
  std::vector<Profile> v;
  {
    Profile p;
    p.name = std::string(kDefaultProfile);
    p.summary =
        "ARIAC 2019 finals: 500 s, 1-2 orders of 1-2 shipments, up to 8 products, "
        "challenges drawn per trial";
    p.chance = finals_mix();
    p.shipments = {1, 2};
    p.products = {1, 8};
    p.belt = 0.5;
    p.stragglers = 0.3;
    p.distractors = 0.5;
    p.fixed_agv = 0.4;
    p.aliases = 0.4;
    p.random_seed = 0.5;
    v.push_back(p);
  }
  {
    Profile p;
    p.name = "easy";
    p.summary = "one order, one shipment of 2-5 products, parts in bins only, no challenge";
    p.shipments = {1, 1};
    p.products = {2, 5};
    p.distractors = 0.3;
    p.fixed_agv = 0.3;
    p.random_seed = 0.3;
    p.max_types = 3;
    v.push_back(p);
  }
  {
    Profile p;
    p.name = "stress";
    p.summary =
        "every challenge at once; order, update and interruption at the maxima: "
        "2 shipments of 8 products each";
    for (double& c : p.chance) c = 1.0;
    p.shipments = {2, 2};
    p.products = {8, 8};
    p.belt = 1.0;
    p.stragglers = 1.0;
    p.distractors = 1.0;
    p.fixed_agv = 1.0;
    p.aliases = 0.5;
    p.random_seed = 0.5;
    p.max_types = 5;
    v.push_back(p);
  }
  v.push_back(isolated(C::Faulty, "faulty products (faulty_products, ARIAC's model names)"));
  v.push_back(isolated(C::Flipped, "flipped pulleys (roll pi)"));
  v.push_back(isolated(C::Drops, "drop regions (faulty gripper) over a tray or a bin"));
  v.push_back(isolated(C::Blackout, "sensor blackout after N products"));
  v.push_back(isolated(C::Update, "an order update (order_0_update_0)"));
  v.push_back(isolated(C::Interruption, "a second, higher-priority order interrupts the first"));
  v.push_back(isolated(C::TooFew, "too few products: the achievable score is below the maximum"));
  v.push_back(isolated(C::BeltOnlyType, "a wanted type comes only on the conveyor"));
  v.push_back(isolated(C::Handoff, "a wanted type only the other arm reaches: a hand-off"));
  v.push_back(isolated(C::OppositeAgvs, "one order's shipments go to agv1 and agv2"));
  for (const auto& p : v) p.validate();
  return v;
}

}  // namespace

void Profile::validate() const {
  auto bad = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("profile '{}': {}", name, what));
  };
  for (int i = 0; i < kNumChallenges; ++i)
    if (!(chance[i] >= 0.0 && chance[i] <= 1.0))
      bad(fmt::format("chance of {} must be in [0, 1]", challenge_name(all_challenges()[i])));
  for (const auto& [what, p] : {std::pair{"belt", belt},
                                {"stragglers", stragglers},
                                {"distractors", distractors},
                                {"fixed_agv", fixed_agv},
                                {"aliases", aliases},
                                {"random_seed", random_seed}})
    if (!(p >= 0.0 && p <= 1.0)) bad(fmt::format("{} must be a probability in [0, 1]", what));
  // ARIAC 2019's specification: up to two shipments per order, up to 8 products per shipment.
  if (shipments.lo < 1 || shipments.hi > 2 || shipments.lo > shipments.hi)
    bad("shipments must be a range within 1..2");
  if (products.lo < 1 || products.hi > 8 || products.lo > products.hi)
    bad("products must be a range within 1..8");
  if (max_types < 1 || max_types > 5) bad("max_types must be in 1..5");
}

const std::vector<Profile>& profiles() {
  static const std::vector<Profile> v = make_profiles();
  return v;
}

const Profile* find_profile(std::string_view name) {
  for (const auto& p : profiles())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace raekit::gen
