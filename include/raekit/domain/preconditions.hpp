#pragma once
/// The preconditions (and parameter bindings) of the kitting methods, one named function each,
/// over the Belief. The methods (src/domain/methods/*.cpp) are registered with these; they are
/// public so that tests can state a method's condition without running the engine. The method
/// each serves is named in its comment; docs/domain.md has the task tree.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "raekit/domain/belief.hpp"
#include "raekit/domain/methods.hpp"

namespace raekit::domain {

/// (order, shipment, slot): the arguments of fill_slot, transfer, check_part, and of place_part
/// after its arm.
struct SlotRef {
  std::string order;
  int shipment = 0, slot = 0;
};

/// The kit of (order id or root id, shipment); throws std::runtime_error when there is none.
[[nodiscard]] const Kit& kit_of(const Belief& b, const std::string& order, int shipment);
[[nodiscard]] Kit& kit_of(Belief& b, const std::string& order, int shipment);
/// The slot `r` names; throws std::runtime_error when its kit does not exist and
/// std::out_of_range when the slot does not.
[[nodiscard]] const Slot& slot_of(const Belief& b, const SlotRef& r);
[[nodiscard]] Slot& slot_of(Belief& b, const SlotRef& r);

/// Past the time limit less the reserve kept for delivering (no limit: never).
[[nodiscard]] bool out_of_time(const Belief& b, const MethodOptions& o);
/// Some arm can fetch a part of `type` now (fetchable()).
[[nodiscard]] bool any_fetchable(const Belief& b, const std::string& type, const MethodOptions& o);

// ---- arms as resources ----

/// The claim key of the kit on AGV `agv` (ArmBelief::owner): one live kit per AGV (agv_free),
/// so the AGV names the kit whose methods hold an arm. "kit@agv1".
[[nodiscard]] std::string arm_owner(int agv);
/// The claim key of the kit of (order, shipment): its AGV's (arm_owner), "" when unbound.
[[nodiscard]] std::string slot_owner(const Belief& b, const SlotRef& r);
/// y lies within o.arm_spacing of the spot where the other arm than `arm` works, or beyond it
/// (ArmBelief::work_y; never when it works nowhere). The arms share one rail line, arm 1 on
/// the +y side: neither passes the other, so a spot past the other arm's is as blocked as one
/// next to it.
[[nodiscard]] bool near_other_spot(const Belief& b, int arm, double y, const MethodOptions& o);
/// Arm 1..2 is free for `owner`: no kit claims it, or `owner` does.
[[nodiscard]] bool arm_free_for(const Belief& b, int arm, const std::string& owner);
/// The kits of order `order` to build now, at most one per AGV, each with its AGV (shipment,
/// agv), in shipment order: bound kits on their AGV if free, then kits allowed one AGV, then
/// "any" kits on a free AGV reaching the most of its slots (ties: the lower number).
[[nodiscard]] std::vector<std::pair<int, int>> kit_round(const Belief& b, const std::string& order);

// ---- build_kit ----

/// The kits to deliver now because the deadline has come (out_of_time): those of the orders in
/// `waiting` (paused for a higher-priority order, or not started) bound to an AGV, neither ended
/// nor delivered, with a part placed; as (order, shipment). Their build_kit stacks are gone, so
/// the order that paused them could run to the limit and they would never leave.
[[nodiscard]] std::vector<std::pair<std::string, int>> deadline_deliveries(
    const Belief& b, const std::vector<std::string>& waiting, const MethodOptions& o);

/// A kit paused for a higher-priority order gives up its AGV (it is delivered with what it
/// has) when the orders not paused have two or more kits still to build, one of which may go on
/// its AGV, and building theirs one at a time on the other AGV and then the rest of this one
/// would not fit in the time left before the reserve (each pending slot o.slot_time, and one
/// more per kit for its delivery): kept, it held the AGV while the priority order built its kits
/// one after the other and ran out of time (ARIAC 2019 qual_b_3: paused at 191 s on agv2, its
/// AGV held to the deadline, the priority order's second shipment 3 parts short). It always
/// gives it up when a kit of those orders may go on its AGV and on no free one: that kit waits
/// for it, and the paused order resumes only after that kit's order.
[[nodiscard]] bool yields_agv_when_paused(const Belief& b, const Kit& k, const MethodOptions& o);
/// A part on the tray of kit `k` (about to leave: complete, or paused and delivered with what it
/// has) that the pending slots of the other orders (not paused) want more of than there are
/// parts for them (to fetch, or on their way) while the belt expects none, worth more in one
/// of those slots than here (reclaim_worth, from k's slot: a priority order counts three
/// times), which an arm can put into a bin (can_put_back); 0 if none. The reclaim without the
/// donor tray, which leaves: the part goes into a bin first and the slot that wants it takes
/// it from there (generated finals trials: a complete kit left with the only two good gears
/// and the priority order's two shipments lacked one each, 42 points; another left with a
/// piston rod the priority order announced meanwhile lacked, 24). `taker` (not null) receives
/// the slot that wants it.
[[nodiscard]] int part_to_unload(const Belief& b, const Kit& k, const MethodOptions& o,
                                 SlotRef* taker = nullptr);
/// m_on_agv's bindings: the kit's AGV once bound, else the AGVs its destination allows (none
/// when the kit does not exist).
[[nodiscard]] std::vector<int> agv_candidates(const Belief& b, const std::string& order,
                                              int shipment);
/// m_on_agv(agv): the kit is not finished and `agv` is free for it; an unbound kit takes, among
/// the free allowed AGVs, one where some arm reaches the most slots (only the near half of a
/// tray is in reach).
[[nodiscard]] bool can_build_on(const Belief& b, const std::string& order, int shipment, int agv);

// ---- fill_slot ----

/// build_kit's choice of its next fill_slot: the pending slot of `k` to fill next (-1: none).
/// Belt parts pass and are gone while bin parts wait, so a slot whose type is on the belt now
/// comes first; then one whose type only the belt brings (no part left for it, part_left_for)
/// and the belt prior expects within o.belt_first_within (its arm is waiting when the part
/// passes); then one that the arm on the kit's side can fill alone (m_direct: no wait for the
/// other arm, which may serve the other kit); then one whose type some arm can fetch; else the
/// first (it waits, m_fill_wait).
[[nodiscard]] int next_slot_to_fill(const Belief& b, const Kit& k, const MethodOptions& o);
/// m_out_of_reach: no arm reaches the slot's target on its kit's AGV (or no AGV is bound).
[[nodiscard]] bool slot_out_of_reach(const Belief& b, const SlotRef& r);
/// Failed transfers of a slot so far: the accounted ones plus one that just failed (attempts
/// started but not ended with the part placed).
[[nodiscard]] int failed_transfers(const Slot& sl);
/// m_fill (`again` false) and m_fill_again (`again` true, right after a failed transfer): the
/// slot is reachable, fewer than 2 transfers failed, attempts are left, some arm can fetch a
/// part of its type, and there is time.
/// Pending slots of the slot's type in the kits of its order with a lower shipment number that
/// are built now (bound to an AGV, not ended): with both kits built at once, a scarce type goes
/// to the earlier shipment first, as it would one kit after the other (a complete shipment
/// scores its bonus; two short ones score none).
[[nodiscard]] int demand_of_earlier_kits(const Belief& b, const SlotRef& r);
/// A part of the slot's type is fetchable (any_fetchable) and more of them, counting those on
/// their way to a slot, than demand_of_earlier_kits.
[[nodiscard]] bool part_left_for(const Belief& b, const SlotRef& r, const MethodOptions& o);
[[nodiscard]] bool can_fill(const Belief& b, const SlotRef& r, bool again, const MethodOptions& o);
/// m_fill_wait: as m_fill, but no arm can fetch a part of the type now, the slot has not
/// waited yet, and no other kit's part can be taken instead (reclaim_possible: then the belt
/// prior expects none, so there is nothing to wait for).
[[nodiscard]] bool should_wait_for_part(const Belief& b, const SlotRef& r, const MethodOptions& o);
/// m_give_up: the slot is reachable but its attempts are spent, 2 transfers failed, it waited
/// in vain, or time is out. Having waited, not while another kit's part can be taken
/// (reclaim_possible) and no transfer of the slot failed yet: RAE chooses among applicable
/// methods arbitrarily, and gave up beside a reclaim that scored more (ARIAC
/// sample_not_enough_products seed 5: 16 of 22).
[[nodiscard]] bool must_give_up(const Belief& b, const SlotRef& r, const MethodOptions& o);

// ---- m_reclaim: a part from another kit's tray ----

/// The scorer's weight of the order with root id `root`: 1 for the first order announced, else
/// o.later_order_weight (ARIAC 2019/2020: a later order has priority and counts 3 times).
[[nodiscard]] int order_weight(const Belief& b, const std::string& root, const MethodOptions& o);
/// Kit `k` can still be completed (and score its all-products bonus): no slot lost, and every
/// pending slot but `except` (-1: none) has a part left (part_left_for) or one the belt prior
/// expects soon (belt_expects).
[[nodiscard]] bool kit_can_complete(const Belief& b, const Kit& k, int except,
                                    const MethodOptions& o);
/// The placed slot of another kit than `r`'s that part `part` fills: on its tray, quality-checked
/// good, upright, the kit bound, neither ended, delivered nor cancelled; nullopt when none.
[[nodiscard]] std::optional<SlotRef> donor_slot(const Belief& b, const SlotRef& r, int part);
/// As kit_can_complete, where a pending slot with no part left may also take a part of another
/// kit's tray (donor_slot), each part once and never `given` (the one being taken for `except`):
/// a kit short of two parts completes by two reclaims.
[[nodiscard]] bool kit_can_complete_by_reclaim(const Belief& b, const Kit& k, int except,
                                               int given, const MethodOptions& o);
/// Points gained less points lost when slot `to` takes the part of slot `from` (of another
/// kit), as the scorer weighs them (order_weight): each slot is worth its presence and pose
/// points (2); a kit that can then complete (kit_can_complete_by_reclaim without `to`) gains its
/// bonus (one point per product), and the giving kit loses its bonus if it could have
/// completed (kit_can_complete).
[[nodiscard]] int reclaim_worth(const Belief& b, const SlotRef& to, const SlotRef& from,
                                const MethodOptions& o);
/// m_reclaim's bindings (part, from, to): the parts on other kits' trays that slot `r` could take
/// (donor_slot) with a positive reclaim_worth, each with the arm `from` that picks it and the
/// arm `to` that places it; from == to (one arm) when the picking arm reaches the slot, first.
[[nodiscard]] std::vector<std::array<int, 3>> reclaim_bindings(const Belief& b, const SlotRef& r,
                                                               const MethodOptions& o);
/// m_reclaim(part, from, to): reclaiming is on (MethodOptions::reclaim); the slot is reachable
/// with fewer than 2 failed transfers, attempts and time left; no part is left for it
/// (part_left_for) and the belt prior expects none soon, or the slot waited for one in vain; and
/// (part, from, to) is one of reclaim_bindings, with a hand-off spot free for a relay.
[[nodiscard]] bool can_reclaim(const Belief& b, const SlotRef& r, int part, int from, int to,
                               const MethodOptions& o);
/// Some binding of reclaim_bindings passes can_reclaim: slot `r` may take another kit's part.
[[nodiscard]] bool reclaim_possible(const Belief& b, const SlotRef& r, const MethodOptions& o);

// ---- transfer ----

/// Arm 1..2 reaches the slot's target on its kit's (bound) AGV.
[[nodiscard]] bool arm_reaches_slot_of(const Belief& b, const SlotRef& r, int arm);
/// m_direct(arm): the arm is free for the slot's kit (arm_free_for), reaches the slot, and can
/// fetch a part of its type or wait for one on the belt (belt_awaitable).
[[nodiscard]] bool can_transfer_direct(const Belief& b, const SlotRef& r, int arm,
                                       const MethodOptions& o);
/// m_relay(from, to): both arms are free for the slot's kit, only `to` reaches the slot, `from`
/// can fetch a part of its type that `to` cannot, and a hand-off spot is free.
[[nodiscard]] bool can_relay(const Belief& b, const SlotRef& r, int from, int to,
                             const MethodOptions& o);
/// m_flip(giver, receiver): the slot's target is upside down, flips are on
/// (MethodOptions::flip_tries), the two arms are free for the slot's kit, `receiver` reaches the
/// slot, and `giver` can fetch a part of its type (or wait for one on the belt).
[[nodiscard]] bool can_flip(const Belief& b, const SlotRef& r, int giver, int receiver,
                            const MethodOptions& o);
/// m_flip_relay(arm, helper): as can_flip with `arm` both fetching and placing (it reaches the
/// slot and fetches a part of its type), `helper` turning the part over, and a hand-off spot free
/// where the helper puts it down upside down. Only when no giver but the tray's arm fetches one.
[[nodiscard]] bool can_flip_relay(const Belief& b, const SlotRef& r, int arm, int helper,
                                  const MethodOptions& o);
/// The slot's target is upside down and a flip could fill it (some giver and receiver, whoever
/// holds the arms), and fewer than MethodOptions::flip_tries flips of the slot were started:
/// m_direct and m_relay, which place a part upright, wait their turn. After the tries, or when
/// no flip can be made (one arm disabled, no part the other arm fetches), a part placed upright
/// keeps the type's presence point and the bonus (ARIAC's scorer loses only the pose point).
[[nodiscard]] bool flip_wanted(const Belief& b, const SlotRef& r, const MethodOptions& o);
/// A part of `type` is thick enough for two cups at once, one on each face (the pulley).
[[nodiscard]] bool can_be_handed_over(const std::string& type);
/// m_hand_over(giver, receiver): two arms, the giver holds a part, the receiver's cup is empty.
[[nodiscard]] bool can_hand_over(const Belief& b, int giver, int receiver);
/// The receiver's cup is at the hand-over (within 0.25 m of handover_point): a hand-over in one
/// turn was refused there, and Retry is choosing the next.
[[nodiscard]] bool receiver_at_handover(const Belief& b, int receiver);
/// m_hand_over(turn): the receiver's unturned cup (turn 0) first; the turned ones only in Retry,
/// after it was refused (receiver_at_handover). Turned by +-pi/2 the receiver's fourth link
/// passes the pulley's rim within a few millimetres: it touched it (unexpected contact), or the
/// held part's box met it in the planner's model afterwards, on 2 of 5 qual_b_1 seeds, where
/// the unturned hand-over succeeded.
[[nodiscard]] bool hand_over_turn_applies(const Belief& b, int receiver, int turn);
/// Where the cups meet in a hand-over, either way: midway between the rails' ends, over
/// the gap between bins 3 and 4, the part's axis along the rail (y). Over the giver's middle bin
/// (so that a part lost there falls into a bin) the receiver reached from the far end of its
/// rail, its links within the arm margin of the giver's (ARIAC qual_a_3: every advance refused).
[[nodiscard]] Eigen::Vector3d handover_point();
/// fill_slot's wait for an arm: no transfer method applies, but one would if the arms other
/// kits claim were free (so the slot waits instead of failing a transfer).
[[nodiscard]] bool transfer_waits_for_arm(const Belief& b, const SlotRef& r,
                                          const MethodOptions& o);

// ---- get_part, pick_from ----

/// m_from_bin / m_from_belt / m_from_tray's bindings: the parts of `type` at `where` that `arm`
/// can fetch.
[[nodiscard]] std::vector<int> fetchable_at(const Belief& b, int arm, const std::string& type,
                                            Where where, const MethodOptions& o);
/// m_from_bin(part) / m_from_belt(part) / m_from_tray(part): the part is at `where`, free, not
/// known faulty, and in the arm's reach.
[[nodiscard]] bool can_take(const Belief& b, int arm, int part, Where where,
                            const MethodOptions& o);
/// A stray of `type` that `arm` can fetch from a tray (dropped there, or placed off its target so
/// that the slot's check did not find it), lying upright, no pick of it tried since it was last
/// held. While one exists, get_part takes it (m_from_tray) and no other: it is the nearest part,
/// and one left on a slot's spot is in the way of every part placed there (ARIAC qual_b_1: a
/// pulley dropped or placed off its target, then a belt pulley fetched instead and pressed onto
/// it until the place failed twice).
[[nodiscard]] bool stray_to_take_first(const Belief& b, int arm, const std::string& type,
                                       const MethodOptions& o);
/// m_pick_bin: the known part is in a bin or a stray on a tray (the relay's hand-off).
[[nodiscard]] bool pickable_from_bin(const Belief& b, int part);
/// m_pick_belt: the known part is on the belt.
[[nodiscard]] bool pickable_from_belt(const Belief& b, int part);

// ---- place_part, recover_part ----

/// m_place / m_place_again: the arm holds a part.
[[nodiscard]] bool can_place(const Belief& b, int arm);
/// m_recover: the arm holds nothing and dropped a part on the way.
[[nodiscard]] bool can_recover_drop(const Belief& b, int arm);
/// m_repick_dropped's bindings: fetchable parts of `type` within 0.6 m (in x, y) of where the
/// arm dropped its part.
[[nodiscard]] std::vector<int> dropped_candidates(const Belief& b, int arm,
                                                  const std::string& type, const MethodOptions& o);
/// m_fetch_another: the arm can fetch another part of `type`.
[[nodiscard]] bool can_fetch_another(const Belief& b, int arm, const std::string& type,
                                     const MethodOptions& o);

// ---- discard ----

/// m_throw_away(arm): the part is believed and in the arm's reach, and the arm is free for the
/// kit on the tray's AGV `agv` (0: any free arm), or, for a tray's kit, claimed by another kit
/// while no free arm reaches the part (the method's claim waits for it).
[[nodiscard]] bool can_throw_away(const Belief& b, int arm, int part, const MethodOptions& o,
                                  int agv = 0);
/// m_put_back(arm): a tray part to discard that is better kept: not believed faulty, of a type
/// the live kits' pending slots want more of than the bins hold (good parts there and in
/// hands), and there is time left (out_of_time).
[[nodiscard]] bool worth_putting_back(const Belief& b, int part, const MethodOptions& o);
/// m_put_back(arm): worth_putting_back, the arm may take it (can_throw_away) and a bin spot on
/// its side is free for it (stock_spot). While any arm can, m_throw_away does not apply (RAE
/// chooses among applicable methods arbitrarily).
[[nodiscard]] bool can_put_back(const Belief& b, int arm, int part, const MethodOptions& o,
                                int agv);
/// m_leave_on_tray: every arm that reaches the part has tried to discard it (a planner must not
/// choose it first), or the part is no longer believed.
[[nodiscard]] bool can_leave_on_tray(const Belief& b, int part, const MethodOptions& o);

// ---- clear_hands ----

/// The cup of arm 1..2 is over a tray (with a 0.12 m margin).
[[nodiscard]] bool over_tray(const Belief& b, int arm);
/// clear_hands(owner): arm 1..2 is one to clear: it grips, and `owner` claims it or nobody does
/// (an arm another kit holds is that kit's to clear).
[[nodiscard]] bool clears_arm(const Belief& b, int arm, const std::string& owner = "");
/// m_release_here: some arm to clear (clears_arm), and none of those is over a tray (a part let
/// go there lies in the slot whose place just failed and blocks it).
[[nodiscard]] bool can_release_here(const Belief& b, const std::string& owner = "");
/// m_back_out: some arm to clear (clears_arm).
[[nodiscard]] bool can_back_out(const Belief& b, const std::string& owner = "");

// ---- stock_part (the conveyor as a source) ----

/// The claim key (ArmBelief::owner) of an arm storing a belt part in a bin.
inline constexpr const char* kStockOwner = "stock";
/// How many more good parts of `type` the bins should hold for orders still to come (a belt part
/// passes once): o.stock_spare less the good parts of it already in a bin or on their way
/// (held, or reserved on the belt); none while a live kit still wants the type (its own
/// methods fetch it).
[[nodiscard]] int stock_need(const Belief& b, const std::string& type, const MethodOptions& o);
/// A spot in a bin that arm 1..2 reaches where a part of `type` fits: no believed part within
/// the two footprints plus 2 cm, the bin's walls 2 cm clear; of the bins on the arm's side
/// (with the middle two), the one nearest the cup first; none within 6 cm of a spot the arm
/// could not reach above before (ArmBelief::unreachable_spots). False when there is none.
[[nodiscard]] bool stock_spot(const Belief& b, int arm, const std::string& type,
                              Eigen::Vector3d* spot);
/// The lowest belt y at which arm 1..2 catches a part to store (its rail's end: at the far end
/// of its belt reach the arm is stretched sideways, with a long carry back to the bins).
[[nodiscard]] double stock_min_y(int arm);
/// The belt part arm 1..2 should store in a bin now (m_stock), 0 for none: the arm is free and
/// empty-handed, the part is one it can catch (arm_reaches_part) of a type the bins need
/// (stock_need), where the pick would wait for it is not below stock_min_y, a spot for
/// it exists (stock_spot), and there is time left (out_of_time); of several, the one farthest
/// along the belt (it comes into reach first).
[[nodiscard]] int part_to_stock(const Belief& b, int arm, const MethodOptions& o);

}  // namespace raekit::domain
