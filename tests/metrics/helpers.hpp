#pragma once
// Builders shared by the metrics tests.
#include <algorithm>
#include <string>
#include <vector>

#include "raekit/metrics/scorer.hpp"

namespace raekit::metrics::testing {

inline Pose pose_xy_yaw(double x, double y, double yaw, double roll = 0.0, double pitch = 0.0) {
  Pose p;
  p.xyz = {x, y, 0.0};
  p.rpy = {roll, pitch, yaw};
  return p;
}

inline orders::Product product(const std::string& type, const Pose& pose,
                               const std::string& name = "part") {
  orders::Product p;
  p.name = name;
  p.type = type;
  p.pose = pose;
  return p;
}

inline TrayPart on_tray(const std::string& type, const Pose& pose, bool faulty = false) {
  return TrayPart{type, pose, faulty};
}

/// order_0: a gear at (0.1, 0.1, yaw 0), a piston rod at (-0.1, 0.1, yaw 1.0), a gasket at
/// (0, -0.1, yaw -0.5); `k` shipments to `dest`.
inline orders::Order three_part_order(const std::string& id = "order_0", int k = 1,
                                      const std::string& dest = "any") {
  orders::Order o;
  o.id = id;
  o.shipment_count = k;
  o.destinations.assign(static_cast<size_t>(k), dest);
  o.products = {product("gear_part", pose_xy_yaw(0.1, 0.1, 0.0), "part_0"),
                product("piston_rod_part", pose_xy_yaw(-0.1, 0.1, 1.0), "part_1"),
                product("gasket_part", pose_xy_yaw(0.0, -0.1, -0.5), "part_2")};
  return o;
}

/// A tray with exactly the products of `o`, each on its target pose.
inline Delivery perfect_delivery(const orders::Order& o, int agv = 1, double time = 10.0) {
  Delivery d;
  d.agv = agv;
  d.time = time;
  for (const auto& p : o.products) d.parts.push_back(on_tray(p.type, p.pose));
  return d;
}

/// score_game over `orders` started in turn (order i at time i; updates need `replaces`), where
/// subs[i][k] is submitted as shipment k of orders[i] (at its own time, at least the start).
inline TrialScore game(const std::vector<orders::Order>& orders,
                       const std::vector<std::vector<Delivery>>& subs, bool arm_collision = false,
                       const ScoreOptions& opt = {}) {
  std::vector<OrderEvent> events;
  std::vector<Delivery> all;
  for (std::size_t i = 0; i < orders.size(); ++i)
    events.push_back({double(i), scored_order(orders[i], opt.rules)});
  for (std::size_t i = 0; i < subs.size() && i < orders.size(); ++i)
    for (std::size_t k = 0; k < subs[i].size(); ++k) {
      Delivery d = subs[i][k];
      d.shipment_type = shipment_type_name(orders[i], int(k), opt.rules);
      d.time = std::max(d.time, double(i));
      all.push_back(std::move(d));
    }
  return score_game(events, all, arm_collision, opt);
}

}  // namespace raekit::metrics::testing
