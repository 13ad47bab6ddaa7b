// Queries over the belief that the methods share (declared in raekit/domain/methods.hpp):
// reach, what can be fetched, the hand-off spot, AGVs, the discard area.
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "common.hpp"
#include "raekit/domain/reach.hpp"
#include "raekit/sim/footprint.hpp"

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

bool belt_expects_within(const Belief& b, const std::string& type, double within) {
  for (const ExpectedArrival& a : b.belt_prior(b.time(), b.time() + within))
    if (a.type == type) return true;
  return false;
}

bool belt_expects(const Belief& b, const std::string& type, const MethodOptions& o) {
  return belt_expects_within(b, type, o.await_belt_within);
}

bool belt_awaitable(const Belief& b, int arm, const std::string& type, const MethodOptions& o) {
  const BeltReach r = belt_reach(arm);
  if (!(r.lo < r.hi) || !belt_fetchable(b, arm, type, o).empty()) return false;
  return belt_expects(b, type, o);
}

namespace {

/// What a part put down at a hand-off spot may cover: its footprint turned any way (the cup
/// releases it at whatever yaw it holds it), i.e. the disc around its footprint.
sim::Footprint put_down_cover(const std::string& type) {
  const sim::Footprint f = sim::footprint(type);
  return f.disc() ? f : sim::Footprint{std::hypot(f.hx, f.hy), 0, 0};
}

}  // namespace

bool handoff_spot(const Belief& b, const std::string& type, Eigen::Vector3d* spot) {
  const sim::Footprint cover = put_down_cover(type);
  // Candidate points every 1.25 cm over bins 4 and 3, the part's edge at least kWall from the
  // walls (the held part and the wrist clear them: a gear 1 cm from a wall and a disk 5 cm from
  // the wall on the arms' side were "unreachable: all IK solutions in collision", ARIAC qual_b_1
  // and sample_interruption2). A candidate's clearance is its gap to the nearest believed part not held,
  // counted up to kEnough (wider is no better); the widest wins, then bin 4 before bin 3, then
  // the nearest its bin's centre. Taking the widest (not the first wide enough) keeps the
  // choice stable when believed poses are a few millimetres off. At worst (kWorst) a wide
  // part's rim rests on a flat neighbour's end, and is still picked: ARIAC qual_b_1's flip
  // relays put a pulley (0.1125 m in radius) in a 2x2 grid of piston rods turned by -pi/4,
  // where the best spot overlaps two rods' ends by 1.6 cm; its relays succeed on seeds 1-5.
  constexpr double kStep = 0.0125, kWall = 0.08, kEnough = 0.05, kWorst = -0.025;
  struct Best {
    double clear, centre;
    int bin;
    Eigen::Vector3d p;
  };
  std::optional<Best> best;
  for (int bin : {4, 3}) {
    const Eigen::Vector3d centre(L::kBinX, L::kBinY[bin - 1], L::kBinFloorZ);
    const double half = L::kBinSize / 2;
    std::vector<sim::Placed> near;  // the believed parts in or by the bin
    for (const auto& q : b.parts()) {
      if (q.where == Where::Held) continue;
      const Eigen::Vector3d at = b.predicted(q);
      if ((at - centre).head<2>().cwiseAbs().maxCoeff() > half + 0.25) continue;
      near.push_back({sim::footprint(q.type), at.x(), at.y(), q.pose.rpy.z()});
    }
    const int n = static_cast<int>(std::lround(L::kBinSize / kStep));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Eigen::Vector3d p = centre + Eigen::Vector3d(i * kStep - half, j * kStep - half, 0);
        const sim::Placed c{cover, p.x(), p.y(), 0};
        if (!sim::inside(c, centre.x() - half, centre.x() + half, centre.y() - half,
                         centre.y() + half, kWall))
          continue;
        double clear = kEnough;
        for (const sim::Placed& q : near) clear = std::min(clear, sim::clearance(c, q));
        const double off = (p - centre).head<2>().norm();
        // Bin 4 comes first, so a tie from bin 3 never wins; within a bin, the nearer its centre.
        const bool better = !best || clear > best->clear + 1e-9 ||
                            (std::abs(clear - best->clear) <= 1e-9 && bin == best->bin &&
                             off < best->centre);
        if (clear < kWorst || !better) continue;
        const Eigen::Vector3d top = p + Eigen::Vector3d(0, 0, 0.08);
        if (!can_reach(1, top, 0.12) || !can_reach(2, top, 0.12)) continue;
        best = Best{clear, off, bin, p};
      }
    }
  }
  if (best && spot) *spot = best->p;
  return best.has_value();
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
    if (p->promised) continue;  // taken for another kit's slot (m_reclaim): its to fetch
    bool fills = false;
    for (const auto& s : kit.slots)
      if (s.state == SlotState::Placed && s.part == id) fills = true;
    if (p->faulty || !fills) out.push_back(id);
  }
  return out;
}

}  // namespace raekit::domain
