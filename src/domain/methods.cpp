#include "raekit/domain/methods.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "raekit/acting/program.hpp"
#include "raekit/domain/reach.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::domain {

namespace L = sim::layout;
using acting::Command;
using acting::Context;
using acting::MethodTemplate;
using acting::Stmt;
using acting::Step;
using acting::Task;
using acting::Value;
using acting::Values;

void MethodOptions::validate() const {
  for (double v : {pregrasp, approach_extra, lift, tray_lift, place_above, place_gap, wait_for_part,
                   blackout_wait, time_reserve, belt_lead, belt_descend, belt_hover,
                   await_belt_within, await_belt_max}) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument("MethodOptions: every distance and time must be > 0");
  }
  if (max_attempts < 1) throw std::invalid_argument("MethodOptions: max_attempts must be >= 1");
}

// ---------------------------------------------------------------------------------------------
// Helpers on the belief
// ---------------------------------------------------------------------------------------------

Eigen::Vector3d slot_target(const Kit& kit, int k) {
  const int agv = kit.agv ? kit.agv : 1;
  return L::tray_origin(agv) + kit.slots.at(k).product.pose.xyz;
}

namespace {

double top_of(const std::string& type) { return L::part_height(type); }

/// The y gap between the bins and arm `arm`'s AGV tray (absolute values; from the layout).
std::pair<double, double> discard_gap(int arm) {
  double bins = 0.0;
  for (double y : L::kBinY) bins = std::max(bins, std::abs(y) + L::kBinSize / 2);
  return {bins, std::abs(L::kAgvY[arm - 1]) - L::kTraySizeY / 2};
}

/// Where arm `arm` throws parts away when it has to stop first (clear_hands): over the middle
/// of the discard area.
Eigen::Vector3d throw_spot(int arm) {
  const auto [lo, hi] = discard_gap(arm);
  return {L::kBinX + 0.1, (arm == 1 ? 1 : -1) * (lo + hi) / 2, 1.2};
}

}  // namespace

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
    const double y_int = std::min(x.y() - b.options().belt_speed * o.belt_lead, r.hi - 0.1);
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

/// The belt prior expects a part of `type` within await_belt_within.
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

// ---------------------------------------------------------------------------------------------
// The methods
// ---------------------------------------------------------------------------------------------

namespace {

const Belief& B(const Context& c) { return c.as<Belief>(); }
Belief& W(acting::State& s) { return acting::state_as<Belief>(s); }
int I(const Value& v) { return static_cast<int>(v.as_int()); }

/// (order, shipment, slot) task arguments.
struct SlotRef {
  std::string order;
  int shipment = 0, slot = 0;
};
SlotRef slot_ref(const Context& c, std::size_t first = 0) {
  return {c.arg(first).as_string(), I(c.arg(first + 1)), I(c.arg(first + 2))};
}
const Kit& kit_of(const Belief& b, const std::string& order, int s) {
  const Kit* k = b.kit(order, s);
  if (!k) throw std::runtime_error(fmt::format("no kit {} shipment {}", order, s));
  return *k;
}
Kit& kit_of(Belief& b, const std::string& order, int s) {
  Kit* k = b.kit(order, s);
  if (!k) throw std::runtime_error(fmt::format("no kit {} shipment {}", order, s));
  return *k;
}
const Slot& slot_of(const Belief& b, const SlotRef& r) {
  return kit_of(b, r.order, r.shipment).slots.at(r.slot);
}
Slot& slot_of(Belief& b, const SlotRef& r) {
  return kit_of(b, r.order, r.shipment).slots.at(r.slot);
}
/// Slot reference from the task of a method refining (order, shipment, slot, ...).
SlotRef task_slot(const Task& t, std::size_t first = 0) {
  return {t.args.at(first).as_string(), I(t.args.at(first + 1)), I(t.args.at(first + 2))};
}

/// Retreat distance: less near the trays, which are at the edge of the arms' reach.
double lift_at(const Belief& b, int arm, const MethodOptions& o) {
  return std::abs(b.arm(arm).tcp.y()) > 2.7 ? o.tray_lift : o.lift;
}

/// A command whose arguments are computed from the belief when it is reached.
Stmt cmdf(std::string name, std::function<Values(const Context&)> args) {
  return acting::step([name = std::move(name), args = std::move(args)](const Context& c) -> Step {
    return Command{name, args(c)};
  });
}

/// Straight up by lift_at from where arm `arm_of(c)` is.
Stmt retreat_lift(std::function<int(const Context&)> arm_of, const MethodOptions& o) {
  return cmdf("retreat", [=](const Context& c) {
    return Values{arm_of(c), lift_at(B(c), arm_of(c), o)};
  });
}
/// The previous command returned result 1.
bool last_true(const Context& c) {
  return c.last && !c.last->result.empty() && c.last->result[0].as_double() > 0.5;
}
/// The order of the task (its first argument) was asked to pause for a higher-priority order.
bool paused(const Context& c) { return B(c).pausing(c.arg(0).as_string()); }
bool out_of_time(const Belief& b, const MethodOptions& o) {
  return b.time_limit > 0 && b.time() > b.time_limit - o.time_reserve;
}
/// The other arm's rail away from the work when its base is within 1.1 m (in y) of `y`.
Stmt clear_other_arm(std::function<int(const Context&)> arm_of,
                     std::function<double(const Context&)> y_of) {
  return acting::if_(
      [=](const Context& c) {
        const int other = 3 - arm_of(c);
        const double base_y = L::kArmBaseY[other - 1] + B(c).arm(other).q[0];
        return std::abs(base_y - y_of(c)) < 1.1;
      },
      {cmdf("rail", [=](const Context& c) {
        const int other = 3 - arm_of(c);
        return Values{other, other == 1 ? L::kRailTravel : -L::kRailTravel};
      })});
}

/// The steps of a pick from above of believed part `part_of(c)` by `arm_of(c)`: pre-grasp,
/// suction on, approach until contact, check the vacuum, lift. Belt parts: the arm waits at the
/// intercept point until the part is due.
std::vector<Stmt> pick_steps(std::function<int(const Context&)> arm_of,
                             std::function<int(const Context&)> part_of, bool belt,
                             const MethodOptions& o, bool recover = true) {
  using namespace acting;
  std::vector<Stmt> s;
  s.push_back(assign("reserve part", [=](State& st, const Context& c) {
    Belief& b = W(st);
    b.clear_reservations();
    BeliefPart* p = b.find(part_of(c));
    if (!p) return;
    p->reserved = true;
    if (belt) {
      const BeltReach r = belt_reach(arm_of(c));
      const Eigen::Vector3d x = b.predicted(*p);
      const double y = std::min(x.y() - b.options().belt_speed * o.belt_lead, r.hi - 0.1);
      b.arm(arm_of(c)).belt_target = Eigen::Vector3d(x.x(), y, x.z());
    }
  }));
  s.push_back(if_([=](const Context& c) { return B(c).find(part_of(c)) == nullptr; },
                  {fail("part no longer believed")}));
  s.push_back(clear_other_arm(arm_of, [=](const Context& c) {
    return B(c).predicted(*B(c).find(part_of(c))).y();
  }));
  auto above = [=](const Context& c, double dz) {
    const Belief& b = B(c);
    const BeliefPart& p = *b.find(part_of(c));
    const Eigen::Vector3d x = belt ? b.arm(arm_of(c)).belt_target : b.predicted(p);
    return Values{arm_of(c), x.x(), x.y(), x.z() + top_of(p.type) + dz, wrap_angle(p.pose.rpy.z())};
  };
  s.push_back(cmdf("move_above", [=](const Context& c) {
    return above(c, belt ? o.belt_hover : o.pregrasp);
  }));
  s.push_back(cmdf("suction", [=](const Context& c) { return Values{arm_of(c), 1}; }));
  if (belt) {
    // Wait until the part is due under the cup, then approach. Lost or due already: suction off
    // and up before failing, since the cup hovers just above the belt and the part (or the next
    // one) would run into it or be gripped (a retry's first motion then stopped on the contact).
    auto due_in = [=](const Context& c) -> std::optional<double> {
      const Belief& b = B(c);
      const BeliefPart* p = b.find(part_of(c));
      if (!p) return std::nullopt;
      const double dy = b.predicted(*p).y() - b.arm(arm_of(c)).belt_target.y();
      return dy / b.options().belt_speed - o.belt_descend;
    };
    s.push_back(if_(
        [=](const Context& c) {
          const auto dt = due_in(c);
          return !dt || *dt < 0.0;
        },
        {cmdf("suction", [=](const Context& c) { return Values{arm_of(c), 0}; }),
         cmdf("retreat", [=](const Context& c) { return Values{arm_of(c), o.lift}; }),
         step([=](const Context& c) -> Step {
           return Fail{B(c).find(part_of(c)) ? "belt part missed" : "belt part lost"};
         })}));
    s.push_back(step([=](const Context& c) -> Step {
      return Command{"wait", {std::max(0.0, due_in(c).value_or(0.0))}};
    }));
    s.push_back(cmdf("approach", [=](const Context& c) {
      return Values{arm_of(c), o.belt_hover + o.approach_extra};
    }));
  } else {
    s.push_back(cmdf("approach", [=](const Context& c) {
      return Values{arm_of(c), o.pregrasp + o.approach_extra};
    }));
  }
  s.push_back(cmdf("suction", [=](const Context& c) { return Values{arm_of(c), 1}; }));
  s.push_back(if_([](const Context& c) { return !last_true(c); },
                  {cmdf("suction", [=](const Context& c) { return Values{arm_of(c), 0}; }),
                   retreat_lift(arm_of, o),
                   fail("no grip")}));
  s.push_back(assign("held := part", [=](State& st, const Context& c) {
    Belief& b = W(st);
    const BeliefPart* p = b.find(part_of(c));
    const double cup_yaw = p ? wrap_angle(p->pose.rpy.z()) : 0.0;
    b.mark_held(arm_of(c), part_of(c));
    b.arm(arm_of(c)).grip_yaw = cup_yaw;
  }));
  s.push_back(retreat_lift(arm_of, o));
  // Dropped while lifting (a grip slip): suction off (the vacuum grips again only after it was
  // switched off), then the dropped-part recovery, or fail (a discard's pick).
  std::vector<Stmt> dropped = {
      cmdf("suction", [=](const Context& c) { return Values{arm_of(c), 0}; })};
  if (recover) {
    dropped.push_back(cmd("wait", {1.0}));  // let it land and the cameras see where
    dropped.push_back(step([=](const Context& c) -> Step {
      const ArmBelief& a = B(c).arm(arm_of(c));
      if (a.drop_type.empty()) return Fail{"dropped while lifting"};
      return Subtask{Task{"recover_part", {arm_of(c), a.drop_type}}, {}};
    }));
  } else {
    dropped.push_back(fail("dropped while lifting"));
  }
  s.push_back(if_([=](const Context& c) { return !B(c).arm(arm_of(c)).gripping; }, dropped));
  if (belt) {
    // A belt grasp is rarely centred: show the part to the belt camera to see where it sits
    // (arm1 only: the camera is beyond arm2's reach).
    const Eigen::Vector3d show(L::kBeltX - 0.1, 2.9, L::kBeltTopZ + 0.25);
    s.push_back(if_([=](const Context& c) { return can_reach(arm_of(c), show, 0.0); },
                    {cmdf("move_above",
                          [=](const Context& c) {
                            return Values{arm_of(c), show.x(), show.y(), show.z(),
                                          B(c).arm(arm_of(c)).grip_yaw};
                          }),
                     cmd("sense", {"logical_camera_belt"}), cmd("sense", {"logical_camera_belt"})}));
  }
  return s;
}

/// Cup pose that puts the held part (offset under the cup as last seen) at `target`.
Pose cup_for(const ArmBelief& a, const Pose& target) {
  if (!a.offset_seen) return target;
  Pose cup = target;
  const double psi = wrap_angle(target.rpy.z() - a.held_yaw + a.grip_yaw);
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Vector2d o(c * a.held_offset.x() - s * a.held_offset.y(),
                          s * a.held_offset.x() + c * a.held_offset.y());
  cup.xyz.head<2>() -= o;
  cup.rpy.z() = psi;
  return cup;
}

/// Release the held part at `target` (world origin of the part) with cup yaw `yaw`.
std::vector<Stmt> release_steps(std::function<int(const Context&)> arm_of,
                                std::function<Pose(const Context&)> target_of,
                                const MethodOptions& o) {
  using namespace acting;
  std::vector<Stmt> s;
  auto held_type = [=](const Context& c) {
    const BeliefPart* p = B(c).find(B(c).arm(arm_of(c)).held);
    return p ? p->type : std::string();
  };
  s.push_back(clear_other_arm(arm_of, [=](const Context& c) { return target_of(c).xyz.y(); }));
  s.push_back(cmdf("move_above", [=](const Context& c) {
    const Pose t = cup_for(B(c).arm(arm_of(c)), target_of(c));
    return Values{arm_of(c), t.xyz.x(), t.xyz.y(), t.xyz.z() + top_of(held_type(c)) + o.place_above,
                  wrap_angle(t.rpy.z())};
  }));
  s.push_back(if_([=](const Context& c) { return !B(c).arm(arm_of(c)).gripping; },
                  {fail("dropped in transit")}));
  s.push_back(cmdf("descend_to", [=](const Context& c) {
    const Pose t = target_of(c);
    return Values{arm_of(c), t.xyz.z() + top_of(held_type(c)) + L::kCupMargin + o.place_gap};
  }));
  s.push_back(assign("releasing", [=](State& st, const Context& c) {
    W(st).arm(arm_of(c)).releasing = true;
  }));
  s.push_back(cmdf("suction", [=](const Context& c) { return Values{arm_of(c), 0}; }));
  s.push_back(assign("part := released", [=](State& st, const Context& c) {
    W(st).mark_released(arm_of(c), target_of(c));
  }));
  s.push_back(retreat_lift(arm_of, o));
  return s;
}

std::vector<Stmt> cat(std::vector<Stmt> a, const std::vector<Stmt>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Pose slot_pose(const Belief& b, const SlotRef& r) {
  const Kit& k = kit_of(b, r.order, r.shipment);
  Pose p;
  p.xyz = slot_target(k, r.slot);
  p.rpy = Eigen::Vector3d(0, 0, k.slots.at(r.slot).product.pose.rpy.z());
  return p;
}

bool has_pending(const Kit& k) {
  return std::any_of(k.slots.begin(), k.slots.end(),
                     [](const Slot& s) { return s.state == SlotState::Pending; });
}
int first_pending(const Kit& k) {
  for (std::size_t i = 0; i < k.slots.size(); ++i)
    if (k.slots[i].state == SlotState::Pending) return static_cast<int>(i);
  return -1;
}
int first_unchecked(const Kit& k) {
  for (std::size_t i = 0; i < k.slots.size(); ++i)
    if (k.slots[i].state == SlotState::Placed && !k.slots[i].checked) return static_cast<int>(i);
  return -1;
}
/// Slots of `kit` that some arm reaches on AGV `agv`.
int reachable_slots(const Kit& kit, int agv) {
  int n = 0;
  for (std::size_t k = 0; k < kit.slots.size(); ++k)
    if (arm_reaches_slot(1, agv, kit, static_cast<int>(k)) ||
        arm_reaches_slot(2, agv, kit, static_cast<int>(k)))
      ++n;
  return n;
}
bool slot_reachable(const Belief& b, const SlotRef& r) {
  const Kit& k = kit_of(b, r.order, r.shipment);
  return k.agv && (arm_reaches_slot(1, k.agv, k, r.slot) || arm_reaches_slot(2, k.agv, k, r.slot));
}
bool any_fetchable(const Belief& b, const std::string& type, const MethodOptions& o) {
  return !fetchable(b, 1, type, o).empty() || !fetchable(b, 2, type, o).empty();
}
/// The pending slot of `k` to fill next. Belt parts pass and are gone while bin parts wait, so
/// a slot whose type is on the belt now comes first; then one whose type some arm can fetch;
/// else the first (it waits for its part, m_fill_wait). In file order it filled a belt-only
/// type's slot only when its turn came, after the belt had carried most of them away.
int next_pending(const Belief& b, const Kit& k, const MethodOptions& o) {
  int fetchable_slot = -1;
  for (std::size_t i = 0; i < k.slots.size(); ++i) {
    if (k.slots[i].state != SlotState::Pending) continue;
    const std::string& type = k.slots[i].product.type;
    if (!belt_fetchable(b, 1, type, o).empty() || !belt_fetchable(b, 2, type, o).empty())
      return static_cast<int>(i);
    if (fetchable_slot < 0 && any_fetchable(b, type, o)) fetchable_slot = static_cast<int>(i);
  }
  return fetchable_slot >= 0 ? fetchable_slot : first_pending(k);
}

}  // namespace

void register_methods(acting::MethodLibrary& lib, const MethodOptions& o) {
  using namespace acting;
  o.validate();

  // ---- fulfil_order(order): every shipment in turn, then the order is completed ----
  lib.add(MethodTemplate{
      .name = "m_fulfil",
      .task = "fulfil_order",
      .body = program({
          subtask("clear_hands"),
          while_(
              [](const Context& c) {
                if (paused(c)) return false;
                for (const auto& k : B(c).kits)
                  if (k.order == c.arg(0).as_string() && !k.cancelled && !k.finished) return true;
                return false;
              },
              {
                  // Wait for an allowed AGV (the other may be away delivering).
                  while_(
                      [](const Context& c) {
                        if (paused(c)) return false;
                        for (const auto& k : B(c).kits) {
                          if (k.order != c.arg(0).as_string() || k.cancelled || k.finished)
                            continue;
                          if (k.agv) return !agv_free(B(c), k.agv, k);
                          for (int a : allowed_agvs(k.destination))
                            if (agv_free(B(c), a, k)) return false;
                          return true;
                        }
                        return false;
                      },
                      {cmd("wait", {1.0})}),
                  if_([](const Context& c) { return !paused(c); },
                      {step([](const Context& c) -> Step {
                        for (const auto& k : B(c).kits)
                          if (k.order == c.arg(0).as_string() && !k.cancelled && !k.finished)
                            return Subtask{Task{"build_kit", {k.order, k.shipment}}, {}};
                        return Done{};
                      })}),
              }),
          // Paused for a higher-priority order: end here; run.cpp resumes the order later.
          if_([](const Context& c) { return !paused(c); },
              {assign("order completed", [](State& s, const Context& c) {
                W(s).completed.push_back(c.arg(0).as_string());
              })}),
      })});

  // ---- build_kit(order, shipment): on an allowed, free AGV; rework; fill; check; deliver ----
  auto live_kit = [](const Context& c) -> const Kit& {
    return kit_of(B(c), c.arg(0).as_string(), I(c.arg(1)));
  };
  // The end of a kit (not when paused): the last check, the delivery, the notes.
  const std::vector<Stmt> finish_kit = {
      if_([=](const Context& c) {
            const Kit& k = live_kit(c);
            return first_unchecked(k) >= 0 && !B(c).blackout() && !out_of_time(B(c), o);
          },
          {step([=](const Context& c) -> Step {
            const Kit& k = live_kit(c);
            return Subtask{Task{"check_part", {c.arg(0), c.arg(1), first_unchecked(k)}}, {}};
          })}),
      if_(
          [=](const Context& c) {
            const Kit& k = live_kit(c);
            return std::any_of(k.slots.begin(), k.slots.end(), [](const Slot& s) {
              return s.state == SlotState::Placed;
            });
          },
          {subtask("deliver_kit", {arg(0), arg(1)})},
          {assign("nothing to deliver",
                  [](State& s, const Context& c) {
                    W(s).notes.push_back(fmt::format("{} shipment {}: nothing placed, not "
                                                     "delivered",
                                                     c.arg(0).as_string(), I(c.arg(1))));
                  })}),
      assign("kit finished",
             [](State& s, const Context& c) {
               Kit& k = kit_of(W(s), c.arg(0).as_string(), I(c.arg(1)));
               k.finished = true;
               for (std::size_t i = 0; i < k.slots.size(); ++i) {
                 const Slot& sl = k.slots[i];
                 if (sl.state == SlotState::Pending)
                   W(s).notes.push_back(fmt::format("{} shipment {} {} ({}): out of time",
                                                    k.order, k.shipment, sl.product.name,
                                                    sl.product.type));
                 if (sl.state == SlotState::Placed && sl.product.flipped())
                   W(s).notes.push_back(fmt::format("{} shipment {} {} ({}): placed upright "
                                                    "(flipping not supported)",
                                                    k.order, k.shipment, sl.product.name,
                                                    sl.product.type));
                 if (sl.state == SlotState::Placed && !sl.checked)
                   W(s).notes.push_back(fmt::format("{} shipment {} {} ({}): not quality-"
                                                    "checked (sensor blackout)",
                                                    k.order, k.shipment, sl.product.name,
                                                    sl.product.type));
               }
             })
  };
  lib.add(MethodTemplate{
      .name = "m_on_agv",
      .task = "build_kit",
      .parameters = {"agv"},
      .params =
          [](const Task& t, const State& s) {
            std::vector<Values> out;
            const Kit* k = state_as<Belief>(s).kit(t.args.at(0).as_string(), I(t.args.at(1)));
            if (!k) return out;
            if (k->agv) return std::vector<Values>{{k->agv}};
            for (int a : allowed_agvs(k->destination)) out.push_back({a});
            return out;
          },
      .applicable =
          [](const Task& t, const Values& p, const State& s) {
            const Kit* k = state_as<Belief>(s).kit(t.args.at(0).as_string(), I(t.args.at(1)));
            if (!k || k->finished || !agv_free(state_as<Belief>(s), I(p[0]), *k)) return false;
            if (k->agv) return true;
            // Only the near half of a tray is in reach: prefer the AGV where most slots are,
            // among the free ones (an interrupted order may hold the other).
            int best = 0;
            for (int a : allowed_agvs(k->destination))
              if (agv_free(state_as<Belief>(s), a, *k))
                best = std::max(best, reachable_slots(*k, a));
            return reachable_slots(*k, I(p[0])) == best;
          },
      .body = program({
          assign("kit.agv := agv",
                 [](State& s, const Context& c) {
                   Kit& k = kit_of(W(s), c.arg(0).as_string(), I(c.arg(1)));
                   k.agv = I(c.param(0));
                   // Rework: tray parts already on the target of a pending slot fill it.
                   Belief& b = W(s);
                   for (std::size_t i = 0; i < k.slots.size(); ++i) {
                     Slot& sl = k.slots[i];
                     if (sl.state == SlotState::Placed && b.find(sl.part) &&
                         b.find(sl.part)->where == Where::Tray)
                       continue;
                     if (sl.state == SlotState::Lost) continue;
                     sl.state = SlotState::Pending;
                     const Eigen::Vector3d t = slot_target(k, static_cast<int>(i));
                     for (int id : b.on_tray(k.agv)) {
                       const BeliefPart* p = b.find(id);
                       bool taken = false;
                       for (const auto& other : k.slots)
                         if (other.state == SlotState::Placed && other.part == id) taken = true;
                       const double dyaw =
                           std::abs(wrap_angle(p->pose.rpy.z() - sl.product.pose.rpy.z()));
                       if (!taken && !p->faulty && p->type == sl.product.type &&
                           (p->pose.xyz - t).head<2>().norm() < 0.02 && dyaw < 0.08) {
                         sl.state = SlotState::Placed;
                         sl.part = id;
                         break;
                       }
                     }
                   }
                 }),
          while_(
              [=](const Context& c) {
                const Kit& k = live_kit(c);
                if (out_of_time(B(c), o) || paused(c)) return false;
                return !unwanted_on_tray(B(c), k).empty() || has_pending(k) ||
                       (first_unchecked(k) >= 0 && !B(c).blackout());
              },
              {if_([=](const Context& c) { return !unwanted_on_tray(B(c), live_kit(c)).empty(); },
                   {step([=](const Context& c) -> Step {
                     const Kit& k = live_kit(c);
                     return Subtask{Task{"discard", {k.agv, unwanted_on_tray(B(c), k).front()}}, {}};
                   })},
                   {if_([=](const Context& c) { return has_pending(live_kit(c)); },
                        {step([=](const Context& c) -> Step {
                          const Kit& k = live_kit(c);
                          return Subtask{
                              Task{"fill_slot", {c.arg(0), c.arg(1), next_pending(B(c), k, o)}},
                                         {}};
                        })},
                        {step([=](const Context& c) -> Step {
                          const Kit& k = live_kit(c);
                          return Subtask{
                              Task{"check_part", {c.arg(0), c.arg(1), first_unchecked(k)}}, {}};
                        })})})}),
          // Sensors blacked out with unchecked parts: wait a little for them to come back.
          while_(
              [=](const Context& c) {
                const Kit& k = live_kit(c);
                return B(c).blackout() && first_unchecked(k) >= 0 && !out_of_time(B(c), o) &&
                       !paused(c);
              },
              {cmd("wait", {1.0})}),
          // Paused: leave the kit as it is (its AGV stays bound, its placed parts stay valid).
          if_([](const Context& c) { return !paused(c); }, finish_kit),
      })});

  // ---- deliver_kit(order, shipment) ----
  lib.add(MethodTemplate{
      .name = "m_deliver",
      .task = "deliver_kit",
      .body = program({
          subtask("clear_hands"),
          // The intent, just before the command: the AGV leaves when the command starts (the
          // World's submission time), and the command ends only when it is back, so the record
          // cannot wait for the end. A record whose delivery never happened (the AGV was not at
          // its station) is superseded by the next on that AGV (score_deliveries).
          assign("record delivery",
                 [](State& s, const Context& c) {
                   Belief& b = W(s);
                   const Kit& k = kit_of(b, c.arg(0).as_string(), I(c.arg(1)));
                   b.deliveries.push_back(
                       DeliveryRecord{k.order, k.root, k.shipment, k.agv, b.time()});
                 }),
          cmdf("deliver",
               [](const Context& c) {
                 return Values{kit_of(B(c), c.arg(0).as_string(), I(c.arg(1))).agv};
               }),
          assign("kit delivered",
                 [](State& s, const Context& c) {
                   Belief& b = W(s);
                   Kit& k = kit_of(b, c.arg(0).as_string(), I(c.arg(1)));
                   k.delivered = true;
                   for (int id : b.on_tray(k.agv)) b.remove_part(id);
                 }),
      })});

  // ---- fill_slot(order, shipment, slot) ----
  // A flipped target (roll pi) is filled like any other, with the part upright: no method here
  // turns a part over (a vacuum cup holds it by its top face), and ARIAC gives a part of the
  // right type its presence point and the all-products bonus whatever its orientation; only the
  // pose point is lost (scoring README, "Flipped parts"). The kit's end notes it (finish_kit).
  auto unreachable = [](const Task& t, const State& s) {
    return !slot_reachable(state_as<Belief>(s), task_slot(t));
  };
  lib.add(MethodTemplate{
      .name = "m_out_of_reach",
      .task = "fill_slot",
      .applicable = [=](const Task& t, const Values&, const State& s) { return unreachable(t, s); },
      .body = program({assign("slot lost: out of reach",
                              [](State& s, const Context& c) {
                                Slot& sl = slot_of(W(s), slot_ref(c));
                                const Kit& k = kit_of(W(s), c.arg(0).as_string(), I(c.arg(1)));
                                sl.state = SlotState::Lost;
                                sl.reason = fmt::format("target out of every arm's reach on agv{}",
                                                        k.agv);
                                W(s).notes.push_back(fmt::format(
                                    "{} shipment {} {} ({}): {}", c.arg(0).as_string(),
                                    I(c.arg(1)), sl.product.name, sl.product.type, sl.reason));
                              })})});
  // Failed transfers so far: accounted ones plus one that just failed (attempts > transfers).
  auto fails = [](const Slot& sl) { return sl.failures + (sl.attempts - sl.transfers); };
  auto account = assign("account failed transfers", [](State& s, const Context& c) {
    Slot& sl = slot_of(W(s), slot_ref(c));
    sl.failures += sl.attempts - sl.transfers;
    sl.transfers = sl.attempts;
  });
  auto transfer_loop = while_(
      [=](const Context& c) {
        const Slot& sl = slot_of(B(c), slot_ref(c));
        return sl.state == SlotState::Pending && sl.attempts < o.max_attempts &&
               any_fetchable(B(c), sl.product.type, o) && !out_of_time(B(c), o) && !paused(c);
      },
      {assign("attempts += 1",
              [](State& s, const Context& c) { ++slot_of(W(s), slot_ref(c)).attempts; }),
       subtask("transfer", {arg(0), arg(1), arg(2)}),
       assign("transfers += 1",
              [](State& s, const Context& c) { ++slot_of(W(s), slot_ref(c)).transfers; }),
       subtask("check_part", {arg(0), arg(1), arg(2)})});
  auto can_fill = [=](const Task& t, const State& s, bool again) {
    const Belief& b = state_as<Belief>(s);
    const Slot& sl = slot_of(b, task_slot(t));
    const bool after_failure = sl.attempts > sl.transfers;
    return !unreachable(t, s) && after_failure == again && fails(sl) < 2 &&
           sl.attempts < o.max_attempts && any_fetchable(b, sl.product.type, o) &&
           !out_of_time(b, o);
  };
  lib.add(MethodTemplate{
      .name = "m_fill",
      .task = "fill_slot",
      .applicable = [=](const Task& t, const Values&,
                        const State& s) { return can_fill(t, s, false); },
      .body = program({account, transfer_loop})});
  // The previous transfer failed (every arm/part/route tried): try once more in the new state
  // (a dropped part re-seen, another part now in reach).
  lib.add(MethodTemplate{
      .name = "m_fill_again",
      .task = "fill_slot",
      .applicable = [=](const Task& t, const Values&,
                        const State& s) { return can_fill(t, s, true); },
      .body = program({account, cmd("wait", {1.0}), transfer_loop})});
  lib.add(MethodTemplate{
      .name = "m_fill_wait",
      .task = "fill_slot",
      .applicable =
          [=](const Task& t, const Values&, const State& s) {
            const Belief& b = state_as<Belief>(s);
            const Slot& sl = slot_of(b, task_slot(t));
            return !unreachable(t, s) && !sl.waited && fails(sl) < 2 &&
                   sl.attempts < o.max_attempts && !any_fetchable(b, sl.product.type, o) &&
                   !out_of_time(b, o);
          },
      .body = program({
          account,
          assign("slot.waited := true, since := now",
                 [](State& s, const Context& c) {
                   Slot& sl = slot_of(W(s), slot_ref(c));
                   sl.waited = true;
                   sl.wait_since = W(s).time();
                 }),
          while_(
              [=](const Context& c) {
                // Past wait_for_part, on while the belt prior expects one of the type soon.
                const Slot& sl = slot_of(B(c), slot_ref(c));
                return !any_fetchable(B(c), sl.product.type, o) &&
                       (B(c).time() - sl.wait_since < o.wait_for_part ||
                        belt_expects(B(c), sl.product.type, o)) &&
                       !out_of_time(B(c), o) && !paused(c);
              },
              {cmd("wait", {0.5})}),
          if_(paused,
              // Paused while waiting: wait again from scratch when the order resumes.
              {assign("slot.waited := false",
                      [](State& s, const Context& c) {
                        slot_of(W(s), slot_ref(c)).waited = false;
                      })},
              {if_(
                   [=](const Context& c) {
                     return !any_fetchable(B(c), slot_of(B(c), slot_ref(c)).product.type, o);
                   },
                   {fail("no part arrived")}),
               transfer_loop}),
      })});
  lib.add(MethodTemplate{
      .name = "m_give_up",
      .task = "fill_slot",
      .applicable =
          [=](const Task& t, const Values&, const State& s) {
            const Belief& b = state_as<Belief>(s);
            const Slot& sl = slot_of(b, task_slot(t));
            if (unreachable(t, s)) return false;
            return sl.attempts >= o.max_attempts || fails(sl) >= 2 ||
                   (sl.waited && !any_fetchable(b, sl.product.type, o)) || out_of_time(b, o);
          },
      .body = program({assign("slot lost", [=](State& s, const Context& c) {
        Belief& b = W(s);
        Slot& sl = slot_of(b, slot_ref(c));
        std::string why;
        if (out_of_time(b, o))
          why = "out of time";
        else if (fails(sl) >= 2)
          why = "could not transfer a part (every method failed twice)";
        else if (sl.attempts >= o.max_attempts)
          why = fmt::format("gave up after {} attempts", sl.attempts);
        else
          why = "no good part of this type available";
        sl.state = SlotState::Lost;
        sl.reason = why;
        b.notes.push_back(fmt::format("{} shipment {} {} ({}): {}", c.arg(0).as_string(),
                                      I(c.arg(1)), sl.product.name, sl.product.type, why));
      })})});

  // ---- transfer(order, shipment, slot): which arm(s) ----
  auto slot_arm_ok = [](const Belief& b, const Task& t, int arm) {
    const SlotRef r = task_slot(t);
    const Kit& k = kit_of(b, r.order, r.shipment);
    return k.agv && arm_reaches_slot(arm, k.agv, k, r.slot);
  };
  lib.add(MethodTemplate{
      .name = "m_direct",
      .task = "transfer",
      .parameters = {"arm"},
      .params = [](const Task&, const State&) { return std::vector<Values>{{1}, {2}}; },
      .applicable =
          [=](const Task& t, const Values& p, const State& s) {
            const Belief& b = state_as<Belief>(s);
            const int arm = I(p[0]);
            const std::string& type = slot_of(b, task_slot(t)).product.type;
            return slot_arm_ok(b, t, arm) &&
                   (!fetchable(b, arm, type, o).empty() || belt_awaitable(b, arm, type, o));
          },
      .body = program({
          subtask("clear_hands"),
          step([](const Context& c) -> Step {
            return Subtask{Task{"get_part", {c.param(0), slot_of(B(c), slot_ref(c)).product.type}},
                           {}};
          }),
          subtask("place_part", {param(0), arg(0), arg(1), arg(2)}),
      })});
  lib.add(MethodTemplate{
      .name = "m_relay",
      .task = "transfer",
      .parameters = {"from", "to"},
      .params = [](const Task&, const State&) { return std::vector<Values>{{1, 2}, {2, 1}}; },
      .applicable =
          [=](const Task& t, const Values& p, const State& s) {
            const Belief& b = state_as<Belief>(s);
            const int from = I(p[0]), to = I(p[1]);
            const std::string& type = slot_of(b, task_slot(t)).product.type;
            if (!slot_arm_ok(b, t, to) || slot_arm_ok(b, t, from)) return false;
            // Worth it only for a part the tray's arm cannot fetch itself.
            const auto mine = fetchable(b, to, type, o);
            for (int id : fetchable(b, from, type, o))
              if (std::find(mine.begin(), mine.end(), id) == mine.end())
                return handoff_spot(b, nullptr);
            return false;
          },
      .body = program(cat(
          {
              subtask("clear_hands"),
              step([](const Context& c) -> Step {
                return Subtask{
                    Task{"get_part", {c.param(0), slot_of(B(c), slot_ref(c)).product.type}}, {}};
              }),
              assign("hand-off spot",
                     [](State& s, const Context& c) {
                       Eigen::Vector3d spot;
                       if (!handoff_spot(W(s), &spot))
                         spot = Eigen::Vector3d(L::kBinX, L::kBinY[3], L::kBinFloorZ);
                       W(s).arm(I(c.param(0))).belt_target = spot;  // scratch for the release
                     }),
          },
          cat(release_steps([](const Context& c) { return I(c.param(0)); },
                            [](const Context& c) {
                              Pose p;
                              p.xyz = B(c).arm(I(c.param(0))).belt_target;
                              return p;
                            },
                            o),
              {
                  cmdf("move_home", [](const Context& c) { return Values{c.param(0)}; }),
                  step([](const Context& c) -> Step {
                    // The part we just put down at the spot.
                    const int id = handoff_part(B(c), B(c).arm(I(c.param(0))).belt_target,
                                                slot_of(B(c), slot_ref(c)).product.type);
                    if (id) return Subtask{Task{"pick_from", {c.param(1), id}}, {}};
                    return acting::Fail{"hand-off part not found"};
                  }),
                  subtask("place_part", {param(1), arg(0), arg(1), arg(2)}),
              })))});

  // ---- get_part(arm, type): which part (one instance per candidate), from where ----
  auto part_params = [=](Where where) {
    return [=](const Task& t, const State& s) {
      const Belief& b = state_as<Belief>(s);
      std::vector<Values> out;
      for (int id : fetchable(b, I(t.args.at(0)), t.args.at(1).as_string(), o)) {
        const BeliefPart* p = b.find(id);
        if (p->where == where) out.push_back({id});
      }
      return out;
    };
  };
  auto part_ok = [=](Where where) {
    return [=](const Task& t, const Values& p, const State& s) {
      const Belief& b = state_as<Belief>(s);
      const BeliefPart* part = b.find(I(p[0]));
      return part && part->where == where && !part->reserved && !part->faulty &&
             arm_reaches_part(b, I(t.args.at(0)), *part, o);
    };
  };
  auto arm0 = [](const Context& c) { return I(c.arg(0)); };
  auto part0 = [](const Context& c) { return I(c.param(0)); };
  // Wait for a belt part the belt prior expects soon, instead of fetching one from farther away
  // (or through the other arm): whether that pays depends on when it comes, which RAE-Plan's
  // rollouts sample.
  lib.add(MethodTemplate{
      .name = "m_await_belt",
      .task = "get_part",
      .applicable =
          [=](const Task& t, const Values&, const State& s) {
            return belt_awaitable(state_as<Belief>(s), I(t.args.at(0)),
                                  t.args.at(1).as_string(), o);
          },
      .body = program({
          assign("await since := now",
                 [](State& s, const Context& c) {
                   W(s).arm(I(c.arg(0))).await_since = W(s).time();
                 }),
          while_(
              [=](const Context& c) {
                const Belief& b = B(c);
                return belt_fetchable(b, I(c.arg(0)), c.arg(1).as_string(), o).empty() &&
                       b.time() - b.arm(I(c.arg(0))).await_since < o.await_belt_max;
              },
              {cmd("wait", {0.5})}),
          step([=](const Context& c) -> Step {
            // The one farthest along the belt: it comes into reach first.
            const Belief& b = B(c);
            int best = 0;
            for (int id : belt_fetchable(b, I(c.arg(0)), c.arg(1).as_string(), o))
              if (!best || b.predicted(*b.find(id)).y() < b.predicted(*b.find(best)).y())
                best = id;
            if (!best) return acting::Fail{"no belt part came"};
            return Subtask{Task{"pick_from", {c.arg(0), best}}, {}};
          }),
      })});
  lib.add(MethodTemplate{.name = "m_from_bin",
                         .task = "get_part",
                         .parameters = {"part"},
                         .params = part_params(Where::Bin),
                         .applicable = part_ok(Where::Bin),
                         .body = program(pick_steps(arm0, part0, false, o))});
  lib.add(MethodTemplate{.name = "m_from_belt",
                         .task = "get_part",
                         .parameters = {"part"},
                         .params = part_params(Where::Belt),
                         .applicable = part_ok(Where::Belt),
                         .body = program(pick_steps(arm0, part0, true, o))});
  // A part the cameras see on a tray that we did not put there (e.g. dropped): re-pick it.
  lib.add(MethodTemplate{.name = "m_from_tray",
                         .task = "get_part",
                         .parameters = {"part"},
                         .params = part_params(Where::Tray),
                         .applicable = part_ok(Where::Tray),
                         .body = program(pick_steps(arm0, part0, false, o))});
  // pick_from(arm, part): a known part (the relay's hand-off).
  lib.add(MethodTemplate{
      .name = "m_pick_bin",
      .task = "pick_from",
      .applicable =
          [=](const Task& t, const Values&, const State& s) {
            const BeliefPart* p = state_as<Belief>(s).find(I(t.args.at(1)));
            return p && (p->where == Where::Bin || (p->where == Where::Tray && !p->ours));
          },
      .body = program(pick_steps(arm0, [](const Context& c) { return I(c.arg(1)); }, false, o))});
  lib.add(MethodTemplate{
      .name = "m_pick_belt",
      .task = "pick_from",
      .applicable =
          [=](const Task& t, const Values&, const State& s) {
            const BeliefPart* p = state_as<Belief>(s).find(I(t.args.at(1)));
            return p && p->where == Where::Belt;
          },
      .body = program(pick_steps(arm0, [](const Context& c) { return I(c.arg(1)); }, true, o))});

  // ---- place_part(arm, order, shipment, slot) ----
  // m_place and m_place_again share their precondition and body; only the leading move_home
  // differs.
  auto place_method = [=](std::string name, std::vector<Stmt> first) {
    std::vector<Stmt> body = std::move(first);
    body.push_back(assign("slot.part := held", [](State& s, const Context& c) {
      slot_of(W(s), slot_ref(c, 1)).part = W(s).arm(I(c.arg(0))).held;
    }));
    body = cat(std::move(body),
               release_steps(arm0, [](const Context& c) { return slot_pose(B(c), slot_ref(c, 1)); },
                             o));
    body.push_back(assign("slot placed", [](State& s, const Context& c) {
      Belief& b = W(s);
      Slot& sl = slot_of(b, slot_ref(c, 1));
      const BeliefPart* p = b.find(sl.part);
      sl.checked = false;
      sl.state = p && p->where == Where::Tray ? SlotState::Placed : SlotState::Pending;
    }));
    return MethodTemplate{.name = std::move(name),
                          .task = "place_part",
                          .applicable =
                              [](const Task& t, const Values&, const State& s) {
                                return state_as<Belief>(s).arm(I(t.args.at(0))).held != 0;
                              },
                          .body = program(std::move(body))};
  };
  lib.add(place_method("m_place", {}));
  // The place failed with the part still held (e.g. a tracking error near the reach limit):
  // up, then once more.
  lib.add(place_method("m_place_again",
                       {cmdf("move_home", [](const Context& c) { return Values{c.arg(0)}; })}));
  // A drop on the way (grip slip, drop region): recover, then place again (a fresh place_part).
  lib.add(MethodTemplate{
      .name = "m_recover",
      .task = "place_part",
      .applicable =
          [](const Task& t, const Values&, const State& s) {
            const Belief& b = state_as<Belief>(s);
            return b.arm(I(t.args.at(0))).held == 0 && b.arm(I(t.args.at(0))).drops > 0;
          },
      .body = program({
          cmd("wait", {1.0}),  // let it land and the cameras see where
          step([](const Context& c) -> Step {
            return Subtask{
                Task{"recover_part", {c.arg(0), slot_of(B(c), slot_ref(c, 1)).product.type}}, {}};
          }),
          subtask("place_part", {arg(0), arg(1), arg(2), arg(3)}),
      })});
  // recover_part(arm, type): re-pick the dropped part where the cameras now see it, or another.
  lib.add(MethodTemplate{
      .name = "m_repick_dropped",
      .task = "recover_part",
      .parameters = {"part"},
      .params =
          [=](const Task& t, const State& s) {
            const Belief& b = state_as<Belief>(s);
            const int arm = I(t.args.at(0));
            std::vector<Values> out;
            for (int id : fetchable(b, arm, t.args.at(1).as_string(), o))
              if ((b.predicted(*b.find(id)) - b.arm(arm).drop_at).head<2>().norm() < 0.6)
                out.push_back({id});
            return out;
          },
      .body = program({
          subtask("pick_from", {arg(0), param(0)}),
      })});
  lib.add(MethodTemplate{
      .name = "m_fetch_another",
      .task = "recover_part",
      .applicable =
          [=](const Task& t, const Values&, const State& s) {
            return !fetchable(state_as<Belief>(s), I(t.args.at(0)), t.args.at(1).as_string(), o)
                        .empty();
          },
      .body = program({subtask("get_part", {arg(0), arg(1)})})});

  // ---- check_part(order, shipment, slot): quality control ----
  lib.add(MethodTemplate{
      .name = "m_qc_sense",
      .task = "check_part",
      .applicable = [](const Task&, const Values&,
                       const State& s) { return !state_as<Belief>(s).blackout(); },
      .body = program({
          cmdf("sense",
               [](const Context& c) {
                 const Kit& k = kit_of(B(c), c.arg(0).as_string(), I(c.arg(1)));
                 return Values{fmt::format("quality_control_sensor_{}", k.agv)};
               }),
          // One more report so that a part that just settled is seen.
          cmdf("sense",
               [](const Context& c) {
                 const Kit& k = kit_of(B(c), c.arg(0).as_string(), I(c.arg(1)));
                 return Values{fmt::format("quality_control_sensor_{}", k.agv)};
               }),
          if_(
              [](const Context& c) {
                const Slot& sl = slot_of(B(c), slot_ref(c));
                const BeliefPart* p = B(c).find(sl.part);
                return sl.state == SlotState::Placed && p && p->faulty;
              },
              {step([](const Context& c) -> Step {
                const Kit& k = kit_of(B(c), c.arg(0).as_string(), I(c.arg(1)));
                return Subtask{Task{"discard", {k.agv, slot_of(B(c), slot_ref(c)).part}}, {}};
              })},
              {assign("slot checked", [](State& s, const Context& c) {
                Slot& sl = slot_of(W(s), slot_ref(c));
                sl.checked = true;
                // Placed but the tray camera lost it (slid, dropped): fill it again.
                if (sl.state == SlotState::Placed && !W(s).find(sl.part)) {
                  sl.state = SlotState::Pending;
                  sl.checked = false;
                }
              })}),
      })});
  lib.add(MethodTemplate{
      .name = "m_qc_deferred",
      .task = "check_part",
      .applicable = [](const Task&, const Values&,
                       const State& s) { return state_as<Belief>(s).blackout(); },
      .body = program({assign("check deferred (blackout)", [](State&, const Context&) {})})});

  // ---- discard(agv, part): pick a part from a tray and throw it away off the tray ----
  lib.add(MethodTemplate{
      .name = "m_throw_away",
      .task = "discard",
      .parameters = {"arm"},
      .params = [](const Task&, const State&) { return std::vector<Values>{{1}, {2}}; },
      .applicable =
          [=](const Task& t, const Values& p, const State& s) {
            const Belief& b = state_as<Belief>(s);
            const BeliefPart* part = b.find(I(t.args.at(1)));
            return part && arm_reaches_part(b, I(p[0]), *part, o);
          },
      .body = program(cat(
          {assign("unreserve, tries += 1", [](State& s, const Context& c) {
            if (BeliefPart* p = W(s).find(I(c.arg(1)))) {
              p->reserved = false;
              ++p->discard_tries;
            }
          })},
          cat(pick_steps([](const Context& c) { return I(c.param(0)); },
                         [](const Context& c) { return I(c.arg(1)); }, false, o, false),
              {
                  // Away from the tray across the discard area; the let-go event (run.cpp
                  // posts it when the moving cup is over the area) switches the suction off
                  // on the way, so the part falls there while the arm keeps moving.
                  assign("throw armed",
                         [](State& s, const Context& c) {
                           W(s).arm(I(c.param(0))).throw_state = ArmBelief::Throw::Armed;
                         }),
                  cmdf("move_above",
                       [](const Context& c) {
                         const Eigen::Vector3d x = discard_transit_end(I(c.param(0)));
                         return Values{c.param(0), x.x(), x.y(), x.z(), 0.0};
                       }),
                  while_(
                      [](const Context& c) {
                        const ArmBelief& a = B(c).arm(I(c.param(0)));
                        return a.throw_state == ArmBelief::Throw::Fired &&
                               B(c).time() - a.throw_fired_at < 2.0;
                      },
                      {cmd("wait", {0.1})}),
                  // No let-go on the way (e.g. a rollout without the run loop): let go here,
                  // over the area's far side.
                  if_([](const Context& c) { return B(c).arm(I(c.param(0))).held != 0; },
                      {assign("releasing",
                              [](State& s, const Context& c) {
                                W(s).arm(I(c.param(0))).releasing = true;
                              }),
                       cmdf("suction", [](const Context& c) { return Values{c.param(0), 0}; })}),
                  assign("part thrown away",
                         [](State& s, const Context& c) {
                           Belief& b = W(s);
                           const int id = I(c.arg(1));
                           for (auto& k : b.kits)
                             for (auto& sl : k.slots)
                               if (sl.state == SlotState::Placed && sl.part == id) {
                                 sl.state = SlotState::Pending;
                                 sl.part = 0;
                                 sl.checked = false;
                               }
                           b.mark_discarded(I(c.param(0)));
                           b.arm(I(c.param(0))).throw_state = ArmBelief::Throw::None;
                         }),
              })))});
  // Every arm's discard failed (a part that gives no grip, e.g. lying tilted on a tray wall):
  // leave it there rather than fail the kit, and with it the whole order. A faulty part that
  // fills a slot loses that slot (the next part would go on top of it); an unwanted one costs
  // only the all-products bonus.
  lib.add(MethodTemplate{
      .name = "m_leave_on_tray",
      .task = "discard",
      // Only once every arm that reaches it has tried (a planner must not choose it first).
      .applicable =
          [=](const Task& t, const Values&, const State& s) {
            const Belief& b = state_as<Belief>(s);
            const BeliefPart* part = b.find(I(t.args.at(1)));
            if (!part) return true;
            int reaching = 0;
            for (int arm : {1, 2}) reaching += arm_reaches_part(b, arm, *part, o) ? 1 : 0;
            return part->discard_tries >= reaching;
          },
      .body = program({assign("part left on the tray", [](State& s, const Context& c) {
        Belief& b = W(s);
        const int id = I(c.arg(1));
        BeliefPart* p = b.find(id);
        if (p) p->left = true;
        for (auto& k : b.kits)
          for (auto& sl : k.slots)
            if (sl.state == SlotState::Placed && sl.part == id && !k.cancelled) {
              sl.state = SlotState::Lost;
              sl.reason = "a faulty part there could not be removed";
              b.notes.push_back(fmt::format("{} shipment {} {} ({}): {}", k.order, k.shipment,
                                            sl.product.name, sl.product.type, sl.reason));
            }
        b.notes.push_back(fmt::format("agv{}: could not remove {} (part {}) from the tray; left "
                                      "there",
                                      I(c.arg(0)), p ? p->type : std::string("a part"), id));
      })})});

  // let_go(arm): the event of a discard transit over the discard area (run.cpp): suction off
  // while the transit goes on.
  lib.add(MethodTemplate{
      .name = "m_let_go",
      .task = "let_go",
      .body = program({
          assign("releasing", [](State& s, const Context& c) {
            W(s).arm(I(c.arg(0))).releasing = true;
          }),
          cmdf("suction", [](const Context& c) { return Values{c.arg(0), 0}; }),
          assign("thrown away", [](State& s, const Context& c) {
            ArmBelief& a = W(s).arm(I(c.arg(0)));
            W(s).mark_discarded(I(c.arg(0)));
            a.throw_state = ArmBelief::Throw::None;
          }),
      })});

  // clear_hands() alternative, needing no motion (so it works when no plan can start): let go
  // right there, over a bin or the floor, where the part is found again or lost. Never over a
  // tray: a part let go where a place just failed lies in (or tilted across) the slot and blocks
  // every later place of it (ARIAC qual_b_1 lost a pulley slot so); m_clear moves away first.
  auto over_tray = [](const Belief& b, int arm) {
    const Eigen::Vector3d tcp = b.arm(arm).tcp;
    for (int agv = 1; agv <= 2; ++agv) {
      const Eigen::Vector3d o = L::tray_origin(agv);
      if (std::abs(tcp.x() - o.x()) < L::kTraySizeX / 2 + 0.12 &&
          std::abs(tcp.y() - o.y()) < L::kTraySizeY / 2 + 0.12)
        return true;
    }
    return false;
  };
  lib.add(MethodTemplate{
      .name = "m_release_here",
      .task = "clear_hands",
      .applicable =
          [=](const Task&, const Values&, const State& s) {
            const Belief& b = state_as<Belief>(s);
            bool any = false;
            for (int arm : {1, 2}) {
              if (!b.arm(arm).gripping) continue;
              if (over_tray(b, arm)) return false;
              any = true;
            }
            return any;
          },
      .body = program({
          if_([](const Context& c) { return B(c).arm(1).gripping; },
              {assign("releasing", [](State& s, const Context&) { W(s).arm(1).releasing = true; }),
               cmd("suction", {1, 0}),
               assign("dropped", [](State& s, const Context&) { W(s).mark_discarded(1); })}),
          if_([](const Context& c) { return B(c).arm(2).gripping; },
              {assign("releasing", [](State& s, const Context&) { W(s).arm(2).releasing = true; }),
               cmd("suction", {2, 0}),
               assign("dropped", [](State& s, const Context&) { W(s).mark_discarded(2); })}),
      })});
  // ---- clear_hands(): throw away whatever an arm still holds (after an abort) ----
  // One arm's part: (back out straight up,) over the discard area, let go.
  auto clear_arm = [=](int arm, bool back_out) {
    std::vector<Stmt> body;
    if (back_out)
      body.push_back(retreat_lift([=](const Context&) { return arm; }, o));
    body.push_back(cmdf("move_above", [=](const Context&) {
      const Eigen::Vector3d x = throw_spot(arm);
      return Values{arm, x.x(), x.y(), x.z(), 0.0};
    }));
    body.push_back(
        assign("releasing", [=](State& s, const Context&) { W(s).arm(arm).releasing = true; }));
    body.push_back(cmd("suction", {arm, 0}));
    body.push_back(assign("dropped", [=](State& s, const Context&) { W(s).mark_discarded(arm); }));
    return if_([=](const Context& c) { return B(c).arm(arm).gripping; }, body);
  };
  lib.add(MethodTemplate{
      .name = "m_clear",
      .task = "clear_hands",
      .body = program({clear_arm(1, false), clear_arm(2, false)})});
  // The plan from where the arm is was refused (a failed place left the held part or the cup
  // touching a tray or a bin wall: "start in collision"): back out straight up first, a
  // Cartesian line that needs no plan, then as m_clear. Without it a failed place over a tray
  // failed clear_hands, and with it the whole order (ARIAC-like generated trials lost all of
  // their shipments so).
  lib.add(MethodTemplate{
      .name = "m_back_out",
      .task = "clear_hands",
      .applicable =
          [](const Task&, const Values&, const State& s) {
            const Belief& b = state_as<Belief>(s);
            return b.arm(1).gripping || b.arm(2).gripping;
          },
      .body = program({clear_arm(1, true), clear_arm(2, true)})});
}

acting::MethodLibrary make_library(const MethodOptions& options) {
  acting::MethodLibrary lib;
  register_methods(lib, options);
  return lib;
}

}  // namespace raekit::domain
