#include "raekit/metrics/achievable.hpp"

#include <algorithm>
#include <map>

namespace raekit::metrics {

ScoreRules rules_of_year(int year) {
  switch (year) {
    case 2017: return ScoreRules::Ariac2017;
    case 2018: return ScoreRules::Ariac2018;
    case 2020: return ScoreRules::Ariac2020;
    default: return ScoreRules::Ariac2019;
  }
}

namespace {

/// Non-faulty parts per kind ("gear_part", "gear_part_red") that a perfect agent can use.
using Supply = std::map<std::string, int>;

bool usable(const orders::PartInstance& p, double time_limit) {
  if (p.faulty) return false;
  // A belt part arriving at or after the time limit never comes.
  return p.source != orders::PartInstance::Source::Belt || time_limit <= 0 ||
         p.spawn_time < time_limit;
}

/// Take one part for `p` from `s`: its exact kind; a product without colour takes any colour of
/// its type (no ARIAC year mixes the two, but a file may).
bool take(Supply& s, const orders::Product& p) {
  auto from = [&](const std::string& kind) {
    auto it = s.find(kind);
    if (it == s.end() || it->second == 0) return false;
    --it->second;
    return true;
  };
  if (from(orders::ariac_type(p.type, p.colour))) return true;
  if (!p.colour.empty()) return false;
  for (const auto& c : orders::part_colours())
    if (from(orders::ariac_type(p.type, c))) return true;
  return false;
}

/// The orders that come within the time limit, as the World announces them: in file order, each
/// after the previous; an order announced by time at or after the limit never comes, nor any
/// after it. One announced by products comes right after the previous one (a perfect agent
/// places what triggers it).
std::vector<OrderEvent> coming_orders(const orders::Trial& t, ScoreRules rules) {
  std::vector<OrderEvent> events;
  double clock = 0.0;
  for (const auto& o : t.orders) {
    if (o.condition == orders::AnnouncementCondition::Time) {
      if (t.time_limit > 0 && o.condition_value >= t.time_limit) break;
      clock = std::max(clock, o.condition_value);
    }
    events.push_back({clock, scored_order(o, rules)});
  }
  return events;
}

std::string root_of(const ScoredOrder& o) {
  return base_order_id(o.replaces.empty() ? o.id : o.replaces);
}

/// One shipment the perfect agent may deliver, with its order's priority.
struct Target {
  const WantedShipment* shipment = nullptr;
  int weight = 1;
};

int agv_of(const std::string& destination) { return destination == "agv2" ? 2 : 1; }

}  // namespace

Achievable achievable_score(const orders::Trial& t, const std::vector<orders::PartInstance>& parts,
                            ScoreOptions opt) {
  opt.rules = rules_of_year(t.year);
  const std::vector<OrderEvent> events = coming_orders(t, opt.rules);

  // The final version of each order (updates replace their order in place) and its priority
  // (the scorer's rule: the first order started weighs first_order_weight, every later one
  // later_order_weight; no priority in the greedy years).
  std::vector<std::string> roots;
  std::map<std::string, ScoredOrder> final_of;
  for (const auto& e : events) {
    const std::string r = root_of(e.order);
    if (!final_of.count(r)) roots.push_back(r);
    final_of[r] = e.order;
  }
  std::vector<Target> targets;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const int w = is_greedy_year(opt.rules) ? 1
                  : i == 0                  ? opt.first_order_weight
                                            : opt.later_order_weight;
    for (const auto& s : final_of[roots[i]].shipments) targets.push_back({&s, w});
  }
  // Fill the heavier orders' shipments first where parts are short.
  std::vector<std::size_t> by_weight(targets.size());
  for (std::size_t i = 0; i < by_weight.size(); ++i) by_weight[i] = i;
  std::stable_sort(by_weight.begin(), by_weight.end(), [&](std::size_t a, std::size_t b) {
    return targets[a].weight > targets[b].weight;
  });

  Supply supply;
  for (const auto& p : parts)
    if (usable(p, t.time_limit)) ++supply[orders::ariac_type(p.type, p.colour)];

  Achievable out;
  {
    std::map<std::string, int> wanted;
    for (const auto& tg : targets)
      for (const auto& p : tg.shipment->products) ++wanted[orders::ariac_type(p.type, p.colour)];
    for (const auto& [kind, n] : wanted) {
      int have = 0;
      if (auto it = supply.find(kind); it != supply.end()) have = it->second;
      // A colourless kind may use any colour of its type.
      if (const auto k = orders::split_part_type(kind); k && k->colour.empty())
        for (const auto& c : orders::part_colours())
          if (auto it = supply.find(orders::ariac_type(k->type, c)); it != supply.end())
            have += it->second;
      if (have < n) out.shortages.push_back({kind, n, have});
    }
  }

  const double submit_at = (events.empty() ? 0.0 : events.back().time) + 1.0;
  // Every set of shipments to complete (bit i: targets[i]); more than 12 shipments (no ARIAC
  // trial has more than 4) would make this slow, so then only "all" and "none" are tried.
  const std::size_t n = targets.size();
  std::vector<unsigned long> masks;
  if (n <= 12) {
    for (unsigned long m = 0; m < (1ul << n); ++m) masks.push_back(m);
  } else {
    masks = {0ul};
  }
  bool have_best = false;
  for (const unsigned long mask : masks) {
    Supply left = supply;
    std::vector<std::vector<const orders::Product*>> filled(n);
    bool feasible = true;
    for (std::size_t i = 0; i < n && feasible; ++i) {
      if (!(mask >> i & 1ul)) continue;
      for (const auto& p : targets[i].shipment->products) {
        if (!take(left, p)) {
          feasible = false;
          break;
        }
        filled[i].push_back(&p);
      }
    }
    if (!feasible) continue;
    for (const std::size_t i : by_weight) {
      if (mask >> i & 1ul) continue;
      for (const auto& p : targets[i].shipment->products)
        if (take(left, p)) filled[i].push_back(&p);
    }
    std::vector<Delivery> subs;
    for (std::size_t i = 0; i < n; ++i) {
      if (filled[i].empty()) continue;  // an empty tray scores nothing; not submitted
      Delivery d;
      d.agv = agv_of(targets[i].shipment->destination);
      d.time = submit_at + static_cast<double>(i);
      d.shipment_type = targets[i].shipment->type;
      for (const auto* p : filled[i]) d.parts.push_back(TrayPart{p->type, p->pose, false, p->colour});
      subs.push_back(std::move(d));
    }
    TrialScore game = score_game(events, subs, false, opt);
    if (!have_best || game.total > out.game.total) {
      out.game = std::move(game);
      have_best = true;
    }
  }
  if (!have_best) out.game = score_game(events, {}, false, opt);
  out.score = out.game.total;
  out.max = out.game.max;
  return out;
}

}  // namespace raekit::metrics
