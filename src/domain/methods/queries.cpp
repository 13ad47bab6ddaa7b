// Queries over the belief that the methods share (declared in raekit/domain/methods.hpp):
// reach, what can be fetched, the hand-off spot, AGVs, the discard area.
#include <algorithm>
#include <cmath>
#include <utility>

#include "common.hpp"
#include "raekit/domain/reach.hpp"

namespace raekit::domain {

using methods::top_of;
namespace L = sim::layout;

Eigen::Vector3d slot_target(const Kit& kit, int k) {
  const int agv = kit.agv ? kit.agv : 1;
  return L::tray_origin(agv) + kit.slots.at(k).product.pose.xyz;
}

namespace {

/// The y gap between the bins and arm `arm`'s AGV tray (absolute values; from the layout).
std::pair<double, double> discard_gap(int arm) {
  double bins = 0.0;
  for (double y : L::kBinY) bins = std::max(bins, std::abs(y) + L::kBinSize / 2);
  return {bins, std::abs(L::kAgvY[arm - 1]) - L::kTraySizeY / 2};
}

}  // namespace

Eigen::Vector3d methods::throw_spot(int arm) {
  const auto [lo, hi] = discard_gap(arm);
  return {L::kBinX + 0.1, (arm == 1 ? 1 : -1) * (lo + hi) / 2, 1.2};
}

Eigen::Vector3d discard_transit_end(int arm) {
  const auto [lo, hi] = discard_gap(arm);
  return {L::kBinX - 0.1, (arm == 1 ? 1 : -1) * (lo + hi) / 2, 1.2};
}

bool over_discard_area(int arm, const Eigen::Vector3d& tcp) {
  const auto [lo, hi] = discard_gap(arm);
  const double y = (arm == 1 ? 1 : -1) * tcp.y();
  // Margins: the part keeps some of the arm's speed while it falls.
  return y > lo + 0.15 && y < hi - 0.15 && tcp.x() > L::kBinX - L::kBinSize / 2 &&
         tcp.x() < L::kBinX + L::kBinSize / 2 && tcp.z() > L::kTrayZ + 0.2;
}

bool arm_reaches_part(const Belief& b, int arm, const BeliefPart& p, const MethodOptions& o) {
  Eigen::Vector3d x = b.predicted(p);
  x.z() += top_of(p.type);
  if (p.where == Where::Belt) {
    const BeltReach r = belt_reach(arm);
    // It must come into reach (or be in it) with time to spare for the arm.
    const double y_int = belt_intercept_y(b, arm, p, o);
    return r.lo < r.hi && y_int >= r.lo + 0.1 && x.y() > r.lo + 0.3;
  }
  return can_reach(arm, x, o.pregrasp);
}

bool arm_reaches_slot(int arm, int agv, const Kit& kit, int k) {
  Eigen::Vector3d x = L::tray_origin(agv) + kit.slots.at(k).product.pose.xyz;
  x.z() += top_of(kit.slots.at(k).product.type);
  return can_reach(arm, x, 0.12);
}

std::vector<int> fetchable(const Belief& b, int arm, const std::string& type,
                           const MethodOptions& o) {
  std::vector<int> out;
  for (const auto& p : b.parts()) {
    if (p.type != type || p.faulty || p.reserved || p.left) continue;
    const bool stray_on_tray = p.where == Where::Tray && !p.ours;
    if (p.where != Where::Bin && p.where != Where::Belt && !stray_on_tray) continue;
    if (arm_reaches_part(b, arm, p, o)) out.push_back(p.id);
  }
  return out;
}

std::vector<int> belt_fetchable(const Belief& b, int arm, const std::string& type,
                                const MethodOptions& o) {
  std::vector<int> out;
  for (int id : fetchable(b, arm, type, o))
    if (b.find(id)->where == Where::Belt) out.push_back(id);
  return out;
}

double belt_intercept_y(const Belief& b, int arm, const BeliefPart& p, const MethodOptions& o) {
  return std::min(b.predicted(p).y() - b.options().belt_speed * o.belt_lead,
                  belt_reach(arm).hi - 0.1);
}

bool belt_expects(const Belief& b, const std::string& type, const MethodOptions& o) {
  for (const ExpectedArrival& a : b.belt_prior(b.time(), b.time() + o.await_belt_within))
    if (a.type == type) return true;
  return false;
}

bool belt_awaitable(const Belief& b, int arm, const std::string& type, const MethodOptions& o) {
  const BeltReach r = belt_reach(arm);
  if (!(r.lo < r.hi) || !belt_fetchable(b, arm, type, o).empty()) return false;
  return belt_expects(b, type, o);
}

bool handoff_spot(const Belief& b, Eigen::Vector3d* spot) {
  for (int bin : {4, 3}) {
    for (double dx : {0.0, -0.15, 0.15}) {
      for (double dy : {0.0, -0.15, 0.15}) {
        const Eigen::Vector3d p(L::kBinX + dx, L::kBinY[bin - 1] + dy, L::kBinFloorZ);
        bool free = true;
        for (const auto& q : b.parts()) {
          if (q.where == Where::Held) continue;
          if ((b.predicted(q) - p).head<2>().norm() < 0.14) free = false;
        }
        if (!free) continue;
        const Eigen::Vector3d top = p + Eigen::Vector3d(0, 0, 0.08);
        if (can_reach(1, top, 0.12) && can_reach(2, top, 0.12)) {
          if (spot) *spot = p;
          return true;
        }
      }
    }
  }
  return false;
}

int handoff_part(const Belief& b, const Eigen::Vector3d& spot, const std::string& type) {
  int best = 0;
  double best_d = 0.10;
  for (const auto& p : b.parts()) {
    if (p.where != Where::Bin || p.type != type) continue;
    const double d = (p.pose.xyz - spot).head<2>().norm();
    if (d < best_d) {
      best_d = d;
      best = p.id;
    }
  }
  return best;
}

std::vector<int> allowed_agvs(const std::string& destination) {
  if (destination == "agv1") return {1};
  if (destination == "agv2") return {2};
  return {1, 2};
}

bool agv_free(const Belief& b, int agv, const Kit& kit) {
  for (const auto& k : b.kits) {
    if (&k == &kit || k.cancelled || k.finished || k.delivered) continue;
    if (k.order == kit.order && k.shipment == kit.shipment) continue;
    if (k.agv == agv) return false;
  }
  return true;
}

std::vector<int> unwanted_on_tray(const Belief& b, const Kit& kit) {
  std::vector<int> out;
  if (!kit.agv) return out;
  for (int id : b.on_tray(kit.agv)) {
    const BeliefPart* p = b.find(id);
    if (p->left) continue;  // a discard of it failed with every arm (m_leave_on_tray)
    bool fills = false;
    for (const auto& s : kit.slots)
      if (s.state == SlotState::Placed && s.part == id) fills = true;
    if (p->faulty || !fills) out.push_back(id);
  }
  return out;
}

}  // namespace raekit::domain
