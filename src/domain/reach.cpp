#include "raekit/domain/reach.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "raekit/motion/kinematics.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::domain {

namespace {

bool solve(int arm, const Eigen::Vector3d& p) {
  static const motion::ArmKinematics kin[2] = {motion::ArmKinematics(0), motion::ArmKinematics(1)};
  const auto& k = kin[arm - 1];
  return k.solve_ik(motion::top_down_tcp_pose(p, 0.0), k.home()).ok();
}

}  // namespace

bool can_reach(int arm, const Eigen::Vector3d& point, double above) {
  static std::mutex mu;
  static std::map<std::tuple<int, long, long, long, long>, bool> cache;
  const auto key = std::make_tuple(arm, std::lround(point.x() * 100), std::lround(point.y() * 100),
                                   std::lround(point.z() * 100), std::lround(above * 100));
  {
    std::lock_guard<std::mutex> lock(mu);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  // The grasp itself (cup face a little above the part's origin) and the pre-grasp above it.
  const bool ok = solve(arm, point) && solve(arm, point + Eigen::Vector3d(0, 0, above));
  std::lock_guard<std::mutex> lock(mu);
  cache[key] = ok;
  return ok;
}

namespace {

/// How far along y the TCP may be from the carriage for a belt pick (see scan_belt_reach).
constexpr double kBeltLean = 0.35;

BeltReach scan_belt_reach(int arm) {
  namespace L = sim::layout;
  BeltReach r;
  for (double y = -3.5; y <= 3.5; y += 0.05) {
    if (can_reach(arm, {L::kBeltX, y, L::kBeltTopZ + 0.02})) {
      r.lo = std::min(r.lo, y);
      r.hi = std::max(r.hi, y);
    }
  }
  if (r.lo > r.hi) return BeltReach{};
  // Where the IK just reaches, the arm is stretched out flat: its forearm sweeps a few cm over
  // the belt and hits the other parts riding on it (ARIAC qual_b_1, seed 1: arm2 sent to catch
  // pulleys at y 1.05, 0.79 m beyond its rail end, touched a pulley with link3 on five picks and
  // then could not move out of the contact). So the span is cut to the rail's ends plus a lean
  // (the TCP at most kBeltLean along y from the carriage): the cup reaches down from above.
  const double base = L::kArmBaseY[arm - 1];
  r.lo = std::max(r.lo, base - L::kRailTravel - kBeltLean);
  r.hi = std::min(r.hi, base + L::kRailTravel + kBeltLean);
  return r;
}

}  // namespace

BeltReach belt_reach(int arm) {
  // Fixed kinematics and layout: scanned once per arm (it is asked for on every belt part's
  // reach check and every m_await_belt / m_direct applicability test).
  static const BeltReach reach[2] = {scan_belt_reach(1), scan_belt_reach(2)};
  return reach[arm - 1];
}

}  // namespace raekit::domain
