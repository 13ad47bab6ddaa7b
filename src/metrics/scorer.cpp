#include "raekit/metrics/scorer.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>

namespace raekit::metrics {

namespace {

/// "order_0_update_1" -> "order_0" (ARIAC's naming of updates).
std::string base_id(const std::string& id) {
  const auto k = id.find("_update_");
  return k == std::string::npos ? id : id.substr(0, k);
}

std::string root_id(const orders::Order& o) {
  return base_id(o.replaces.empty() ? o.id : o.replaces);
}

std::string destination_of(const orders::Order& order, int shipment_index) {
  if (shipment_index < 0 || shipment_index >= order.shipment_count)
    throw std::invalid_argument(fmt::format("order '{}': shipment index {} out of [0, {})",
                                            order.id, shipment_index, order.shipment_count));
  const std::string d = shipment_index < static_cast<int>(order.destinations.size())
                            ? order.destinations[static_cast<size_t>(shipment_index)]
                            : std::string("any");
  if (d != "agv1" && d != "agv2" && d != "any")
    throw std::invalid_argument(
        fmt::format("order '{}': unknown destination '{}' (agv1, agv2 or any)", order.id, d));
  return d;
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

void ScoreOptions::validate() const {
  if (!(xy_tolerance > 0.0)) throw std::invalid_argument("score: xy_tolerance must be > 0");
  if (!(yaw_tolerance > 0.0)) throw std::invalid_argument("score: yaw_tolerance must be > 0");
  if (!(tilt_tolerance > 0.0) || !(tilt_tolerance < M_PI / 2))
    throw std::invalid_argument("score: tilt_tolerance must be in (0, pi/2)");
  if (first_order_weight < 1 || later_order_weight < 1)
    throw std::invalid_argument("score: order weights must be >= 1");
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

bool TrialScore::complete() const {
  if (arm_collision) return false;
  for (const auto& o : orders)
    for (const auto& s : o.shipments)
      if (!s.complete()) return false;
  return true;
}

PoseMiss pose_error(const Pose& target, const Pose& part) {
  PoseMiss m;
  m.target = target.xyz;
  m.part = part.xyz;
  m.xy_error = (part.xyz - target.xyz).head<2>().norm();
  const Eigen::Matrix3d Rt = target.rotation();
  const Eigen::Matrix3d Rp = part.rotation();
  // Tilt: the angle between the z axes (a flipped target needs a flipped part, and vice versa).
  m.tilt_error = std::acos(std::clamp(Rt.col(2).dot(Rp.col(2)), -1.0, 1.0));
  // Yaw: the twist of the relative rotation (target frame) about the target's z axis.
  const Eigen::Quaterniond q(Rt.transpose() * Rp);
  m.yaw_error = wrap_angle(2.0 * std::atan2(q.z(), q.w()));
  return m;
}

bool pose_matches(const Pose& target, const Pose& part, const ScoreOptions& opt) {
  const PoseMiss e = pose_error(target, part);
  return e.xy_error <= opt.xy_tolerance && e.tilt_error <= opt.tilt_tolerance &&
         std::abs(e.yaw_error) <= opt.yaw_tolerance;
}

namespace {

/// The maximum matching of targets to parts; `misses` gets the unmatched targets' nearest
/// unmatched part of their type, when there is one.
int match_poses(const std::vector<orders::Product>& targets, const std::vector<TrayPart>& parts,
                const ScoreOptions& opt, std::vector<PoseMiss>* misses) {
  std::vector<std::vector<int>> adj(targets.size());
  for (size_t t = 0; t < targets.size(); ++t)
    for (size_t p = 0; p < parts.size(); ++p)
      if (parts[p].type == targets[t].type && pose_matches(targets[t].pose, parts[p].pose, opt))
        adj[t].push_back(static_cast<int>(p));
  BipartiteMatcher m(adj, static_cast<int>(parts.size()));
  const int n = m.solve();
  if (misses) {
    std::vector<bool> target_matched(targets.size(), false);
    for (int t : m.match_right())
      if (t >= 0) target_matched[static_cast<size_t>(t)] = true;
    std::vector<bool> part_taken(parts.size(), false);
    for (size_t p = 0; p < parts.size(); ++p) part_taken[p] = m.match_right()[p] >= 0;
    for (size_t t = 0; t < targets.size(); ++t) {
      if (target_matched[t]) continue;
      int best = -1;
      double best_d = 0.0;
      for (size_t p = 0; p < parts.size(); ++p) {
        if (part_taken[p] || parts[p].type != targets[t].type) continue;
        const double d = (parts[p].pose.xyz - targets[t].pose.xyz).head<2>().norm();
        if (best < 0 || d < best_d) best = static_cast<int>(p), best_d = d;
      }
      if (best < 0) continue;  // missing, not misplaced
      part_taken[static_cast<size_t>(best)] = true;
      PoseMiss e = pose_error(targets[t].pose, parts[static_cast<size_t>(best)].pose);
      e.type = targets[t].type;
      misses->push_back(std::move(e));
    }
  }
  return n;
}

}  // namespace

int max_pose_matches(const std::vector<orders::Product>& targets,
                     const std::vector<TrayPart>& parts, const ScoreOptions& opt) {
  return match_poses(targets, parts, opt, nullptr);
}

ShipmentScore undelivered_shipment(const orders::Order& order, int shipment_index) {
  ShipmentScore s;
  s.order_id = order.id;
  s.shipment_index = shipment_index;
  s.destination = destination_of(order, shipment_index);
  const int n = static_cast<int>(order.products.size());
  s.presence_max = s.bonus_max = s.pose_max = n;
  s.missing = n;
  for (const auto& p : order.products) ++s.missing_by_type[p.type];
  return s;
}

ShipmentScore score_shipment(const orders::Order& order, int shipment_index,
                             const Delivery& delivery, const ScoreOptions& opt) {
  opt.validate();
  if (delivery.agv != 1 && delivery.agv != 2)
    throw std::invalid_argument(fmt::format("delivery for order '{}': agv must be 1 or 2, got {}",
                                            order.id, delivery.agv));
  ShipmentScore s = undelivered_shipment(order, shipment_index);
  s.delivered = true;
  s.agv = delivery.agv;
  s.delivery_time = delivery.time;
  s.missing = 0;
  s.missing_by_type.clear();

  // Faulty parts are removed first.
  std::vector<TrayPart> good;
  for (const auto& p : delivery.parts) {
    if (p.faulty) {
      ++s.faulty_removed;
      ++s.faulty_by_type[p.type];
    } else {
      good.push_back(p);
    }
  }

  std::map<std::string, int> wanted, have;
  for (const auto& p : order.products) ++wanted[p.type];
  for (const auto& p : good) ++have[p.type];
  int presence = 0;
  for (const auto& [type, w] : wanted) {
    const int h = have.count(type) ? have.at(type) : 0;
    presence += std::min(w, h);
    if (w > h) {
      s.missing += w - h;
      s.missing_by_type[type] = w - h;
    }
  }
  for (const auto& [type, h] : have) {
    const int w = wanted.count(type) ? wanted.at(type) : 0;
    if (h > w) {
      s.unwanted += h - w;
      s.unwanted_by_type[type] = h - w;
    }
  }
  const int pose = match_poses(order.products, good, opt, &s.pose_misses);
  s.misplaced = presence - pose;

  s.wrong_agv = (s.destination == "agv1" && delivery.agv != 1) ||
                (s.destination == "agv2" && delivery.agv != 2);
  if (!s.wrong_agv) {
    s.presence = presence;
    s.bonus = (s.missing == 0 && s.unwanted == 0 && s.faulty_removed == 0) ? s.bonus_max : 0;
    s.pose = pose;
  }
  return s;
}

std::vector<int> order_weights(const std::vector<orders::Order>& active_orders,
                               const ScoreOptions& opt) {
  std::vector<int> w;
  if (active_orders.empty()) return w;
  const std::string first = root_id(active_orders.front());
  for (const auto& o : active_orders)
    w.push_back(root_id(o) == first ? opt.first_order_weight : opt.later_order_weight);
  return w;
}

std::vector<orders::Order> apply_updates(const std::vector<orders::Order>& announced) {
  std::vector<orders::Order> active;
  for (const auto& o : announced) {
    auto it = std::find_if(active.begin(), active.end(), [&](const orders::Order& a) {
      return root_id(a) == root_id(o);
    });
    if (it != active.end())
      *it = o;
    else
      active.push_back(o);
  }
  return active;
}

TrialScore score_trial(const std::vector<orders::Order>& active_orders,
                       const std::vector<std::vector<Delivery>>& deliveries_per_order,
                       bool arm_collision, const ScoreOptions& opt) {
  opt.validate();
  if (deliveries_per_order.size() > active_orders.size())
    throw std::invalid_argument(fmt::format("score_trial: deliveries for {} orders, only {} active",
                                            deliveries_per_order.size(), active_orders.size()));
  std::set<std::string> roots;
  for (const auto& o : active_orders)
    if (!roots.insert(root_id(o)).second)
      throw std::invalid_argument(fmt::format(
          "score_trial: order '{}' and another active order are versions of '{}' (apply_updates)",
          o.id, root_id(o)));

  TrialScore trial;
  trial.arm_collision = arm_collision;
  const std::vector<int> weights = order_weights(active_orders, opt);
  for (size_t i = 0; i < active_orders.size(); ++i) {
    const orders::Order& order = active_orders[i];
    OrderScore os;
    os.id = order.id;
    os.weight = weights[i];
    const int k = order.shipment_count;
    std::vector<const Delivery*> assigned(static_cast<size_t>(std::max(k, 0)), nullptr);
    if (i < deliveries_per_order.size()) {
      const auto& dels = deliveries_per_order[i];
      std::vector<size_t> idx(dels.size());
      std::iota(idx.begin(), idx.end(), 0);
      std::stable_sort(idx.begin(), idx.end(),
                       [&](size_t a, size_t b) { return dels[a].time < dels[b].time; });
      auto ignore = [&](size_t d, const std::string& why) {
        trial.warnings.push_back(
            fmt::format("order '{}': delivery {} (agv{}, t={:.2f}) ignored: {}", order.id, d,
                        dels[d].agv, dels[d].time, why));
      };
      // Explicit claims first (in time order), then the rest take the lowest free shipment.
      for (size_t d : idx) {
        const int sh = dels[d].shipment;
        if (sh < 0) continue;
        if (sh >= k)
          ignore(d, fmt::format("shipment {} out of [0, {})", sh, k));
        else if (assigned[static_cast<size_t>(sh)])
          ignore(d, fmt::format("shipment {} was already delivered", sh));
        else
          assigned[static_cast<size_t>(sh)] = &dels[d];
      }
      for (size_t d : idx) {
        if (dels[d].shipment >= 0) continue;
        auto free = std::find(assigned.begin(), assigned.end(), nullptr);
        if (free == assigned.end())
          ignore(d, fmt::format("all {} shipments already delivered", k));
        else
          *free = &dels[d];
      }
    }
    for (int s = 0; s < k; ++s) {
      const Delivery* d = assigned[static_cast<size_t>(s)];
      os.shipments.push_back(d ? score_shipment(order, s, *d, opt)
                               : undelivered_shipment(order, s));
    }
    trial.total += os.weighted();
    trial.max += os.weighted_max();
    trial.orders.push_back(std::move(os));
  }
  if (arm_collision) trial.total = 0;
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
                      {"tilt_error", m.tilt_error}});
  return nlohmann::json{
      {"order_id", s.order_id},
      {"shipment_index", s.shipment_index},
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

nlohmann::json to_json(const OrderScore& s) {
  nlohmann::json sh = nlohmann::json::array();
  for (const auto& x : s.shipments) sh.push_back(to_json(x));
  return nlohmann::json{{"id", s.id},
                        {"weight", s.weight},
                        {"raw", s.raw()},
                        {"raw_max", s.raw_max()},
                        {"weighted", s.weighted()},
                        {"weighted_max", s.weighted_max()},
                        {"shipments", sh}};
}

nlohmann::json to_json(const TrialScore& s) {
  nlohmann::json o = nlohmann::json::array();
  for (const auto& x : s.orders) o.push_back(to_json(x));
  return nlohmann::json{{"total", s.total},       {"max", s.max},
                        {"arm_collision", s.arm_collision}, {"complete", s.complete()},
                        {"warnings", s.warnings}, {"orders", o}};
}

}  // namespace raekit::metrics
