#include "raekit/metrics/scorer.hpp"

#include "raekit/common/json_numbers.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>

namespace raekit::metrics {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

std::string root_id(const orders::Order& o) {
  return base_order_id(o.replaces.empty() ? o.id : o.replaces);
}

/// A part's kind as ARIAC names types: the type, with 2020's colour ("pulley_part_red").
std::string product_kind(const orders::Product& p) { return orders::ariac_type(p.type, p.colour); }
std::string part_kind(const TrayPart& p) { return orders::ariac_type(p.type, p.colour); }

void check_index(const orders::Order& order, int shipment_index) {
  if (shipment_index < 0 || shipment_index >= order.shipment_count)
    throw std::invalid_argument(fmt::format("order '{}': shipment index {} out of [0, {})",
                                            order.id, shipment_index, order.shipment_count));
}

/// Kuhn's augmenting-path maximum bipartite matching; adj[l] lists the right vertices of l.
class BipartiteMatcher {
 public:
  BipartiteMatcher(const std::vector<std::vector<int>>& adj, int n_right)
      : adj_(adj), match_right_(static_cast<size_t>(n_right), -1) {}

  int solve() {
    int matched = 0;
    for (int l = 0; l < static_cast<int>(adj_.size()); ++l) {
      seen_.assign(match_right_.size(), false);
      if (augment(l)) ++matched;
    }
    return matched;
  }

  /// After solve(): the left vertex matched to each right vertex (-1: none).
  [[nodiscard]] const std::vector<int>& match_right() const { return match_right_; }

 private:
  bool augment(int l) {
    for (int r : adj_[static_cast<size_t>(l)]) {
      if (seen_[static_cast<size_t>(r)]) continue;
      seen_[static_cast<size_t>(r)] = true;
      int& owner = match_right_[static_cast<size_t>(r)];
      if (owner < 0 || augment(owner)) {
        owner = l;
        return true;
      }
    }
    return false;
  }

  const std::vector<std::vector<int>>& adj_;
  std::vector<int> match_right_;
  std::vector<bool> seen_;
};

}  // namespace

std::string to_string(ScoreRules r) {
  switch (r) {
    case ScoreRules::Ariac2017: return "ariac2017";
    case ScoreRules::Ariac2018: return "ariac2018";
    case ScoreRules::Ariac2019: return "ariac2019";
    case ScoreRules::Ariac2020: return "ariac2020";
  }
  return "unknown";
}

ScoreRules parse_score_rules(const std::string& s) {
  for (ScoreRules r : {ScoreRules::Ariac2017, ScoreRules::Ariac2018, ScoreRules::Ariac2019,
                       ScoreRules::Ariac2020})
    if (s == to_string(r) || "ariac" + s == to_string(r)) return r;
  throw std::invalid_argument(
      fmt::format("unknown scoring rules '{}' (2017, 2018, 2019 or 2020)", s));
}

bool is_greedy_year(ScoreRules r) {
  return r == ScoreRules::Ariac2017 || r == ScoreRules::Ariac2018;
}

void ScoreOptions::validate() const {
  if (!(xy_tolerance > 0.0)) throw std::invalid_argument("score: xy_tolerance must be > 0");
  if (!(yaw_tolerance > 0.0)) throw std::invalid_argument("score: yaw_tolerance must be > 0");
  if (!(min_quaternion_dot > 0.0 && min_quaternion_dot <= 1.0))
    throw std::invalid_argument("score: min_quaternion_dot must be in (0, 1]");
  if (first_order_weight < 1 || later_order_weight < 1)
    throw std::invalid_argument("score: order weights must be >= 1");
  if (to_string(rules) == "unknown") throw std::invalid_argument("score: unknown rules");
}

int OrderScore::raw() const {
  int s = 0;
  for (const auto& sh : shipments) s += sh.total();
  return s;
}

int OrderScore::raw_max() const {
  int s = 0;
  for (const auto& sh : shipments) s += sh.max();
  return s;
}

bool OrderScore::all_submitted() const {
  return std::all_of(shipments.begin(), shipments.end(),
                     [](const ShipmentScore& s) { return s.delivered; });
}

bool TrialScore::complete() const {
  if (arm_collision) return false;
  for (const auto& o : orders)
    for (const auto& s : o.shipments)
      if (!s.complete()) return false;
  return true;
}

// ---- poses ----

Eigen::Quaterniond ariac_quaternion(const Pose& p) {
  // ignition::math::Quaternion::SetFromEuler (the quaternion of Rz(yaw) Ry(pitch) Rx(roll)).
  const double phi = p.rpy.x() / 2, the = p.rpy.y() / 2, psi = p.rpy.z() / 2;
  Eigen::Quaterniond q(std::cos(phi) * std::cos(the) * std::cos(psi) +
                           std::sin(phi) * std::sin(the) * std::sin(psi),
                       std::sin(phi) * std::cos(the) * std::cos(psi) -
                           std::cos(phi) * std::sin(the) * std::sin(psi),
                       std::cos(phi) * std::sin(the) * std::cos(psi) +
                           std::sin(phi) * std::cos(the) * std::sin(psi),
                       std::cos(phi) * std::cos(the) * std::sin(psi) -
                           std::sin(phi) * std::sin(the) * std::cos(psi));
  q.normalize();
  return q;
}

double ariac_yaw(const Eigen::Quaterniond& q_in, ScoreRules rules) {
  const Eigen::Quaterniond q = q_in.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double sarg = -2 * (x * z - w * y);
  // ignition's Euler(): at pitch +-pi/2 exactly only roll + yaw is defined; it sets yaw = 0.
  // gazebo::math (2017/2018) has no such case.
  constexpr double kTol = 1e-15;
  if (!is_greedy_year(rules) && (std::abs(sarg - 1) < kTol || std::abs(sarg + 1) < kTol))
    return 0.0;
  return std::atan2(2 * (x * y + w * z), w * w + x * x - y * y - z * z);
}

PoseMiss pose_error(const Pose& target, const Pose& part, ScoreRules rules) {
  PoseMiss m;
  m.target = target.xyz;
  m.part = part.xyz;
  m.xy_error = (part.xyz - target.xyz).head<2>().norm();
  const Eigen::Quaterniond qt = ariac_quaternion(target), qp = ariac_quaternion(part);
  m.dot = std::abs(qt.dot(qp));
  m.yaw_error = wrap_angle(ariac_yaw(qp, rules) - ariac_yaw(qt, rules));
  m.tilt_error = std::acos(
      std::clamp(target.rotation().col(2).dot(part.rotation().col(2)), -1.0, 1.0));
  return m;
}

bool pose_matches(const Pose& target, const Pose& part, const ScoreOptions& opt) {
  const Eigen::Vector2d d = (target.xyz - part.xyz).head<2>();
  if (d.norm() > opt.xy_tolerance) return false;
  const Eigen::Quaterniond qt = ariac_quaternion(target), qp = ariac_quaternion(part);
  if (std::abs(qp.dot(qt)) < opt.min_quaternion_dot) return false;
  // The raw difference of the two yaws, each in (-pi, pi]: "near 0 or near +-2 pi".
  const double diff = std::abs(ariac_yaw(qp, opt.rules) - ariac_yaw(qt, opt.rules));
  const double wrapped = std::abs(diff - kTwoPi);
  // 2019/2020 pass a yaw strictly below the tolerance (AriacScorer.cpp:360-367); 2017/2018 fail
  // only one strictly above it (ScoreTray).
  if (is_greedy_year(opt.rules)) return diff <= opt.yaw_tolerance || wrapped <= opt.yaw_tolerance;
  return diff < opt.yaw_tolerance || wrapped <= opt.yaw_tolerance;
}

namespace {

/// The nearest untaken part of each unmatched target's kind (what it got wrong, for the report).
void collect_misses(const std::vector<orders::Product>& targets,
                    const std::vector<TrayPart>& parts, const std::vector<bool>& target_matched,
                    std::vector<bool> part_taken, ScoreRules rules, std::vector<PoseMiss>* misses) {
  for (size_t t = 0; t < targets.size(); ++t) {
    if (target_matched[t]) continue;
    int best = -1;
    double best_d = 0.0;
    for (size_t p = 0; p < parts.size(); ++p) {
      if (part_taken[p] || part_kind(parts[p]) != product_kind(targets[t])) continue;
      const double d = (parts[p].pose.xyz - targets[t].pose.xyz).head<2>().norm();
      if (best < 0 || d < best_d) best = static_cast<int>(p), best_d = d;
    }
    if (best < 0) continue;  // missing, not misplaced
    part_taken[static_cast<size_t>(best)] = true;
    PoseMiss e = pose_error(targets[t].pose, parts[static_cast<size_t>(best)].pose, rules);
    e.type = targets[t].type;
    misses->push_back(std::move(e));
  }
}

/// 2019/2020: the maximum matching of targets to (non-faulty) parts.
int match_poses(const std::vector<orders::Product>& targets, const std::vector<TrayPart>& parts,
                const ScoreOptions& opt, std::vector<PoseMiss>* misses) {
  std::vector<std::vector<int>> adj(targets.size());
  for (size_t t = 0; t < targets.size(); ++t)
    for (size_t p = 0; p < parts.size(); ++p)
      if (part_kind(parts[p]) == product_kind(targets[t]) &&
          pose_matches(targets[t].pose, parts[p].pose, opt))
        adj[t].push_back(static_cast<int>(p));
  BipartiteMatcher m(adj, static_cast<int>(parts.size()));
  const int n = m.solve();
  if (misses) {
    std::vector<bool> target_matched(targets.size(), false), part_taken(parts.size(), false);
    for (size_t p = 0; p < parts.size(); ++p) {
      const int t = m.match_right()[p];
      if (t >= 0) target_matched[static_cast<size_t>(t)] = part_taken[p] = true;
    }
    collect_misses(targets, parts, target_matched, part_taken, opt.rules, misses);
  }
  return n;
}

/// 2017/2018 (ScoreTray): each non-faulty part in message order takes the first remaining target
/// of its kind that it fits.
int greedy_poses(const std::vector<orders::Product>& targets, const std::vector<TrayPart>& parts,
                 const ScoreOptions& opt, std::vector<PoseMiss>* misses) {
  std::vector<bool> target_matched(targets.size(), false), part_taken(parts.size(), false);
  int n = 0;
  for (size_t p = 0; p < parts.size(); ++p) {
    if (parts[p].faulty) continue;
    for (size_t t = 0; t < targets.size(); ++t) {
      if (target_matched[t] || part_kind(parts[p]) != product_kind(targets[t])) continue;
      if (!pose_matches(targets[t].pose, parts[p].pose, opt)) continue;
      target_matched[t] = part_taken[p] = true;
      ++n;
      break;
    }
  }
  if (misses) {
    for (size_t p = 0; p < parts.size(); ++p) part_taken[p] = part_taken[p] || parts[p].faulty;
    collect_misses(targets, parts, target_matched, part_taken, opt.rules, misses);
  }
  return n;
}

/// 2020's type presence: per base type, min(wanted, delivered non-faulty), colour ignored.
int colour_blind_presence(const std::vector<orders::Product>& wanted,
                          const std::vector<TrayPart>& good) {
  std::map<std::string, int> w, h;
  for (const auto& p : wanted) ++w[p.type];
  for (const auto& p : good) ++h[p.type];
  int n = 0;
  for (const auto& [type, k] : w) n += std::min(k, h.count(type) ? h.at(type) : 0);
  return n;
}

bool wrong_destination(const std::string& destination, int agv) {
  if (destination == "any") return false;
  if (destination == "agv1") return agv != 1;
  if (destination == "agv2") return agv != 2;
  return true;  // ARIAC logs "desired shipment destination invalid" and scores it as wrong
}

}  // namespace

int max_pose_matches(const std::vector<orders::Product>& targets,
                     const std::vector<TrayPart>& parts, const ScoreOptions& opt) {
  return match_poses(targets, parts, opt, nullptr);
}

std::string base_order_id(const std::string& id) {
  const auto k = id.find("_update_");
  return k == std::string::npos ? id : id.substr(0, k);
}

std::string shipment_type_name(const orders::Order& order, int k, ScoreRules rules) {
  return fmt::format("{}_{}_{}", root_id(order), rules == ScoreRules::Ariac2017 ? "kit" : "shipment",
                     k);
}

ScoredOrder scored_order(const orders::Order& order, ScoreRules rules) {
  ScoredOrder s;
  s.id = order.id;
  s.replaces = order.replaces;
  for (int k = 0; k < order.shipment_count; ++k) {
    WantedShipment w;
    w.type = shipment_type_name(order, k, rules);
    w.destination = k < static_cast<int>(order.destinations.size())
                        ? order.destinations[static_cast<size_t>(k)]
                        : std::string("any");
    w.products = order.products;
    s.shipments.push_back(std::move(w));
  }
  return s;
}

ShipmentScore undelivered_wanted(const WantedShipment& wanted, const std::string& order_id,
                                 int shipment_index, const ScoreOptions& opt) {
  ShipmentScore s;
  s.order_id = order_id;
  s.shipment_index = shipment_index;
  s.shipment_type = wanted.type;
  s.destination = wanted.destination;
  const int n = static_cast<int>(wanted.products.size());
  s.presence_max = s.bonus_max = s.pose_max = n;
  if (opt.rules == ScoreRules::Ariac2020) s.type_presence_max = n;
  s.missing = n;
  for (const auto& p : wanted.products) ++s.missing_by_type[product_kind(p)];
  return s;
}

ShipmentScore undelivered_shipment(const orders::Order& order, int shipment_index,
                                   const ScoreOptions& opt) {
  check_index(order, shipment_index);
  const ScoredOrder so = scored_order(order, opt.rules);
  return undelivered_wanted(so.shipments[static_cast<size_t>(shipment_index)], order.id,
                            shipment_index, opt);
}

ShipmentScore score_wanted(const WantedShipment& wanted, const std::string& order_id,
                           int shipment_index, const Delivery& delivery, const ScoreOptions& opt) {
  opt.validate();
  if (delivery.agv < 0 || delivery.agv > 2)
    throw std::invalid_argument(fmt::format(
        "delivery for order '{}': agv must be 1, 2 (or 0: neither tray), got {}", order_id,
        delivery.agv));
  ShipmentScore s = undelivered_wanted(wanted, order_id, shipment_index, opt);
  s.delivered = true;
  s.agv = delivery.agv;
  s.delivery_time = delivery.time;
  s.missing = 0;
  s.missing_by_type.clear();

  std::vector<TrayPart> good;
  for (const auto& p : delivery.parts) {
    if (p.faulty) {
      ++s.faulty_removed;
      ++s.faulty_by_type[part_kind(p)];
    } else {
      good.push_back(p);
    }
  }

  std::map<std::string, int> want, have;
  for (const auto& p : wanted.products) ++want[product_kind(p)];
  for (const auto& p : good) ++have[part_kind(p)];
  int presence = 0;
  for (const auto& [kind, w] : want) {
    const int h = have.count(kind) ? have.at(kind) : 0;
    presence += std::min(w, h);
    if (w > h) {
      s.missing += w - h;
      s.missing_by_type[kind] = w - h;
    }
  }
  for (const auto& [kind, h] : have) {
    const int w = want.count(kind) ? want.at(kind) : 0;
    if (h > w) {
      s.unwanted += h - w;
      s.unwanted_by_type[kind] = h - w;
    }
  }
  const int n = static_cast<int>(wanted.products.size());
  const bool greedy = is_greedy_year(opt.rules);
  // Greedy years match every tray part in message order (faulty ones are skipped inside, as in
  // ScoreTray); the others match the non-faulty parts.
  const int pose = greedy ? greedy_poses(wanted.products, delivery.parts, opt, &s.pose_misses)
                          : match_poses(wanted.products, good, opt, &s.pose_misses);
  s.misplaced = presence - pose;
  // 2017/2018: nothing missing and as many objects on the tray as wanted (faulty included);
  // 2019/2020: nothing missing, nothing unwanted, nothing faulty. The same condition, written as
  // each year's source writes it.
  const bool bonus = greedy ? s.missing == 0 && static_cast<int>(delivery.parts.size()) == n
                            : s.missing == 0 && s.unwanted == 0 && s.faulty_removed == 0;

  s.wrong_agv = !greedy && wrong_destination(s.destination, delivery.agv);
  if (!s.wrong_agv) {
    s.presence = presence;
    s.bonus = bonus ? presence : 0;
    s.pose = pose;
    if (opt.rules == ScoreRules::Ariac2020)
      s.type_presence = colour_blind_presence(wanted.products, good);
  }
  return s;
}

ShipmentScore score_shipment(const orders::Order& order, int shipment_index,
                             const Delivery& delivery, const ScoreOptions& opt) {
  check_index(order, shipment_index);
  const ScoredOrder so = scored_order(order, opt.rules);
  return score_wanted(so.shipments[static_cast<size_t>(shipment_index)], order.id,
                      shipment_index, delivery, opt);
}

namespace {

/// Sum the weighted orders into the trial; the collision rule of the year.
void finish_trial(TrialScore& trial) {
  trial.total = trial.max = 0;
  for (const auto& os : trial.orders) {
    trial.total += os.weighted();
    trial.max += os.weighted_max();
  }
  if (!trial.arm_collision) return;
  if (is_greedy_year(trial.rules))
    trial.warnings.push_back(fmt::format(
        "arm collision ignored: the {} rules have none (the cell had one arm)",
        to_string(trial.rules)));
  else
    trial.total = 0;
}

}  // namespace

namespace {

/// One order of a game: its latest version and when that version started.
struct GameOrder {
  std::string id;      ///< the id it started with (ARIAC keys orders by it)
  ScoredOrder order;   ///< latest version
  double start = 0.0;  ///< latest update's time, else the start's
  int priority = 1;
};

std::string submission_label(const Delivery& d, size_t i) {
  return fmt::format("submission {} ('{}', agv{}, t={:.3f})", i, d.shipment_type, d.agv, d.time);
}

/// ARIAC 2019/2020: orders and updates by NotifyOrderStarted / NotifyOrderUpdated, then every
/// wanted shipment takes the first submission of its type at or after its order's start.
TrialScore score_game_2019(const std::vector<OrderEvent>& events,
                           const std::vector<Delivery>& subs, const ScoreOptions& opt,
                           TrialScore trial) {
  std::vector<GameOrder> orders;
  auto find = [&](const std::string& id) {
    return std::find_if(orders.begin(), orders.end(), [&](const GameOrder& g) { return g.id == id; });
  };
  for (const auto& ev : events) {
    if (ev.order.replaces.empty()) {
      const int priority = orders.empty() ? opt.first_order_weight : opt.later_order_weight;
      GameOrder g{ev.order.id, ev.order, ev.time, priority};
      if (auto it = find(ev.order.id); it != orders.end()) {
        trial.warnings.push_back(fmt::format("order '{}' started twice; the later replaces it",
                                             ev.order.id));
        *it = std::move(g);
      } else {
        orders.push_back(std::move(g));
      }
      continue;
    }
    if (find(ev.order.id) != orders.end()) {  // AriacScorer::NotifyOrderUpdated
      trial.warnings.push_back(fmt::format(
          "update of '{}' carries the id of a started order '{}'; ignored", ev.order.replaces,
          ev.order.id));
      continue;
    }
    auto it = find(base_order_id(ev.order.replaces));
    if (it == orders.end()) {
      trial.warnings.push_back(fmt::format("update '{}' of an order never started ('{}'); ignored",
                                           ev.order.id, ev.order.replaces));
      continue;
    }
    it->order = ev.order;
    it->start = ev.time;
  }

  std::vector<bool> used(subs.size(), false);
  for (const GameOrder& g : orders) {
    OrderScore os;
    os.id = g.order.id;
    os.weight = g.priority;
    os.start_time = g.start;
    double last = g.start;
    for (size_t k = 0; k < g.order.shipments.size(); ++k) {
      const WantedShipment& w = g.order.shipments[k];
      const Delivery* hit = nullptr;
      for (size_t i = 0; i < subs.size(); ++i) {
        if (subs[i].shipment_type != w.type) continue;
        if (subs[i].time < g.start) {
          if (!used[i])
            trial.warnings.push_back(fmt::format("{} ignored: made before '{}' started at {:.3f}",
                                                 submission_label(subs[i], i), g.order.id,
                                                 g.start));
          used[i] = true;  // reported once
          continue;
        }
        if (hit) {
          if (!used[i])
            trial.warnings.push_back(fmt::format("{} ignored: '{}' was already submitted",
                                                 submission_label(subs[i], i), w.type));
          used[i] = true;
          continue;
        }
        hit = &subs[i];
        used[i] = true;
      }
      os.shipments.push_back(hit ? score_wanted(w, g.order.id, static_cast<int>(k), *hit, opt)
                                 : undelivered_wanted(w, g.order.id, static_cast<int>(k), opt));
      if (hit) last = std::max(last, hit->time);
    }
    if (os.all_submitted()) os.time_taken = last - g.start;
    trial.orders.push_back(std::move(os));
  }
  for (size_t i = 0; i < subs.size(); ++i)
    if (!used[i])
      trial.warnings.push_back(fmt::format("{} ignored: no order has that shipment type",
                                           submission_label(subs[i], i)));
  return trial;
}

/// ARIAC 2017/2018: each submission, in turn, counts for the first order in progress (started by
/// then, updates applied by then) with its shipment type; the first submission of a type per
/// order counts.
TrialScore score_game_greedy(const std::vector<OrderEvent>& events,
                             const std::vector<Delivery>& subs, const ScoreOptions& opt,
                             TrialScore trial) {
  struct Slot {
    GameOrder g;
    std::vector<std::optional<ShipmentScore>> scored;  ///< by shipment index
  };
  std::vector<Slot> slots;
  size_t next_event = 0;
  auto announce_until = [&](double t) {
    for (; next_event < events.size() && events[next_event].time <= t; ++next_event) {
      const OrderEvent& ev = events[next_event];
      const std::string root = base_order_id(ev.order.replaces.empty() ? ev.order.id : ev.order.replaces);
      auto it = std::find_if(slots.begin(), slots.end(),
                             [&](const Slot& s) { return s.g.id == root; });
      if (it == slots.end()) {
        slots.push_back({GameOrder{root, ev.order, ev.time, 1}, {}});
        it = slots.end() - 1;
      } else {
        it->g.order = ev.order;  // UpdateOrder: what was submitted stays as scored
        it->g.start = ev.time;
      }
      it->scored.resize(std::max(it->scored.size(), it->g.order.shipments.size()));
    }
  };
  for (size_t i = 0; i < subs.size(); ++i) {
    announce_until(subs[i].time);
    bool counted = false;
    for (Slot& s : slots) {
      const auto& sh = s.g.order.shipments;
      auto w = std::find_if(sh.begin(), sh.end(),
                            [&](const WantedShipment& x) { return x.type == subs[i].shipment_type; });
      if (w == sh.end()) continue;
      const auto k = static_cast<size_t>(w - sh.begin());
      if (s.scored[k]) {
        trial.warnings.push_back(fmt::format("{} ignored: '{}' was already submitted",
                                             submission_label(subs[i], i), w->type));
      } else {
        s.scored[k] = score_wanted(*w, s.g.order.id, static_cast<int>(k), subs[i], opt);
      }
      counted = true;
      break;
    }
    if (!counted)
      trial.warnings.push_back(fmt::format("{} ignored: no order in progress has that type",
                                           submission_label(subs[i], i)));
  }
  announce_until(std::numeric_limits<double>::infinity());
  for (const Slot& s : slots) {
    OrderScore os;
    os.id = s.g.order.id;
    os.weight = 1;
    os.start_time = s.g.start;
    double last = s.g.start;
    for (size_t k = 0; k < s.g.order.shipments.size(); ++k) {
      if (k < s.scored.size() && s.scored[k]) {
        os.shipments.push_back(*s.scored[k]);
        last = std::max(last, s.scored[k]->delivery_time);
      } else {
        os.shipments.push_back(
            undelivered_wanted(s.g.order.shipments[k], s.g.order.id, static_cast<int>(k), opt));
      }
    }
    if (os.all_submitted()) os.time_taken = last - s.g.start;
    trial.orders.push_back(std::move(os));
  }
  return trial;
}

}  // namespace

TrialScore score_game(const std::vector<OrderEvent>& orders,
                      const std::vector<Delivery>& submissions, bool arm_collision,
                      const ScoreOptions& opt) {
  opt.validate();
  TrialScore trial;
  trial.arm_collision = arm_collision;
  trial.rules = opt.rules;
  trial = is_greedy_year(opt.rules) ? score_game_greedy(orders, submissions, opt, std::move(trial))
                                    : score_game_2019(orders, submissions, opt, std::move(trial));
  finish_trial(trial);
  return trial;
}

nlohmann::json to_json(const ShipmentScore& s) {
  nlohmann::json misses = nlohmann::json::array();
  for (const auto& m : s.pose_misses)
    misses.push_back({{"type", m.type},
                      {"target", {m.target.x(), m.target.y(), m.target.z()}},
                      {"part", {m.part.x(), m.part.y(), m.part.z()}},
                      {"xy_error", m.xy_error},
                      {"yaw_error", m.yaw_error},
                      {"tilt_error", m.tilt_error},
                      {"quaternion_dot", m.dot}});
  return nlohmann::json{
      {"order_id", s.order_id},
      {"shipment_index", s.shipment_index},
      {"shipment_type", s.shipment_type},
      {"destination", s.destination},
      {"delivered", s.delivered},
      {"agv", s.agv},
      {"delivery_time", s.delivery_time},
      {"presence", s.presence},
      {"presence_max", s.presence_max},
      {"bonus", s.bonus},
      {"bonus_max", s.bonus_max},
      {"pose", s.pose},
      {"pose_max", s.pose_max},
      {"type_presence", s.type_presence},
      {"type_presence_max", s.type_presence_max},
      {"wrong_agv", s.wrong_agv},
      {"faulty_removed", s.faulty_removed},
      {"missing", s.missing},
      {"unwanted", s.unwanted},
      {"misplaced", s.misplaced},
      {"pose_misses", misses},
      {"missing_by_type", s.missing_by_type},
      {"unwanted_by_type", s.unwanted_by_type},
      {"faulty_by_type", s.faulty_by_type},
      {"total", s.total()},
      {"max", s.max()},
      {"complete", s.complete()},
  };
}

ShipmentScore shipment_score_from_json(const nlohmann::json& j) {
  ShipmentScore s;
  try {
    s.order_id = j.value("order_id", std::string());
    s.shipment_index = value_int(j, "shipment_index", 0);
    s.shipment_type = j.value("shipment_type", std::string());
    s.destination = j.value("destination", std::string());
    s.delivered = j.value("delivered", false);
    s.agv = value_int(j, "agv", 0);
    s.delivery_time = j.value("delivery_time", 0.0);
    for (auto [field, key] : {std::pair{&s.presence, "presence"}, {&s.presence_max, "presence_max"},
                              {&s.bonus, "bonus"}, {&s.bonus_max, "bonus_max"},
                              {&s.pose, "pose"}, {&s.pose_max, "pose_max"},
                              {&s.type_presence, "type_presence"},
                              {&s.type_presence_max, "type_presence_max"},
                              {&s.faulty_removed, "faulty_removed"}, {&s.missing, "missing"},
                              {&s.unwanted, "unwanted"}, {&s.misplaced, "misplaced"}})
      *field = value_int(j, key, 0);
    s.wrong_agv = j.value("wrong_agv", false);
    for (auto [field, key] : {std::pair{&s.missing_by_type, "missing_by_type"},
                              {&s.unwanted_by_type, "unwanted_by_type"},
                              {&s.faulty_by_type, "faulty_by_type"}})
      if (const auto it = j.find(key); it != j.end()) *field = json_int_map(*it);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("shipment score JSON: ") + e.what());
  } catch (const std::invalid_argument& e) {  // value_int, json_int_map
    throw std::invalid_argument(std::string("shipment score JSON: ") + e.what());
  }
  return s;
}

nlohmann::json to_json(const OrderScore& s) {
  nlohmann::json sh = nlohmann::json::array();
  for (const auto& x : s.shipments) sh.push_back(to_json(x));
  return nlohmann::json{{"id", s.id},
                        {"weight", s.weight},
                        {"raw", s.raw()},
                        {"raw_max", s.raw_max()},
                        {"weighted", s.weighted()},
                        {"weighted_max", s.weighted_max()},
                        {"start_time", s.start_time},
                        {"time_taken", s.time_taken},
                        {"all_submitted", s.all_submitted()},
                        {"shipments", sh}};
}

nlohmann::json to_json(const TrialScore& s) {
  nlohmann::json o = nlohmann::json::array();
  for (const auto& x : s.orders) o.push_back(to_json(x));
  return nlohmann::json{{"total", s.total},
                        {"max", s.max},
                        {"arm_collision", s.arm_collision},
                        {"complete", s.complete()},
                        {"scoring_rules", to_string(s.rules)},
                        {"warnings", s.warnings},
                        {"orders", o}};
}

}  // namespace raekit::metrics
