#include "raekit/gen/challenges.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "raekit/domain/reach.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/scene.hpp"

namespace raekit::gen {

namespace {

struct NamedChallenge {
  Challenge c;
  std::string_view name;
};
constexpr NamedChallenge kNames[kNumChallenges] = {
    {Challenge::Faulty, "faulty"},   {Challenge::Flipped, "flipped"},
    {Challenge::Drops, "drops"},     {Challenge::Blackout, "blackout"},
    {Challenge::Update, "update"},   {Challenge::Interruption, "interruption"},
    {Challenge::TooFew, "too-few"},  {Challenge::BeltOnlyType, "belt-only-type"},
    {Challenge::Handoff, "handoff"}, {Challenge::OppositeAgvs, "opposite-agvs"},
};

using PartInstance = orders::PartInstance;

/// The trial's parts with its faulty_products marked (no run seed: no extra faults, no jitter).
std::vector<PartInstance> marked_parts(const orders::Trial& t) {
  std::vector<PartInstance> parts = orders::nominal_parts(t);
  const auto fr = orders::resolve_faulty(t);
  const std::set<std::string> faulty(fr.names.begin(), fr.names.end());
  for (auto& p : parts) p.faulty = faulty.count(p.name) > 0;
  return parts;
}

/// Whether arm 1..2 can take part `p` where it starts: its top face for bins and spawns; a belt
/// part passes every arm's reach on the belt.
bool reaches(int arm, const PartInstance& p) {
  if (p.source == PartInstance::Source::Belt) {
    const auto r = domain::belt_reach(arm);
    return r.lo <= r.hi;
  }
  Eigen::Vector3d at;
  if (p.source == PartInstance::Source::Bin)
    at = sim::layout::bin_corner(p.bin) + p.pose.xyz;
  else
    at = sim::frame_to_world(p.frame.empty() ? "world" : p.frame, p.pose).xyz;
  at.z() += sim::layout::part_height(p.type);
  return domain::can_reach(arm, at);
}

/// Good parts per kind ("gear_part"), and how many of them each arm reaches.
struct Supply {
  std::map<std::string, int> good;
  std::map<std::string, int> reach[3];  // index 1, 2: arms
};
Supply supply(const std::vector<PartInstance>& parts) {
  Supply s;
  for (const auto& p : parts) {
    if (p.faulty) continue;
    const std::string kind = orders::ariac_type(p.type, p.colour);
    ++s.good[kind];
    for (int arm : {1, 2}) s.reach[arm][kind] += reaches(arm, p) ? 1 : 0;
  }
  return s;
}

int at(const std::map<std::string, int>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? 0 : it->second;
}

/// The kinds of one shipment that arm `arm` cannot supply alone ("" joined; empty: it can).
std::vector<std::string> short_kinds(const Supply& s, const orders::Order& o, int arm) {
  std::map<std::string, int> want;
  for (const auto& p : o.products) ++want[orders::ariac_type(p.type, p.colour)];
  std::vector<std::string> out;
  for (const auto& [kind, n] : want)
    if (at(s.reach[arm], kind) < std::min(n, at(s.good, kind))) out.push_back(kind);
  return out;
}

bool opposite_agvs(const orders::Trial& t) {
  for (const auto& o : t.orders) {
    const auto& d = o.destinations;
    if (std::find(d.begin(), d.end(), "agv1") != d.end() &&
        std::find(d.begin(), d.end(), "agv2") != d.end())
      return true;
    if (o.replaces.empty()) continue;
    const orders::Order* base = orders::find_order(t, o.replaces);
    for (std::size_t k = 0; base && k < d.size() && k < base->destinations.size(); ++k) {
      const std::string& a = d[k];
      const std::string& b = base->destinations[k];
      if (a != "any" && b != "any" && a != b) return true;
    }
  }
  return false;
}

bool belt_only_type(const orders::Trial& t, const std::vector<PartInstance>& parts) {
  std::set<std::string> on_belt, elsewhere;
  for (const auto& p : parts)
    (p.source == PartInstance::Source::Belt ? on_belt : elsewhere)
        .insert(orders::ariac_type(p.type, p.colour));
  for (const auto& o : t.orders)
    for (const auto& p : o.products) {
      const std::string kind = orders::ariac_type(p.type, p.colour);
      if (on_belt.count(kind) && !elsewhere.count(kind)) return true;
    }
  return false;
}

}  // namespace

const std::vector<Challenge>& all_challenges() {
  static const std::vector<Challenge> v = [] {
    std::vector<Challenge> a;
    for (const auto& n : kNames) a.push_back(n.c);
    return a;
  }();
  return v;
}

std::string_view challenge_name(Challenge c) { return kNames[static_cast<int>(c)].name; }

std::optional<Challenge> parse_challenge(std::string_view name) {
  for (const auto& n : kNames)
    if (n.name == name) return n.c;
  return std::nullopt;
}

int ChallengeSet::size() const { return static_cast<int>(items().size()); }

std::vector<Challenge> ChallengeSet::items() const {
  std::vector<Challenge> v;
  for (Challenge c : all_challenges())
    if (has(c)) v.push_back(c);
  return v;
}

std::string ChallengeSet::to_string() const {
  std::string s;
  for (Challenge c : items()) s += (s.empty() ? "" : ", ") + std::string(challenge_name(c));
  return s.empty() ? "none" : s;
}

std::vector<std::string> handoffs(const orders::Trial& t) {
  const Supply s = supply(marked_parts(t));
  std::vector<std::string> out;
  for (const auto& o : t.orders)
    for (std::size_t k = 0; k < o.destinations.size(); ++k) {
      const std::string& dest = o.destinations[k];
      std::vector<int> arms;  // the arm of each AGV the shipment may go to
      if (dest != "agv2") arms.push_back(1);
      if (dest != "agv1") arms.push_back(2);
      std::vector<std::string> missing;
      bool some_arm_alone = false;
      for (int arm : arms) {
        const auto m = short_kinds(s, o, arm);
        if (m.empty()) some_arm_alone = true;
        if (missing.empty()) missing = m;
      }
      if (!some_arm_alone)
        out.push_back(
            fmt::format("{} shipment {} ({}): {}", o.id, k, dest, fmt::join(missing, ", ")));
    }
  return out;
}

ChallengeSet detect_challenges(const orders::Trial& t) {
  const std::vector<PartInstance> parts = marked_parts(t);
  ChallengeSet c;
  for (const auto& p : parts)
    if (p.faulty) c.insert(Challenge::Faulty);
  int distinct_orders = 0;
  for (const auto& o : t.orders) {
    for (const auto& p : o.products)
      if (p.flipped()) c.insert(Challenge::Flipped);
    if (o.replaces.empty())
      ++distinct_orders;
    else
      c.insert(Challenge::Update);
  }
  if (distinct_orders >= 2) c.insert(Challenge::Interruption);
  if (!t.drops.empty()) c.insert(Challenge::Drops);
  if (t.blackout) c.insert(Challenge::Blackout);
  const metrics::Achievable a = metrics::achievable_score(t, parts);
  if (a.score < a.max) c.insert(Challenge::TooFew);
  if (belt_only_type(t, parts)) c.insert(Challenge::BeltOnlyType);
  if (!handoffs(t).empty()) c.insert(Challenge::Handoff);
  if (opposite_agvs(t)) c.insert(Challenge::OppositeAgvs);
  return c;
}

}  // namespace raekit::gen
