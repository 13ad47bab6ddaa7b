// The methods' preconditions and bindings, one named function each (raekit/domain/preconditions.hpp).
#include "raekit/domain/preconditions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "common.hpp"
#include "raekit/domain/reach.hpp"

namespace raekit::domain {

namespace L = sim::layout;

/// Height of the hand-over: the pulley (0.225 m across) held sideways clears the bin's parts.
constexpr double kHandoverZ = 1.25;
/// The thinnest part two cups can hold on its two faces at once: 5 cm (the pulley, 7 cm). Two
/// cups on a gear (1.2 cm) or a disk (2.3 cm) would touch rim to rim (ARIAC 2019 flips pulleys).
constexpr double kHandoverMinHeight = 0.05;

const Kit& kit_of(const Belief& b, const std::string& order, int s) {
  const Kit* k = b.kit(order, s);
  if (!k) throw std::runtime_error(fmt::format("no kit {} shipment {}", order, s));
  return *k;
}
Kit& kit_of(Belief& b, const std::string& order, int s) {
  return const_cast<Kit&>(kit_of(static_cast<const Belief&>(b), order, s));
}
const Slot& slot_of(const Belief& b, const SlotRef& r) {
  return kit_of(b, r.order, r.shipment).slots.at(r.slot);
}
Slot& slot_of(Belief& b, const SlotRef& r) {
  return kit_of(b, r.order, r.shipment).slots.at(r.slot);
}

bool out_of_time(const Belief& b, const MethodOptions& o) {
  return b.time_limit > 0 && b.time() > b.time_limit - o.time_reserve;
}
bool any_fetchable(const Belief& b, const std::string& type, const MethodOptions& o) {
  return !fetchable(b, 1, type, o).empty() || !fetchable(b, 2, type, o).empty();
}

// ---- arms as resources ----

bool near_other_spot(const Belief& b, int arm, double y, const MethodOptions& o) {
  // A spot past the other arm's: planned across it, every transit failed at the planning cap
  // (a generated 2019 finals trial: arm2 picked at y = 1.15 on arm1's side while arm1 at agv1
  // planned to five gaskets at y = -0.2..-0.6; 5 s of planning each, both tries of the slot
  // failed, "could not transfer a part").
  const auto& other = b.arm(3 - arm).work_y;
  if (!other) return false;
  const double ahead = arm == 1 ? y - *other : *other - y;  // how far on this arm's side
  return ahead < o.arm_spacing;
}

std::string arm_owner(int agv) { return fmt::format("kit@agv{}", agv); }

std::string slot_owner(const Belief& b, const SlotRef& r) {
  const Kit& k = kit_of(b, r.order, r.shipment);
  return k.agv ? arm_owner(k.agv) : std::string();
}

bool arm_free_for(const Belief& b, int arm, const std::string& owner) {
  const std::string& holder = b.arm(arm).owner;
  return holder.empty() || holder == owner;
}

// ---- build_kit ----

namespace {

/// Slots of `kit` that some arm reaches on AGV `agv`.
int reachable_slots(const Kit& kit, int agv) {
  int n = 0;
  for (std::size_t k = 0; k < kit.slots.size(); ++k)
    if (arm_reaches_slot(1, agv, kit, static_cast<int>(k)) ||
        arm_reaches_slot(2, agv, kit, static_cast<int>(k)))
      ++n;
  return n;
}

}  // namespace

std::vector<std::pair<int, int>> kit_round(const Belief& b, const std::string& order) {
  std::vector<std::pair<const Kit*, int>> picked;
  std::array<bool, 3> taken{false, false, false};
  auto take = [&](const Kit& k, int agv) {
    picked.push_back({&k, agv});
    taken[agv] = true;
  };
  for (const Kit& k : b.kits)  // bound kits stay on their AGV
    if (k.live_for(order) && k.agv && !taken[k.agv] && agv_free(b, k.agv, k)) take(k, k.agv);
  for (const Kit& k : b.kits) {  // then the kits that have one AGV to go on
    const auto allowed = allowed_agvs(k.destination);
    if (k.live_for(order) && !k.agv && allowed.size() == 1 && !taken[allowed[0]] &&
        agv_free(b, allowed[0], k))
      take(k, allowed[0]);
  }
  for (const Kit& k : b.kits) {  // then "any"
    if (!k.live_for(order) || k.agv || allowed_agvs(k.destination).size() == 1) continue;
    int best = 0, best_n = -1;
    for (int a : allowed_agvs(k.destination)) {
      if (taken[a] || !agv_free(b, a, k)) continue;
      const int n = reachable_slots(k, a);
      if (n > best_n) best = a, best_n = n;
    }
    if (best) take(k, best);
  }
  std::sort(picked.begin(), picked.end(),
            [](const auto& x, const auto& y) { return x.first->shipment < y.first->shipment; });
  std::vector<std::pair<int, int>> out;
  for (const auto& [k, a] : picked) out.push_back({k->shipment, a});
  return out;
}

bool yields_agv_when_paused(const Belief& b, const Kit& k, const MethodOptions& o) {
  if (b.time_limit <= 0 || !k.agv) return false;
  auto pending = [](const Kit& x) {
    return static_cast<int>(std::count_if(x.slots.begin(), x.slots.end(), [](const Slot& s) {
      return s.state == SlotState::Pending;
    }));
  };
  int kits = 0, slots = 0;
  bool wants_its_agv = false, blocked = false;
  for (const Kit& other : b.kits) {
    if (other.order == k.order || other.cancelled || other.finished || other.delivered ||
        b.pausing(other.order))
      continue;
    ++kits;
    slots += pending(other) + 1;  // + its delivery
    const auto allowed = allowed_agvs(other.destination);
    if (!other.agv && std::find(allowed.begin(), allowed.end(), k.agv) != allowed.end()) {
      wants_its_agv = true;
      // Every AGV it may go on is held: the paused order resumes only after it, so waiting
      // ends at the deadline (a generated finals trial: the priority order's kit for agv2
      // waited 180 s behind the paused kit there, and was never built).
      if (std::none_of(allowed.begin(), allowed.end(),
                       [&](int a) { return agv_free(b, a, other); }))
        blocked = true;
    }
  }
  if (blocked) return true;
  if (kits < 2 || !wants_its_agv) return false;
  const double left = b.time_limit - o.time_reserve - b.time();
  return (slots + pending(k)) * o.slot_time > left;
}

std::vector<int> agv_candidates(const Belief& b, const std::string& order, int shipment) {
  const Kit* k = b.kit(order, shipment);
  if (!k) return {};
  if (k->agv) return {k->agv};
  return allowed_agvs(k->destination);
}

bool can_build_on(const Belief& b, const std::string& order, int shipment, int agv) {
  const Kit* k = b.kit(order, shipment);
  if (!k || k->finished || !agv_free(b, agv, *k)) return false;
  if (k->agv) return true;
  // Only the near half of a tray is in reach: prefer the AGV where most slots are, among the
  // free ones (an interrupted order may hold the other).
  int best = 0;
  for (int a : allowed_agvs(k->destination))
    if (agv_free(b, a, *k)) best = std::max(best, reachable_slots(*k, a));
  return reachable_slots(*k, agv) == best;
}

// ---- fill_slot ----

bool slot_out_of_reach(const Belief& b, const SlotRef& r) {
  const Kit& k = kit_of(b, r.order, r.shipment);
  return !(k.agv &&
           (arm_reaches_slot(1, k.agv, k, r.slot) || arm_reaches_slot(2, k.agv, k, r.slot)));
}

int failed_transfers(const Slot& sl) { return sl.failures + (sl.attempts - sl.transfers); }

int demand_of_earlier_kits(const Belief& b, const SlotRef& r) {
  const std::string& type = slot_of(b, r).product.type;
  int n = 0;
  for (const Kit& k : b.kits) {
    if (!k.live_for(r.order) || k.shipment >= r.shipment || !k.agv) continue;
    for (const Slot& s : k.slots) n += s.state == SlotState::Pending && s.product.type == type;
  }
  return n;
}

namespace {

/// The good parts of `type` for pending slots: (to fetch, any_fetchable's, each once; on their
/// way to a slot, reserved or held: an earlier kit's transfer, its slot still pending).
std::pair<int, int> supply_of(const Belief& b, const std::string& type, const MethodOptions& o) {
  std::vector<int> ids = fetchable(b, 1, type, o);
  for (int id : fetchable(b, 2, type, o))
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  int going = 0;
  for (const auto& p : b.parts())
    if (p.type == type && !p.faulty && (p.reserved || p.where == Where::Held)) ++going;
  return {static_cast<int>(ids.size()), going};
}

}  // namespace

bool part_left_for(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  const auto [fetch, going] = supply_of(b, slot_of(b, r).product.type, o);
  if (fetch == 0) return false;
  const int demand = demand_of_earlier_kits(b, r);
  return demand == 0 || fetch + going > demand;
}

std::vector<std::pair<std::string, int>> deadline_deliveries(
    const Belief& b, const std::vector<std::string>& waiting, const MethodOptions& o) {
  std::vector<std::pair<std::string, int>> out;
  if (!out_of_time(b, o)) return out;
  for (const Kit& k : b.kits) {
    if (k.delivered || k.finished || k.cancelled || !k.agv) continue;
    if (std::find(waiting.begin(), waiting.end(), k.order) == waiting.end()) continue;
    if (k.holds_placed()) out.emplace_back(k.order, k.shipment);
  }
  return out;
}

bool can_fill(const Belief& b, const SlotRef& r, bool again, const MethodOptions& o) {
  const Slot& sl = slot_of(b, r);
  const bool after_failure = sl.attempts > sl.transfers;
  return !slot_out_of_reach(b, r) && after_failure == again && failed_transfers(sl) < 2 &&
         sl.attempts < o.max_attempts && part_left_for(b, r, o) && !out_of_time(b, o);
}

bool should_wait_for_part(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  const Slot& sl = slot_of(b, r);
  return !slot_out_of_reach(b, r) && !sl.waited && failed_transfers(sl) < 2 &&
         sl.attempts < o.max_attempts && !part_left_for(b, r, o) && !out_of_time(b, o) &&
         !reclaim_possible(b, r, o);
}

bool must_give_up(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  const Slot& sl = slot_of(b, r);
  if (slot_out_of_reach(b, r)) return false;
  if (sl.attempts >= o.max_attempts || failed_transfers(sl) >= 2 || out_of_time(b, o))
    return true;
  if (!sl.waited || part_left_for(b, r, o)) return false;
  // A part another kit gives scores more: tried first (after a failed transfer, either).
  return failed_transfers(sl) > 0 || !reclaim_possible(b, r, o);
}

// ---- m_reclaim ----

int order_weight(const Belief& b, const std::string& root, const MethodOptions& o) {
  for (const orders::Order& ord : b.orders)
    if (ord.replaces.empty()) return ord.id == root ? 1 : o.later_order_weight;
  return 1;
}

namespace {

/// kit_can_complete, and with `given` (not null) kit_can_complete_by_reclaim: a pending slot
/// with nothing left for it may take another tray's part, each once, never *given.
bool completes(const Belief& b, const Kit& k, int except, const int* given,
               const MethodOptions& o) {
  std::set<int> used;
  if (given) used.insert(*given);
  for (std::size_t i = 0; i < k.slots.size(); ++i) {
    const Slot& sl = k.slots[i];
    if (sl.state == SlotState::Lost) return false;
    if (sl.state != SlotState::Pending || static_cast<int>(i) == except) continue;
    const SlotRef r{k.order, k.shipment, static_cast<int>(i)};
    if (part_left_for(b, r, o) || belt_expects(b, sl.product.type, o)) continue;
    if (!given) return false;
    int donor = 0;
    for (const BeliefPart& p : b.parts())
      if (p.type == sl.product.type && !used.count(p.id) && donor_slot(b, r, p.id)) {
        donor = p.id;
        break;
      }
    if (!donor) return false;
    used.insert(donor);
  }
  return true;
}

}  // namespace

bool kit_can_complete(const Belief& b, const Kit& k, int except, const MethodOptions& o) {
  return completes(b, k, except, nullptr, o);
}

std::optional<SlotRef> donor_slot(const Belief& b, const SlotRef& r, int part) {
  const BeliefPart* p = b.find(part);
  if (!p || p->where != Where::Tray || p->faulty || p->reserved || p->left ||
      upside_down(p->pose))
    return std::nullopt;
  const Kit& mine = kit_of(b, r.order, r.shipment);
  for (const Kit& k : b.kits) {
    if (&k == &mine || !k.agv || k.agv != p->agv || k.finished || k.delivered || k.cancelled)
      continue;
    for (std::size_t i = 0; i < k.slots.size(); ++i) {
      const Slot& sl = k.slots[i];
      // Checked: a part the QC sensor has not seen may be faulty (ARIAC names them unseen).
      if (sl.state == SlotState::Placed && sl.part == part && sl.checked)
        return SlotRef{k.order, k.shipment, static_cast<int>(i)};
    }
  }
  return std::nullopt;
}

bool kit_can_complete_by_reclaim(const Belief& b, const Kit& k, int except, int given,
                                 const MethodOptions& o) {
  return completes(b, k, except, &given, o);
}

int reclaim_worth(const Belief& b, const SlotRef& to, const SlotRef& from, const MethodOptions& o) {
  const Kit& taker = kit_of(b, to.order, to.shipment);
  const Kit& giver = kit_of(b, from.order, from.shipment);
  auto worth = [&](const Kit& k, bool completes) {
    return order_weight(b, k.root, o) * (2 + (completes ? static_cast<int>(k.slots.size()) : 0));
  };
  const int given = slot_of(b, from).part;
  return worth(taker, kit_can_complete_by_reclaim(b, taker, to.slot, given, o)) -
         worth(giver, kit_can_complete(b, giver, -1, o));
}

std::vector<std::array<int, 3>> reclaim_bindings(const Belief& b, const SlotRef& r,
                                                 const MethodOptions& o) {
  std::vector<std::array<int, 3>> one_arm, relays;
  const std::string& type = slot_of(b, r).product.type;
  for (const BeliefPart& p : b.parts()) {
    if (p.type != type) continue;
    const auto from = donor_slot(b, r, p.id);
    if (!from || reclaim_worth(b, r, *from, o) <= 0) continue;
    for (int arm : {1, 2}) {
      if (!arm_reaches_part(b, arm, p, o)) continue;
      if (arm_reaches_slot_of(b, r, arm))
        one_arm.push_back({p.id, arm, arm});
      else if (arm_reaches_slot_of(b, r, 3 - arm))
        relays.push_back({p.id, arm, 3 - arm});
    }
  }
  one_arm.insert(one_arm.end(), relays.begin(), relays.end());
  return one_arm;
}

namespace {

/// can_reclaim's conditions on the slot alone (not on the binding).
bool slot_may_reclaim(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  const Slot& sl = slot_of(b, r);
  return o.reclaim && sl.state == SlotState::Pending && !slot_out_of_reach(b, r) &&
         failed_transfers(sl) < 2 && sl.attempts < o.max_attempts && !out_of_time(b, o) &&
         !part_left_for(b, r, o) && !(belt_expects(b, sl.product.type, o) && !sl.waited);
}

}  // namespace

bool can_reclaim(const Belief& b, const SlotRef& r, int part, int from, int to,
                 const MethodOptions& o) {
  if (!slot_may_reclaim(b, r, o)) return false;
  if (from != to && !handoff_spot(b, slot_of(b, r).product.type, nullptr)) return false;
  const std::array<int, 3> want{part, from, to};
  for (const auto& c : reclaim_bindings(b, r, o))
    if (c == want) return true;
  return false;
}

bool reclaim_possible(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  // can_reclaim for any binding, with the slot's checks and the bindings computed once.
  if (!slot_may_reclaim(b, r, o)) return false;
  const auto bindings = reclaim_bindings(b, r, o);
  if (std::any_of(bindings.begin(), bindings.end(), [](const auto& c) { return c[1] == c[2]; }))
    return true;
  return !bindings.empty() && handoff_spot(b, slot_of(b, r).product.type, nullptr);
}

// ---- transfer ----

bool arm_reaches_slot_of(const Belief& b, const SlotRef& r, int arm) {
  const Kit& k = kit_of(b, r.order, r.shipment);
  return k.agv && arm_reaches_slot(arm, k.agv, k, r.slot);
}

namespace {

/// Arm 1..2 can get a part of `type`: it fetches one now, or can wait for one on the belt.
bool can_get(const Belief& b, int arm, const std::string& type, const MethodOptions& o) {
  return !fetchable(b, arm, type, o).empty() || belt_awaitable(b, arm, type, o);
}

/// Both arms are free for the slot's kit (arm_free_for).
bool arms_free_for_slot(const Belief& b, const SlotRef& r, int a1, int a2) {
  const std::string owner = slot_owner(b, r);
  return arm_free_for(b, a1, owner) && arm_free_for(b, a2, owner);
}

/// m_direct(arm) whoever holds the arm.
bool direct_possible(const Belief& b, const SlotRef& r, int arm, const MethodOptions& o) {
  return arm_reaches_slot_of(b, r, arm) && can_get(b, arm, slot_of(b, r).product.type, o);
}

/// m_relay(from, to) whoever holds the arms.
bool relay_possible(const Belief& b, const SlotRef& r, int from, int to, const MethodOptions& o) {
  const std::string& type = slot_of(b, r).product.type;
  if (!arm_reaches_slot_of(b, r, to) || arm_reaches_slot_of(b, r, from)) return false;
  // Worth it only for a part the tray's arm cannot fetch itself.
  const auto mine = fetchable(b, to, type, o);
  for (int id : fetchable(b, from, type, o))
    if (std::find(mine.begin(), mine.end(), id) == mine.end()) return handoff_spot(b, type, nullptr);
  return false;
}

/// A flip between two arms could serve the slot: flips on, the target upside down, the part
/// type thick enough for two cups, two different arms.
bool flip_applies(const Slot& sl, int a1, int a2, const MethodOptions& o) {
  return o.flip_tries >= 1 && sl.product.flipped() && a1 != a2 &&
         can_be_handed_over(sl.product.type);
}

/// m_flip(giver, receiver) whoever holds the arms.
bool flip_possible(const Belief& b, const SlotRef& r, int giver, int receiver,
                   const MethodOptions& o) {
  const Slot& sl = slot_of(b, r);
  return flip_applies(sl, giver, receiver, o) && arm_reaches_slot_of(b, r, receiver) &&
         can_get(b, giver, sl.product.type, o);
}

/// m_flip_relay(arm, helper) whoever holds the arms.
bool flip_relay_possible(const Belief& b, const SlotRef& r, int arm, int helper,
                         const MethodOptions& o) {
  const Slot& sl = slot_of(b, r);
  if (!flip_applies(sl, arm, helper, o)) return false;
  if (flip_possible(b, r, helper, arm, o)) return false;  // the plain flip does it
  return arm_reaches_slot_of(b, r, arm) && can_get(b, arm, sl.product.type, o) &&
         handoff_spot(b, sl.product.type, nullptr);
}

bool any_flip_possible(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  for (int arm : {1, 2})
    if (flip_possible(b, r, 3 - arm, arm, o) || flip_relay_possible(b, r, arm, 3 - arm, o))
      return true;
  return false;
}

}  // namespace

bool can_flip(const Belief& b, const SlotRef& r, int giver, int receiver, const MethodOptions& o) {
  return arms_free_for_slot(b, r, giver, receiver) && flip_possible(b, r, giver, receiver, o);
}

bool can_flip_relay(const Belief& b, const SlotRef& r, int arm, int helper,
                    const MethodOptions& o) {
  return arms_free_for_slot(b, r, arm, helper) && flip_relay_possible(b, r, arm, helper, o);
}

bool flip_wanted(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  return slot_of(b, r).flips < o.flip_tries && any_flip_possible(b, r, o);
}

bool can_be_handed_over(const std::string& type) {
  return L::part_height(type) >= kHandoverMinHeight;
}

bool can_hand_over(const Belief& b, int giver, int receiver) {
  if (giver == receiver) return false;
  const ArmBelief &g = b.arm(giver), &r = b.arm(receiver);
  return g.held != 0 && g.gripping && r.held == 0 && !r.gripping;
}

Eigen::Vector3d handover_point() {
  return {L::kBinX, 0.0, kHandoverZ};
}

bool receiver_at_handover(const Belief& b, int receiver) {
  return (b.arm(receiver).tcp - handover_point()).norm() < 0.25;
}

bool hand_over_turn_applies(const Belief& b, int receiver, int turn) {
  return turn == 0 || receiver_at_handover(b, receiver);
}

bool can_transfer_direct(const Belief& b, const SlotRef& r, int arm, const MethodOptions& o) {
  return arm_free_for(b, arm, slot_owner(b, r)) && direct_possible(b, r, arm, o) &&
         !flip_wanted(b, r, o);
}

bool can_relay(const Belief& b, const SlotRef& r, int from, int to, const MethodOptions& o) {
  return arms_free_for_slot(b, r, from, to) && relay_possible(b, r, from, to, o) &&
         !flip_wanted(b, r, o);
}

bool transfer_waits_for_arm(const Belief& b, const SlotRef& r, const MethodOptions& o) {
  bool now = false, unclaimed = false;
  for (int arm : {1, 2}) {
    now = now || can_transfer_direct(b, r, arm, o) || can_relay(b, r, 3 - arm, arm, o) ||
          can_flip(b, r, 3 - arm, arm, o) || can_flip_relay(b, r, arm, 3 - arm, o);
    unclaimed = unclaimed || direct_possible(b, r, arm, o) ||
                relay_possible(b, r, 3 - arm, arm, o) || flip_possible(b, r, 3 - arm, arm, o) ||
                flip_relay_possible(b, r, arm, 3 - arm, o);
  }
  return unclaimed && !now;
}

int next_slot_to_fill(const Belief& b, const Kit& k, const MethodOptions& o) {
  // In file order a belt-only type's slot was filled only when its turn came, after the belt had
  // carried most of its parts away; with only "on the belt now" first, a kit choosing between
  // two passing parts began a 45 s relay and missed the rest of the stream (ARIAC 2019 qual_a_2:
  // five disks on the belt, one per shipment wanted, the second shipment's lost). Of the slots
  // with a part left, one that the arm on the kit's side can fill alone comes first: a slot
  // that needs the other arm (a relay) waits for it while that arm serves the other kit, built
  // at once (qual_a_2 again: agv2's first slot, a gasket only arm1 reaches, waited 35 s for arm1
  // and its relay ended at 80 s, with arm2 idle and the disks passing).
  const int own = k.agv;  // the arm on an AGV's side has its number
  int direct_slot = -1;
  int fetchable_slot = -1;
  int belt_soon_slot = -1;
  int first_slot = -1;
  for (std::size_t i = 0; i < k.slots.size(); ++i) {
    if (k.slots[i].state != SlotState::Pending) continue;
    if (first_slot < 0) first_slot = static_cast<int>(i);
    const std::string& type = k.slots[i].product.type;
    if (!belt_fetchable(b, 1, type, o).empty() || !belt_fetchable(b, 2, type, o).empty())
      return static_cast<int>(i);
    const SlotRef ref{k.order, k.shipment, static_cast<int>(i)};
    const bool left = part_left_for(b, ref, o);
    if (fetchable_slot < 0 && left) fetchable_slot = static_cast<int>(i);
    if (direct_slot < 0 && left && own && direct_possible(b, ref, own, o))
      direct_slot = static_cast<int>(i);
    if (belt_soon_slot < 0 && !left && belt_expects_within(b, type, o.belt_first_within))
      belt_soon_slot = static_cast<int>(i);
  }
  if (belt_soon_slot >= 0) return belt_soon_slot;
  if (direct_slot >= 0) return direct_slot;
  return fetchable_slot >= 0 ? fetchable_slot : first_slot;
}

// ---- get_part, pick_from ----

std::vector<int> fetchable_at(const Belief& b, int arm, const std::string& type, Where where,
                              const MethodOptions& o) {
  std::vector<int> out;
  for (int id : fetchable(b, arm, type, o))
    if (b.find(id)->where == where) out.push_back(id);
  // Parts within the span of the arm's rail first (a part beyond it is taken with the arm
  // stretched sideways, its links low over the next bin's wall: ARIAC sample_not_enough_products
  // with both arms at work, arm2 reaching into bin 5 touched bin 4), nearest the span first;
  // then, of those, parts away from where the other arm works (a part next to it waits for it).
  const double lo = L::kArmBaseY[arm - 1] - L::kRailTravel;
  const double hi = L::kArmBaseY[arm - 1] + L::kRailTravel;
  auto key = [&](int id) {  // (how far beyond, in 0.1 m steps; next to the other arm)
    const double y = b.predicted(*b.find(id)).y();
    const double beyond = std::max({0.0, lo - y, y - hi});
    return std::pair<int, bool>(static_cast<int>(beyond / 0.1), near_other_spot(b, arm, y, o));
  };
  std::stable_sort(out.begin(), out.end(), [&](int a, int c) { return key(a) < key(c); });
  return out;
}

bool can_take(const Belief& b, int arm, int part, Where where, const MethodOptions& o) {
  const BeliefPart* p = b.find(part);
  return p && p->where == where && !p->reserved && !p->faulty && arm_reaches_part(b, arm, *p, o);
}

bool stray_to_take_first(const Belief& b, int arm, const std::string& type,
                         const MethodOptions& o) {
  // An upside-down stray is not taken first: held by its underside it would be placed upside
  // down on an upright target. Nor one whose pick was tried: it may not be pickable where it
  // lies (on its edge, under another part), and the bins' parts are then as good.
  for (int id : fetchable_at(b, arm, type, Where::Tray, o)) {
    const BeliefPart* p = b.find(id);
    if (!upside_down(p->pose) && p->pick_tries == 0) return true;
  }
  return false;
}

bool pickable_from_bin(const Belief& b, int part) {
  const BeliefPart* p = b.find(part);
  return p && (p->where == Where::Bin || (p->where == Where::Tray && !p->ours));
}

bool pickable_from_belt(const Belief& b, int part) {
  const BeliefPart* p = b.find(part);
  return p && p->where == Where::Belt;
}

// ---- place_part, recover_part ----

bool can_place(const Belief& b, int arm) { return b.arm(arm).held != 0; }

bool can_recover_drop(const Belief& b, int arm) {
  return b.arm(arm).held == 0 && b.arm(arm).drops > 0;
}

std::vector<int> dropped_candidates(const Belief& b, int arm, const std::string& type,
                                    const MethodOptions& o) {
  std::vector<int> out;
  for (int id : fetchable(b, arm, type, o))
    if ((b.predicted(*b.find(id)) - b.arm(arm).drop_at).head<2>().norm() < 0.6) out.push_back(id);
  return out;
}

bool can_fetch_another(const Belief& b, int arm, const std::string& type,
                       const MethodOptions& o) {
  return !fetchable(b, arm, type, o).empty();
}

// ---- discard ----

bool can_throw_away(const Belief& b, int arm, int part, const MethodOptions& o, int agv) {
  const BeliefPart* p = b.find(part);
  if (!p || !arm_reaches_part(b, arm, *p, o)) return false;
  auto free = [&](int a) {
    return agv ? arm_free_for(b, a, arm_owner(agv)) : b.arm(a).owner.empty();
  };
  if (free(arm)) return true;
  // Claimed by another kit: only when no free arm reaches the part, and then m_throw_away's
  // claim waits for it. With no method applicable, the discard failed its kit, which then held
  // its AGV to the end (ARIAC 2019 qual_b_3 seed 2: a part dropped on agv1's tray while arm1
  // was the other kit's for a relay).
  const int other = arm == 1 ? 2 : 1;
  return agv != 0 && !(free(other) && arm_reaches_part(b, other, *p, o));
}

bool worth_putting_back(const Belief& b, int part, const MethodOptions& o) {
  const BeliefPart* p = b.find(part);
  if (!p || p->faulty || p->where != Where::Tray || out_of_time(b, o)) return false;
  int want = 0;
  for (const Kit& k : b.kits) {
    if (k.cancelled || k.finished || k.delivered) continue;
    for (const Slot& sl : k.slots)
      if (sl.state == SlotState::Pending && sl.product.type == p->type) ++want;
  }
  for (const auto& q : b.parts())
    if (q.type == p->type && !q.faulty && !q.left && (q.where == Where::Bin || q.where == Where::Held))
      --want;
  return want > 0;
}

int part_to_unload(const Belief& b, const Kit& k, const MethodOptions& o, SlotRef* taker) {
  if (!o.reclaim || !k.agv || k.finished || k.delivered || out_of_time(b, o)) return 0;
  auto takes = [&](const Kit& t) {
    return t.order != k.order && !t.cancelled && !t.finished && !t.delivered &&
           !b.pausing(t.order);
  };
  for (const Slot& sl : k.slots) {
    if (sl.state != SlotState::Placed) continue;
    const std::string& type = sl.product.type;
    // The other orders' pending slots of the type against the parts there are for them: the
    // parts to fetch (either arm, each once) and those on their way (reserved or held). A slot
    // counts each part once, not as part_left_for does (a part for each slot on its own).
    int want = 0;
    for (const Kit& t : b.kits)
      if (takes(t))
        for (const Slot& x : t.slots) want += x.state == SlotState::Pending && x.product.type == type;
    if (want == 0 || belt_expects(b, type, o)) continue;
    const auto [fetch, going] = supply_of(b, type, o);
    if (fetch + going >= want) continue;
    for (const Kit& t : b.kits) {
      if (!takes(t)) continue;
      for (std::size_t i = 0; i < t.slots.size(); ++i) {
        if (t.slots[i].state != SlotState::Pending || t.slots[i].product.type != type) continue;
        const SlotRef r{t.order, t.shipment, static_cast<int>(i)};
        const auto from = donor_slot(b, r, sl.part);
        if (!from || reclaim_worth(b, r, *from, o) <= 0) continue;
        for (int arm : {1, 2}) {
          if (!can_put_back(b, arm, sl.part, o, k.agv)) continue;
          if (taker) *taker = r;
          return sl.part;
        }
      }
    }
  }
  return 0;
}

bool can_put_back(const Belief& b, int arm, int part, const MethodOptions& o, int agv) {
  const BeliefPart* p = b.find(part);
  return p && worth_putting_back(b, part, o) && can_throw_away(b, arm, part, o, agv) &&
         stock_spot(b, arm, p->type, nullptr);
}

bool can_leave_on_tray(const Belief& b, int part, const MethodOptions& o) {
  const BeliefPart* p = b.find(part);
  if (!p) return true;
  int reaching = 0;
  for (int arm : {1, 2}) reaching += arm_reaches_part(b, arm, *p, o) ? 1 : 0;
  return p->discard_tries >= reaching;
}

// ---- clear_hands ----

bool over_tray(const Belief& b, int arm) {
  const Eigen::Vector3d tcp = b.arm(arm).tcp;
  for (int agv = 1; agv <= 2; ++agv) {
    const Eigen::Vector3d o = L::tray_origin(agv);
    if (std::abs(tcp.x() - o.x()) < L::kTraySizeX / 2 + 0.12 &&
        std::abs(tcp.y() - o.y()) < L::kTraySizeY / 2 + 0.12)
      return true;
  }
  return false;
}

bool clears_arm(const Belief& b, int arm, const std::string& owner) {
  return b.arm(arm).gripping && arm_free_for(b, arm, owner);
}

bool can_release_here(const Belief& b, const std::string& owner) {
  bool any = false;
  for (int arm : {1, 2}) {
    if (!clears_arm(b, arm, owner)) continue;
    if (over_tray(b, arm)) return false;
    any = true;
  }
  return any;
}

bool can_back_out(const Belief& b, const std::string& owner) {
  return clears_arm(b, 1, owner) || clears_arm(b, 2, owner);
}

// ---- stock_part ----

namespace {

/// Radius of a part's footprint seen from above (the circle around its outline).
double footprint(const std::string& type) {
  if (type == "gear_part") return L::kGearRadius;
  if (type == "pulley_part") return L::kPulleyRadius;
  if (type == "disk_part") return L::kDiskRadius;
  if (type == "piston_rod_part") return std::hypot(L::kPistonRodX, L::kPistonRodY) / 2;
  if (type == "gasket_part") return std::hypot(L::kGasketX, L::kGasketY) / 2;
  return 0.1;
}

}  // namespace

int stock_need(const Belief& b, const std::string& type, const MethodOptions& o) {
  // A type a live kit still wants is that kit's to fetch, from the belt itself when it must:
  // stored first, it is carried twice, and the arm stocking it is missing from the kits (ARIAC
  // qual_b_3: arm2 stored five parts the second order wanted, 92 -> 45 of 111, out of time).
  for (const Kit& k : b.kits) {
    if (k.cancelled || k.finished) continue;
    for (const Slot& sl : k.slots)
      if (sl.state == SlotState::Pending && sl.product.type == type) return 0;
  }
  int need = o.stock_spare;
  for (const auto& p : b.parts()) {
    if (p.type != type || p.faulty || p.left) continue;
    const bool on_its_way = p.where == Where::Held || (p.where == Where::Belt && p.reserved);
    if (p.where == Where::Bin || on_its_way) --need;
  }
  return need;
}

namespace {
/// m: a spot the arm could not reach above rules out its grid neighbours (5 cm) too.
constexpr double kUnreachableRadius = 0.06;
}  // namespace

bool stock_spot(const Belief& b, int arm, const std::string& type, Eigen::Vector3d* spot) {
  // The bins on the arm's side of the cell (the far ones only at a stretch, and a long way),
  // nearest the cup first: the shortest carry.
  std::array<int, 4> bins = arm == 1 ? std::array<int, 4>{3, 4, 5, 6} : std::array<int, 4>{1, 2, 3, 4};
  const double y = b.arm(arm).tcp.y();
  std::stable_sort(bins.begin(), bins.end(), [&](int i, int j) {
    return std::abs(L::kBinY[i - 1] - y) < std::abs(L::kBinY[j - 1] - y);
  });
  // A belt grasp that no camera saw may hold the part off the cup's centre by up to the cup's
  // radius: walls and neighbours are kept clear by that much more (a disk placed 0.15 m off a
  // bin's centre met the wall on the way down and the place stopped).
  const double margin = 0.02 + L::kCupRadius;
  const double r = footprint(type);
  const double room = L::kBinSize / 2 - r - margin;
  for (int bin : bins) {
    // On a 5 cm grid, the side nearest the rail first (the shortest reach), then the middle.
    for (double dx = std::floor(room / 0.05) * 0.05; dx >= -room; dx -= 0.05) {
      for (double dy0 = 0.0; dy0 <= room; dy0 += 0.05) {
        for (double dy : {dy0, -dy0}) {
          const Eigen::Vector3d p(L::kBinX + dx, L::kBinY[bin - 1] + dy, L::kBinFloorZ);
          bool free = true;
          for (const Eigen::Vector3d& u : b.arm(arm).unreachable_spots)
            if ((u - p).head<2>().norm() < kUnreachableRadius) free = false;
          for (const auto& q : b.parts()) {
            if (q.where == Where::Held || q.where == Where::Belt) continue;
            if ((b.predicted(q) - p).head<2>().norm() < r + footprint(q.type) + margin)
              free = false;
          }
          if (free && can_reach(arm, p + Eigen::Vector3d(0, 0, 0.08), 0.12)) {
            if (spot) *spot = p;
            return true;
          }
        }
      }
    }
  }
  return false;
}

double stock_min_y(int arm) { return L::kArmBaseY[arm - 1] - L::kRailTravel; }

int part_to_stock(const Belief& b, int arm, const MethodOptions& o) {
  const ArmBelief& a = b.arm(arm);
  if (o.stock_spare <= 0 || !a.owner.empty() || a.gripping || a.held || out_of_time(b, o))
    return 0;
  int best = 0;
  for (const auto& p : b.parts()) {
    if (p.where != Where::Belt || p.reserved || p.faulty) continue;
    if (stock_need(b, p.type, o) <= 0 || !arm_reaches_part(b, arm, p, o)) continue;
    // Caught where pick_steps would wait for it (plans beyond stock_min_y took the planner's
    // whole budget and failed).
    if (belt_intercept_y(b, arm, p, o) < stock_min_y(arm)) continue;
    if (!stock_spot(b, arm, p.type, nullptr)) continue;
    if (!best || b.predicted(p).y() < b.predicted(*b.find(best)).y()) best = p.id;
  }
  return best;
}

}  // namespace raekit::domain
