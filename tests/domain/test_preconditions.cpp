// The methods' preconditions as named functions (raekit/domain/preconditions.hpp), on hand-built
// beliefs, and the order of the methods per task (RAE's order of preference).
#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "domain/helpers.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/preconditions.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::at;
using raekit::domain::testing::in_bin;
namespace L = raekit::sim::layout;

namespace {

/// An order of one shipment with one product of `type` at the tray's centre.
orders::Order one_product(const std::string& id, const std::string& type,
                          const std::string& destination = "any") {
  orders::Product p;
  p.name = "p0";
  p.type = type;
  orders::Order o;
  o.id = id;
  o.shipment_count = 1;
  o.destinations = {destination};
  o.products = {p};
  return o;
}

const SlotRef kSlot{"o", 0, 0};

/// Order `o` with one more product: a copy of its first, of `type`, named "p<index>".
orders::Order with_product(orders::Order o, const std::string& type) {
  orders::Product p = o.products.front();
  p.name = "p" + std::to_string(o.products.size());
  p.type = type;
  o.products.push_back(p);
  return o;
}

/// A gear placed by us at slot `slot` of kit `k` (bound), quality-checked; its belief id.
int place_checked_gear(Belief& b, Kit& k, int slot) {
  const Eigen::Vector3d x = L::tray_origin(k.agv) + k.slots[slot].product.pose.xyz;
  const int id = b.add_part("gear_part", at(x.x(), x.y(), x.z()), Where::Tray, k.agv);
  b.find(id)->ours = true;
  k.slots[slot].state = SlotState::Placed;
  k.slots[slot].part = id;
  k.slots[slot].checked = true;
  return id;
}

/// The belt camera saw a gear at y = 3.4 at 10, 22 and 34 s (arrivals 7, 19, 31 s, the next
/// expected at 43 s); those gears have passed (gone from the belief). The time is then 35 s.
void gears_passed_on_the_belt(Belief& b) {
  for (double t : {10.0, 22.0, 34.0}) {
    b.set_time(t);
    b.observe({raekit::domain::testing::report("logical_camera_belt", t,
                                               {{"gear_part", at(L::kBeltX, 3.4, L::kBeltTopZ)}})});
  }
  std::vector<int> gone;
  for (const auto& p : b.parts())
    if (p.where == Where::Belt) gone.push_back(p.id);
  for (int id : gone) b.remove_part(id);
  b.set_time(35.0);
}

}  // namespace

// The split of the methods into one file per family must keep each task's methods in their
// order: RAE (FirstSelector) takes the first applicable one.
TEST(MethodOrder, EachTaskKeepsItsMethodsInOrder) {
  const acting::MethodLibrary lib = make_library();
  const std::map<std::string, std::vector<std::string>> expected = {
      {"fulfil_order", {"m_fulfil"}},
      {"build_kit", {"m_on_agv"}},
      {"deliver_kit", {"m_deliver"}},
      {"fill_slot", {"m_out_of_reach", "m_fill", "m_fill_again", "m_reclaim", "m_fill_wait",
                     "m_give_up"}},
      {"transfer", {"m_direct", "m_relay", "m_flip", "m_flip_relay"}},
      {"hand_over", {"m_hand_over"}},
      {"get_part", {"m_await_belt", "m_from_tray", "m_from_bin", "m_from_belt"}},
      {"pick_from", {"m_pick_bin", "m_pick_belt"}},
      {"place_part", {"m_place", "m_place_again", "m_recover"}},
      {"recover_part", {"m_repick_dropped", "m_fetch_another"}},
      {"check_part", {"m_qc_sense", "m_qc_deferred"}},
      {"discard", {"m_put_back", std::string(kThrowAwayMethod), "m_leave_on_tray"}},
      {"let_go", {"m_let_go"}},
      {"clear_hands", {"m_release_here", "m_clear", "m_back_out"}},
      {"stock_part", {"m_stock"}},
  };
  for (const auto& [task, names] : expected) {
    std::vector<std::string> got;
    for (const auto& m : lib.methods(task)) got.push_back(m.name);
    EXPECT_EQ(got, names) << task;
  }
}

TEST(Preconditions, OutOfTimeKeepsTheDeliveryReserve) {
  Belief b;
  MethodOptions o;
  b.set_time(1000.0);
  EXPECT_FALSE(out_of_time(b, o)) << "no time limit";
  b.time_limit = 100.0;
  b.set_time(100.0 - o.time_reserve - 1.0);
  EXPECT_FALSE(out_of_time(b, o));
  b.set_time(100.0 - o.time_reserve + 1.0);
  EXPECT_TRUE(out_of_time(b, o));
}

TEST(Preconditions, BuildKitOnTheAllowedFreeAgv) {
  Belief b;
  b.announce(one_product("o", "gear_part", "agv2"));
  EXPECT_EQ(agv_candidates(b, "o", 0), std::vector<int>{2});
  EXPECT_TRUE(can_build_on(b, "o", 0, 2));
  EXPECT_TRUE(agv_candidates(b, "nope", 0).empty());
  EXPECT_FALSE(can_build_on(b, "nope", 0, 1));
  // Another order's live kit holds agv2: not free.
  b.announce(one_product("p", "gear_part", "agv2"));
  b.kits[0].agv = 2;
  EXPECT_FALSE(can_build_on(b, "p", 0, 2));
  // Bound: only its AGV is a candidate; finished: no longer applicable.
  EXPECT_EQ(agv_candidates(b, "o", 0), std::vector<int>{2});
  b.kits[0].finished = true;
  EXPECT_FALSE(can_build_on(b, "o", 0, 2));
  EXPECT_TRUE(can_build_on(b, "p", 0, 2)) << "a finished kit frees its AGV";
}

TEST(Preconditions, FillWaitThenGiveUpThenFillAgain) {
  Belief b;
  MethodOptions o;
  b.announce(one_product("o", "pulley_part"));
  EXPECT_TRUE(slot_out_of_reach(b, kSlot)) << "no AGV bound yet";
  b.kits[0].agv = 1;
  ASSERT_FALSE(slot_out_of_reach(b, kSlot));
  // No pulley anywhere: wait for one (once), then give up.
  EXPECT_FALSE(can_fill(b, kSlot, false, o));
  EXPECT_TRUE(should_wait_for_part(b, kSlot, o));
  EXPECT_FALSE(must_give_up(b, kSlot, o));
  Slot& sl = b.kits[0].slots[0];
  sl.waited = true;
  EXPECT_FALSE(should_wait_for_part(b, kSlot, o));
  EXPECT_TRUE(must_give_up(b, kSlot, o));
  // A pulley in reach: fill; right after a failed transfer, fill again instead.
  b.add_part("pulley_part", in_bin(5), Where::Bin, 5);
  EXPECT_TRUE(can_fill(b, kSlot, false, o));
  EXPECT_FALSE(can_fill(b, kSlot, true, o));
  EXPECT_FALSE(must_give_up(b, kSlot, o));
  sl.attempts = 1;
  EXPECT_EQ(failed_transfers(sl), 1);
  EXPECT_FALSE(can_fill(b, kSlot, false, o));
  EXPECT_TRUE(can_fill(b, kSlot, true, o));
  // Two failed transfers: give up.
  sl.failures = 1;
  EXPECT_FALSE(can_fill(b, kSlot, true, o));
  EXPECT_TRUE(must_give_up(b, kSlot, o));
  EXPECT_THROW((void)can_fill(b, SlotRef{"nope", 0, 0}, false, o), std::runtime_error);
}

// build_kit's next slot: on the belt now, then belt-only and expected soon, then fetchable,
// then the first pending.
TEST(Preconditions, TheNextSlotIsTheOneWhosePartWouldPassFirst) {
  MethodOptions o;
  Belief b;
  b.announce(with_product(one_product("o", "pulley_part"), "gear_part"));
  b.kits[0].agv = 1;
  b.add_part("pulley_part", in_bin(5), Where::Bin, 5);
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), 0) << "gears nowhere, none expected: the pulley";
  gears_passed_on_the_belt(b);  // the next gear expected at 43 s
  ASSERT_TRUE(belt_expects_within(b, "gear_part", 8.5));
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), 1)
      << "only the belt brings gears, one in 8 s: the gear's slot, before the pulley in the bin";
  o.belt_first_within = 5.0;
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), 0) << "the next gear too far off: the pulley";
  o.belt_first_within = 15.0;
  const int binned = b.add_part("gear_part", in_bin(6), Where::Bin, 6);
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), 0) << "a gear in a bin waits: file order";
  b.remove_part(binned);
  b.add_part("gear_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  o.belt_first_within = 5.0;
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), 1) << "a gear on the belt now comes first";
  b.kits[0].slots[1].state = SlotState::Placed;
  b.kits[0].slots[0].state = SlotState::Placed;
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), -1) << "nothing pending";
}

// Of the slots with a part left, one the arm on the kit's side fills alone comes before one
// that needs the other arm (a relay), which may be serving the other kit.
TEST(Preconditions, TheNextSlotIsOneTheKitsOwnArmFillsAlone) {
  MethodOptions o;
  Belief b;
  b.announce(with_product(one_product("o", "gasket_part", "agv2"), "pulley_part"));
  b.kits[0].agv = 2;
  const int gasket = b.add_part("gasket_part", in_bin(6), Where::Bin, 6);
  const int pulley = b.add_part("pulley_part", in_bin(1), Where::Bin, 1);
  ASSERT_FALSE(arm_reaches_part(b, 2, *b.find(gasket), o));
  ASSERT_TRUE(arm_reaches_part(b, 1, *b.find(gasket), o));
  ASSERT_TRUE(arm_reaches_part(b, 2, *b.find(pulley), o));
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), 1)
      << "the pulley (arm2 alone) before the gasket (a relay from arm1)";
  b.kits[0].slots[1].state = SlotState::Placed;
  EXPECT_EQ(next_slot_to_fill(b, b.kits[0], o), 0) << "then the relay";
}

TEST(Preconditions, DirectTransferNeedsTheTrayArmAndAPart) {
  Belief b;
  MethodOptions o;
  b.announce(one_product("o", "gear_part"));
  b.kits[0].agv = 1;
  EXPECT_TRUE(arm_reaches_slot_of(b, kSlot, 1));
  EXPECT_FALSE(arm_reaches_slot_of(b, kSlot, 2)) << "agv1's tray is beyond arm2";
  EXPECT_FALSE(can_transfer_direct(b, kSlot, 1, o)) << "no gear";
  b.add_part("gear_part", in_bin(1), Where::Bin, 1);  // arm2 only
  EXPECT_FALSE(can_transfer_direct(b, kSlot, 1, o));
  EXPECT_TRUE(can_relay(b, kSlot, 2, 1, o));
  EXPECT_FALSE(can_relay(b, kSlot, 1, 2, o)) << "arm2 does not reach the slot";
  b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_TRUE(can_transfer_direct(b, kSlot, 1, o));
}

namespace {

/// One upside-down pulley (roll pi) on agv2, whose tray only arm2 reaches.
Belief flipped_pulley_on_agv2() {
  Belief b;
  orders::Order o = one_product("o", "pulley_part");
  o.products[0].pose.rpy = Eigen::Vector3d(std::numbers::pi, 0, 0);
  b.announce(o);
  b.kits[0].agv = 2;
  return b;
}

}  // namespace

// An upside-down target: the arm that fetches the part (the giver) hands it to the tray's arm
// (the receiver). While a flip can be made, the methods that place a part upright wait; after
// flip_tries flips, or with flips off, they apply again (presence and bonus kept).
TEST(Preconditions, AFlippedTargetIsFlippedWhileAFlipCanBeMade) {
  MethodOptions o;
  Belief b = flipped_pulley_on_agv2();
  EXPECT_FALSE(flip_wanted(b, kSlot, o)) << "no pulley";
  b.add_part("pulley_part", in_bin(6), Where::Bin, 6);  // arm1's side only
  EXPECT_TRUE(flip_wanted(b, kSlot, o));
  EXPECT_TRUE(can_flip(b, kSlot, 1, 2, o));
  EXPECT_FALSE(can_flip(b, kSlot, 2, 1, o)) << "arm1 does not reach agv2's tray";
  EXPECT_FALSE(can_relay(b, kSlot, 1, 2, o)) << "would place it upright";
  EXPECT_FALSE(can_flip_relay(b, kSlot, 2, 1, o)) << "arm2 fetches no pulley";
  EXPECT_FALSE(transfer_waits_for_arm(b, kSlot, o));
  b.arm(1).owner = "someone else";
  EXPECT_FALSE(can_flip(b, kSlot, 1, 2, o));
  EXPECT_TRUE(transfer_waits_for_arm(b, kSlot, o)) << "the flip waits for the giver";
  b.arm(1).owner.clear();
  b.kits[0].slots[0].flips = 1;  // flip_tries (1) spent: upright
  EXPECT_FALSE(flip_wanted(b, kSlot, o));
  EXPECT_FALSE(can_flip(b, kSlot, 1, 2, o) && flip_wanted(b, kSlot, o));
  EXPECT_TRUE(can_relay(b, kSlot, 1, 2, o));
  MethodOptions never;
  never.flip_tries = 0;
  Belief c = flipped_pulley_on_agv2();
  c.add_part("pulley_part", in_bin(6), Where::Bin, 6);
  EXPECT_FALSE(flip_wanted(c, kSlot, never));
  EXPECT_FALSE(can_flip(c, kSlot, 1, 2, never));
  EXPECT_TRUE(can_relay(c, kSlot, 1, 2, never));
}

// The pulleys only the tray's arm fetches: it picks one and has the other arm turn it over
// (m_flip_relay), unless the plain flip can be made.
TEST(Preconditions, APartOnlyTheTraysArmFetchesIsTurnedOverByTheOther) {
  MethodOptions o;
  Belief b = flipped_pulley_on_agv2();
  b.add_part("pulley_part", in_bin(1), Where::Bin, 1);  // arm2's side only
  EXPECT_TRUE(flip_wanted(b, kSlot, o));
  EXPECT_TRUE(can_flip_relay(b, kSlot, 2, 1, o));
  EXPECT_FALSE(can_flip_relay(b, kSlot, 1, 2, o));
  EXPECT_FALSE(can_flip(b, kSlot, 1, 2, o)) << "arm1 fetches no pulley";
  EXPECT_FALSE(can_transfer_direct(b, kSlot, 2, o)) << "would place it upright";
  b.add_part("pulley_part", in_bin(5), Where::Bin, 5);
  EXPECT_TRUE(can_flip(b, kSlot, 1, 2, o));
  EXPECT_FALSE(can_flip_relay(b, kSlot, 2, 1, o)) << "the plain flip does it";
  // Upright targets never flip.
  Belief up;
  up.announce(one_product("o", "pulley_part"));
  up.kits[0].agv = 2;
  up.add_part("pulley_part", in_bin(5), Where::Bin, 5);
  EXPECT_FALSE(flip_wanted(up, kSlot, o));
  EXPECT_FALSE(can_flip(up, kSlot, 1, 2, o));
  // Too thin for two cups at once: a gear is placed upright.
  EXPECT_TRUE(can_be_handed_over("pulley_part"));
  for (const char* t : {"gear_part", "disk_part", "gasket_part", "piston_rod_part"})
    EXPECT_FALSE(can_be_handed_over(t)) << t;
  Belief gear;
  orders::Order og = one_product("o", "gear_part");
  og.products[0].pose.rpy = Eigen::Vector3d(std::numbers::pi, 0, 0);
  gear.announce(og);
  gear.kits[0].agv = 2;
  gear.add_part("gear_part", in_bin(6), Where::Bin, 6);
  EXPECT_FALSE(flip_wanted(gear, kSlot, o));
  EXPECT_TRUE(can_relay(gear, kSlot, 1, 2, o));
}

// m_hand_over: the giver holds a part (believed and gripped), the receiver's cup is empty.
TEST(Preconditions, HandOverFromAGivingArmToAnEmptyOne) {
  Belief b;
  const int id = b.add_part("pulley_part", in_bin(5), Where::Bin, 5);
  EXPECT_FALSE(can_hand_over(b, 1, 2));
  b.set_arm(1, true, {}, Eigen::Vector3d::Zero());
  b.mark_held(1, id);
  EXPECT_TRUE(can_hand_over(b, 1, 2));
  EXPECT_FALSE(can_hand_over(b, 2, 1));
  EXPECT_FALSE(can_hand_over(b, 1, 1));
  b.set_arm(2, true, {}, Eigen::Vector3d::Zero());
  EXPECT_FALSE(can_hand_over(b, 1, 2)) << "the receiver grips something";
  // Midway between the rails' ends, where both arms reach with their links apart.
  EXPECT_DOUBLE_EQ(handover_point().y(), 0.0);
}

// m_hand_over(turn): unturned first; the turned ones only in Retry, with the receiver still at
// the hand-over where the unturned one was refused.
TEST(Preconditions, HandOverTurnsUnturnedFirst) {
  Belief b;
  b.set_arm(2, false, {}, Eigen::Vector3d(L::kBinX, -1.0, 1.2));
  EXPECT_FALSE(receiver_at_handover(b, 2));
  EXPECT_TRUE(hand_over_turn_applies(b, 2, 0));
  EXPECT_FALSE(hand_over_turn_applies(b, 2, 1));
  EXPECT_FALSE(hand_over_turn_applies(b, 2, 2));
  // Its cup 6 cm short of a pulley's underside at the point: a refused advance left it there.
  b.set_arm(2, false, {}, handover_point() - Eigen::Vector3d(0, 0.035 + 0.004 + 0.06, 0));
  EXPECT_TRUE(receiver_at_handover(b, 2));
  for (int turn : {0, 1, 2}) EXPECT_TRUE(hand_over_turn_applies(b, 2, turn)) << turn;
}

TEST(Preconditions, PartsByWhereTheyAre) {
  Belief b;
  MethodOptions o;
  const int bin = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  const int belt = b.add_part("gear_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  EXPECT_EQ(fetchable_at(b, 1, "gear_part", Where::Bin, o), std::vector<int>{bin});
  EXPECT_EQ(fetchable_at(b, 1, "gear_part", Where::Belt, o), std::vector<int>{belt});
  EXPECT_TRUE(can_take(b, 1, bin, Where::Bin, o));
  EXPECT_FALSE(can_take(b, 1, bin, Where::Belt, o)) << "not where the method fetches from";
  b.find(bin)->reserved = true;
  EXPECT_FALSE(can_take(b, 1, bin, Where::Bin, o));
  EXPECT_TRUE(pickable_from_bin(b, bin));
  EXPECT_FALSE(pickable_from_bin(b, belt));
  EXPECT_TRUE(pickable_from_belt(b, belt));
  EXPECT_FALSE(pickable_from_belt(b, 999));
}

TEST(Preconditions, PlaceWhileHoldingRecoverAfterADrop) {
  Belief b;
  const int id = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_FALSE(can_place(b, 1));
  EXPECT_FALSE(can_recover_drop(b, 1));
  b.mark_held(1, id);
  EXPECT_TRUE(can_place(b, 1));
  b.arm(1).held = 0;
  b.arm(1).drops = 1;
  EXPECT_FALSE(can_place(b, 1));
  EXPECT_TRUE(can_recover_drop(b, 1));
  EXPECT_FALSE(can_recover_drop(b, 2));
}

// m_leave_on_tray must not come before every reaching arm tried m_throw_away.
TEST(Preconditions, LeaveOnTrayOnlyOnceEveryReachingArmTried) {
  Belief b;
  MethodOptions o;
  EXPECT_TRUE(can_leave_on_tray(b, 42, o)) << "a part no longer believed";
  EXPECT_FALSE(can_throw_away(b, 1, 42, o));
  const int id = b.add_part("gear_part", at(L::tray_origin(1).x(), L::tray_origin(1).y() + 0.1,
                                            L::kTrayZ),
                            Where::Tray, 1);
  int reaching = 0;
  for (int arm : {1, 2}) reaching += can_throw_away(b, arm, id, o) ? 1 : 0;
  ASSERT_GE(reaching, 1);
  for (int tries = 0; tries < reaching; ++tries) {
    b.find(id)->discard_tries = tries;
    EXPECT_FALSE(can_leave_on_tray(b, id, o)) << tries << " tries";
  }
  b.find(id)->discard_tries = reaching;
  EXPECT_TRUE(can_leave_on_tray(b, id, o));
}

TEST(Preconditions, ReleaseHereOnlyAwayFromTheTrays) {
  Belief b;
  EXPECT_FALSE(can_release_here(b)) << "nothing held";
  EXPECT_FALSE(can_back_out(b));
  b.set_arm(1, true, {}, L::tray_origin(1) + Eigen::Vector3d(0.1, 0.1, 0.1));
  EXPECT_TRUE(over_tray(b, 1));
  EXPECT_FALSE(can_release_here(b));
  EXPECT_TRUE(can_back_out(b));
  b.set_arm(1, true, {}, in_bin(5).xyz + Eigen::Vector3d(0, 0, 0.2));
  EXPECT_FALSE(over_tray(b, 1));
  EXPECT_TRUE(can_release_here(b));
  b.set_arm(2, true, {}, L::tray_origin(2) + Eigen::Vector3d(-0.2, 0.3, 0.1));
  EXPECT_FALSE(can_release_here(b)) << "the other arm grips over a tray";
}

// ---- arms as resources (issue 19) ----

/// An order of two shipments of one `type` product each, for `dest0` and `dest1`.
orders::Order two_kits(const std::string& id, const std::string& dest0,
                       const std::string& dest1) {
  orders::Order o = one_product(id, "gear_part");
  o.shipment_count = 2;
  o.destinations = {dest0, dest1};
  return o;
}

TEST(ArmClaims, AnArmIsFreeForItsOwnerAndForNobodyElse) {
  Belief b;
  EXPECT_EQ(arm_owner(1), "kit@agv1");
  EXPECT_TRUE(arm_free_for(b, 1, arm_owner(1)));
  EXPECT_TRUE(arm_free_for(b, 1, "")) << "unclaimed: free for anyone";
  b.arm(1).owner = arm_owner(1);
  EXPECT_TRUE(arm_free_for(b, 1, arm_owner(1)));
  EXPECT_FALSE(arm_free_for(b, 1, arm_owner(2)));
  EXPECT_FALSE(arm_free_for(b, 1, ""));
  EXPECT_TRUE(arm_free_for(b, 2, arm_owner(2)));
}

TEST(ArmClaims, DirectTransferNeedsItsArmUnclaimedByAnotherKit) {
  Belief b;
  MethodOptions o;
  b.announce(one_product("o", "gear_part"));
  b.kits[0].agv = 1;
  EXPECT_EQ(slot_owner(b, kSlot), "kit@agv1");
  b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  ASSERT_TRUE(can_transfer_direct(b, kSlot, 1, o));
  b.arm(1).owner = arm_owner(2);
  EXPECT_FALSE(can_transfer_direct(b, kSlot, 1, o)) << "arm1 works the kit on agv2";
  EXPECT_TRUE(transfer_waits_for_arm(b, kSlot, o)) << "it would go, were arm1 free: wait";
  b.arm(1).owner = arm_owner(1);
  EXPECT_TRUE(can_transfer_direct(b, kSlot, 1, o)) << "our own claim";
  EXPECT_FALSE(transfer_waits_for_arm(b, kSlot, o));
}

TEST(ArmClaims, RelayNeedsBothArmsFree) {
  Belief b;
  MethodOptions o;
  b.announce(one_product("o", "gear_part"));
  b.kits[0].agv = 1;
  b.add_part("gear_part", in_bin(1), Where::Bin, 1);  // arm2 only
  ASSERT_TRUE(can_relay(b, kSlot, 2, 1, o));
  EXPECT_FALSE(transfer_waits_for_arm(b, kSlot, o));
  b.arm(2).owner = arm_owner(2);
  EXPECT_FALSE(can_relay(b, kSlot, 2, 1, o)) << "arm2 is the other kit's";
  EXPECT_TRUE(transfer_waits_for_arm(b, kSlot, o));
  b.arm(2).owner.clear();
  b.arm(1).owner = arm_owner(2);
  EXPECT_FALSE(can_relay(b, kSlot, 2, 1, o)) << "arm1 is the other kit's";
  // Nothing to transfer at all: no wait either (the slot's methods decide).
  b.arm(1).owner.clear();
  Belief none;
  none.announce(one_product("o", "gear_part"));
  none.kits[0].agv = 1;
  none.arm(1).owner = arm_owner(2);
  EXPECT_FALSE(transfer_waits_for_arm(none, kSlot, o));
}

TEST(ArmClaims, ThrowAwayWithAnArmFreeForTheTraysKitFirst) {
  Belief b;
  MethodOptions o;
  const int id = b.add_part("gear_part", at(L::tray_origin(1).x(), L::tray_origin(1).y() + 0.1,
                                            L::kTrayZ),
                            Where::Tray, 1);
  ASSERT_TRUE(can_throw_away(b, 1, id, o, 1));
  ASSERT_FALSE(can_throw_away(b, 2, id, o, 1)) << "tray 1's near half: arm1's only";
  b.arm(1).owner = arm_owner(2);
  EXPECT_TRUE(can_throw_away(b, 1, id, o, 1))
      << "no free arm reaches it: the claimed one, whose claim the method waits for";
  b.arm(1).owner = arm_owner(1);
  EXPECT_TRUE(can_throw_away(b, 1, id, o, 1));
  EXPECT_FALSE(can_throw_away(b, 1, id, o)) << "no kit named: only an unclaimed arm";
  // A part both arms reach (bin 3, between them): the claimed arm only if the other is not free.
  const int mid = b.add_part("gear_part", in_bin(3), Where::Bin, 3);
  b.arm(1).owner = arm_owner(2);
  EXPECT_FALSE(can_throw_away(b, 1, mid, o, 1));
  EXPECT_TRUE(can_throw_away(b, 2, mid, o, 1));
  b.arm(2).owner = arm_owner(2);
  EXPECT_TRUE(can_throw_away(b, 1, mid, o, 1));
}

TEST(ArmClaims, ClearHandsLeavesTheOtherKitsArmAlone) {
  Belief b;
  b.set_arm(1, true, {}, in_bin(5).xyz + Eigen::Vector3d(0, 0, 0.2));
  b.set_arm(2, true, {}, in_bin(2).xyz + Eigen::Vector3d(0, 0, 0.2));
  b.arm(2).owner = arm_owner(2);
  EXPECT_TRUE(clears_arm(b, 1, arm_owner(1))) << "unclaimed";
  EXPECT_FALSE(clears_arm(b, 2, arm_owner(1))) << "the other kit carries its part";
  EXPECT_TRUE(clears_arm(b, 2, arm_owner(2)));
  EXPECT_FALSE(clears_arm(b, 2, "")) << "no owner: the free arms only";
  // arm1's part was released: only arm2 grips, and it is not ours.
  b.set_arm(1, false, {}, in_bin(5).xyz);
  EXPECT_FALSE(can_release_here(b, arm_owner(1)));
  EXPECT_FALSE(can_back_out(b, arm_owner(1)));
  EXPECT_TRUE(can_back_out(b, arm_owner(2)));
  // Over a tray but another kit's: it does not stop us from releasing ours here.
  b.set_arm(1, true, {}, in_bin(5).xyz + Eigen::Vector3d(0, 0, 0.2));
  b.set_arm(2, true, {}, L::tray_origin(2) + Eigen::Vector3d(-0.2, 0.3, 0.1));
  EXPECT_TRUE(can_release_here(b, arm_owner(1)));
  EXPECT_FALSE(can_release_here(b, arm_owner(2)));
}

TEST(ArmClaims, ReservationsArePerArm) {
  Belief b;
  const int a = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  const int c = b.add_part("gear_part", in_bin(2), Where::Bin, 2);
  b.find(a)->reserved = true;
  b.find(a)->reserved_by = 1;
  b.find(c)->reserved = true;
  b.find(c)->reserved_by = 2;
  b.clear_reservations(1);
  EXPECT_FALSE(b.find(a)->reserved);
  EXPECT_TRUE(b.find(c)->reserved) << "arm2 may be fetching it for the other kit";
  b.clear_reservations();
  EXPECT_FALSE(b.find(c)->reserved);
}

TEST(KitRound, KitsOnDifferentAgvsAreBuiltAtOnce) {
  Belief b;
  b.announce(two_kits("o", "agv2", "agv1"));
  using Round = std::vector<std::pair<int, int>>;
  EXPECT_EQ(kit_round(b, "o"), (Round{{0, 2}, {1, 1}}));
  // Both on agv1: one at a time.
  Belief same;
  same.announce(two_kits("o", "agv1", "agv1"));
  EXPECT_EQ(kit_round(same, "o"), (Round{{0, 1}}));
  // "any" takes the AGV the other kit leaves free.
  Belief any;
  any.announce(two_kits("o", "any", "agv1"));
  EXPECT_EQ(kit_round(any, "o"), (Round{{0, 2}, {1, 1}}));
  Belief both_any;
  both_any.announce(two_kits("o", "any", "any"));
  EXPECT_EQ(kit_round(both_any, "o"), (Round{{0, 1}, {1, 2}}));
  // A bound kit keeps its AGV; another order's live kit holds agv2.
  Belief held;
  held.announce(two_kits("o", "any", "any"));
  held.announce(one_product("p", "gear_part", "agv2"));
  held.kits[2].agv = 2;
  held.kits[1].agv = 1;
  EXPECT_EQ(kit_round(held, "o"), (Round{{1, 1}}));
  // Finished kits are not built again.
  b.kits[0].finished = true;
  EXPECT_EQ(kit_round(b, "o"), (Round{{1, 1}}));
  EXPECT_TRUE(kit_round(b, "nope").empty());
}

// ---- work spots (issue 19: two arms never pick or place side by side) ----

TEST(WorkSpots, BlockedWithinTheSpacingOfTheOtherArmsSpotOrPastIt) {
  Belief b;
  MethodOptions o;
  o.arm_spacing = 0.8;
  EXPECT_FALSE(near_other_spot(b, 1, 0.0, o)) << "arm2 works nowhere";
  b.arm(2).work_y = -0.4;
  EXPECT_TRUE(near_other_spot(b, 1, 0.3, o));
  EXPECT_FALSE(near_other_spot(b, 1, 0.41, o));
  EXPECT_FALSE(near_other_spot(b, 2, -0.4, o)) << "an arm's own spot never blocks it";
  b.arm(1).work_y = 0.3;
  EXPECT_TRUE(near_other_spot(b, 2, -0.4, o));
  // Past the other arm's spot (the arms share one rail line, arm1 on the +y side): blocked at
  // any distance.
  b.arm(1).work_y.reset();
  b.arm(2).work_y = 1.15;
  EXPECT_TRUE(near_other_spot(b, 1, -0.3, o)) << "arm1 would pass arm2";
  EXPECT_FALSE(near_other_spot(b, 1, 1.96, o)) << "on arm1's side of it, the spacing clear";
  b.arm(2).work_y.reset();
  b.arm(1).work_y = -1.5;
  EXPECT_TRUE(near_other_spot(b, 2, 0.5, o)) << "arm2 would pass arm1";
  EXPECT_FALSE(near_other_spot(b, 2, -2.31, o));
}

TEST(WorkSpots, PartsAwayFromTheOtherArmComeFirst) {
  Belief b;
  MethodOptions o;
  // Bin 4 (y 0.38, near the middle) before bin 5 (y 1.15) when nothing else is known.
  const int middle = b.add_part("gear_part", in_bin(4), Where::Bin, 4);
  const int side = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_EQ(fetchable_at(b, 1, "gear_part", Where::Bin, o), (std::vector<int>{middle, side}));
  // arm2 works in bin 3 (y -0.38): arm1's part in bin 4 is within the spacing, bin 5's is not.
  b.arm(2).work_y = L::kBinY[2];
  EXPECT_EQ(fetchable_at(b, 1, "gear_part", Where::Bin, o), (std::vector<int>{side, middle}));
}

TEST(WorkSpots, PartsWithinTheRailsSpanComeBeforePartsBeyondIt) {
  Belief b;
  MethodOptions o;
  // arm2's rail spans y -2.10 .. 0.26: bin 5's near edge (y 1.10) is reached stretched sideways.
  const int beyond = b.add_part("gear_part", in_bin(5, 0, -0.05), Where::Bin, 5);
  const int within = b.add_part("gear_part", in_bin(3), Where::Bin, 3);
  const auto got = fetchable_at(b, 2, "gear_part", Where::Bin, o);
  ASSERT_EQ(got.size(), 2u) << "both reachable by arm2";
  EXPECT_EQ(got, (std::vector<int>{within, beyond}));
}

// ---- a scarce type with both kits built at once (issue 19) ----

TEST(ScarceParts, TheEarlierShipmentGetsAScarceTypeFirst) {
  Belief b;
  MethodOptions o;
  b.announce(two_kits("o", "agv1", "agv2"));
  b.kits[0].agv = 1;
  b.kits[1].agv = 2;
  const SlotRef first{"o", 0, 0}, second{"o", 1, 0};
  b.add_part("gear_part", in_bin(3), Where::Bin, 3);  // one gear, both arms reach it
  EXPECT_EQ(demand_of_earlier_kits(b, first), 0);
  EXPECT_EQ(demand_of_earlier_kits(b, second), 1);
  EXPECT_TRUE(part_left_for(b, first, o));
  EXPECT_FALSE(part_left_for(b, second, o)) << "the one gear is shipment 0's";
  EXPECT_TRUE(can_fill(b, first, false, o));
  EXPECT_FALSE(can_fill(b, second, false, o));
  EXPECT_TRUE(should_wait_for_part(b, second, o));
  // A second gear: enough for both.
  const int g2 = b.add_part("gear_part", in_bin(4), Where::Bin, 4);
  EXPECT_TRUE(part_left_for(b, second, o));
  // Shipment 0's transfer has reserved one: still one for shipment 1.
  b.find(g2)->reserved = true;
  EXPECT_TRUE(part_left_for(b, second, o)) << "the reserved gear is on its way to shipment 0";
  b.find(g2)->reserved = false;
  b.remove_part(g2);
  // Shipment 0 placed its gear (or ended): nothing earlier to wait for.
  b.kits[0].slots[0].state = SlotState::Placed;
  EXPECT_TRUE(part_left_for(b, second, o));
  b.kits[0].slots[0].state = SlotState::Pending;
  b.kits[0].finished = true;
  EXPECT_TRUE(part_left_for(b, second, o));
  // One kit at a time (shipment 0 not bound to an AGV yet): no demand either.
  b.kits[0].finished = false;
  b.kits[0].agv = 0;
  EXPECT_EQ(demand_of_earlier_kits(b, second), 0);
}

// ---- stock_part: the conveyor as a source (issue 19) ----

namespace {

/// A belief with one live kit wanting `want` parts of `type` (order "o", unbound to an AGV).
Belief wanting(const std::string& type, int want) {
  Belief b;
  orders::Order o = one_product("o", type);
  o.products.assign(static_cast<std::size_t>(want), o.products[0]);
  b.announce(o);
  return b;
}

/// A pulley on the belt at y (the belt's top), seen now.
int belt_pulley(Belief& b, double y) {
  return b.add_part("pulley_part", at(L::kBeltX, y, L::kBeltTopZ), Where::Belt);
}

}  // namespace

TEST(Stock, TheNeedIsTheSpareLessWhatTheBinsHoldOfATypeNoKitWants) {
  MethodOptions o;
  o.stock_spare = 2;
  Belief b = wanting("gear_part", 1);
  EXPECT_EQ(stock_need(b, "gear_part", o), 0) << "a live kit wants gears: its own to fetch";
  EXPECT_EQ(stock_need(b, "pulley_part", o), 2) << "no kit wants pulleys: the spare";
  b.add_part("pulley_part", in_bin(4), Where::Bin, 4);
  const int faulty = b.add_part("pulley_part", in_bin(3), Where::Bin, 3);
  b.find(faulty)->faulty = true;
  EXPECT_EQ(stock_need(b, "pulley_part", o), 1) << "a faulty part is no stock";
  const int coming = belt_pulley(b, 2.0);
  EXPECT_EQ(stock_need(b, "pulley_part", o), 1) << "a belt part nobody fetches is not stock";
  b.find(coming)->reserved = true;
  EXPECT_EQ(stock_need(b, "pulley_part", o), 0) << "one reserved on the belt is on its way";
  o.stock_spare = 0;
  b.find(coming)->reserved = false;
  EXPECT_EQ(stock_need(b, "pulley_part", o), -1);
  // Once the kit's gear is placed, gears are stock again.
  b.kits[0].slots[0].state = SlotState::Placed;
  o.stock_spare = 2;
  EXPECT_EQ(stock_need(b, "gear_part", o), 2);
}

TEST(Stock, TheSpotIsOnTheArmsSideNearestTheCupAndClearOfPartsAndWalls) {
  Belief b;
  b.set_arm(1, false, {}, Eigen::Vector3d(0.3, 1.1, 1.2));  // arm1's cup above bin 5
  Eigen::Vector3d spot;
  ASSERT_TRUE(stock_spot(b, 1, "pulley_part", &spot));
  EXPECT_NEAR(spot.y(), L::kBinY[4], L::kBinSize / 2) << "bin 5, the nearest to the cup";
  // A pulley (radius 0.1125) keeps the walls 7 cm clear (2 cm, and the cup radius for a grasp
  // off-centre): only spots within 0.1175 m of the bin's centre.
  EXPECT_LE(std::abs(spot.x() - L::kBinX), 0.1175 + 1e-9);
  EXPECT_LE(std::abs(spot.y() - L::kBinY[4]), 0.1175 + 1e-9);
  // A gasket 0.1 m off bin 5's centre leaves no room for a pulley there.
  b.add_part("gasket_part", in_bin(5, 0.1, 0.0), Where::Bin, 5);
  ASSERT_TRUE(stock_spot(b, 1, "pulley_part", &spot));
  EXPECT_GT(std::abs(spot.y() - L::kBinY[4]), L::kBinSize / 2) << "another bin";
  for (const auto& p : b.parts()) {
    EXPECT_GE((p.pose.xyz - spot).head<2>().norm(), 0.1125 + 0.105 + 0.07 - 1e-9);
  }
  // A gear fits beside the gasket in bin 5 (in a far corner).
  ASSERT_TRUE(stock_spot(b, 1, "gear_part", &spot));
  EXPECT_NEAR(spot.y(), L::kBinY[4], L::kBinSize / 2);
  // Arm 2 stores on its own side (bins 1-4).
  b.set_arm(2, false, {}, Eigen::Vector3d(0.3, -1.9, 1.2));
  ASSERT_TRUE(stock_spot(b, 2, "gear_part", &spot));
  EXPECT_NEAR(spot.y(), L::kBinY[0], L::kBinSize / 2) << "bin 1, the nearest to arm2's cup";
  // Every bin of arm 1's side full: none.
  for (int bin : {3, 4, 6}) b.add_part("gasket_part", in_bin(bin), Where::Bin, bin);
  EXPECT_FALSE(stock_spot(b, 1, "pulley_part", nullptr));
}

TEST(Stock, AnIdleArmStoresABeltPartOfATypeTheBinsLack) {
  MethodOptions o;
  Belief b = wanting("gear_part", 1);
  b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  b.add_part("gear_part", in_bin(4), Where::Bin, 4);
  b.add_part("gear_part", in_bin(6), Where::Bin, 6);
  const int pulley = belt_pulley(b, 3.5);
  const int gear = b.add_part("gear_part", at(L::kBeltX, 3.6, L::kBeltTopZ), Where::Belt);
  EXPECT_EQ(part_to_stock(b, 1, o), pulley) << "gears are wanted (the kit fetches them)";
  (void)gear;
  b.arm(1).owner = arm_owner(1);
  EXPECT_EQ(part_to_stock(b, 1, o), 0) << "a kit holds the arm";
  b.arm(1).owner.clear();
  b.set_arm(1, true, {}, Eigen::Vector3d(0.3, 1.0, 1.2));
  EXPECT_EQ(part_to_stock(b, 1, o), 0) << "the arm grips something";
  b.set_arm(1, false, {}, Eigen::Vector3d(0.3, 1.0, 1.2));
  EXPECT_EQ(part_to_stock(b, 1, o), pulley);
  b.time_limit = 100.0;
  b.set_time(100.0 - o.time_reserve + 1.0);
  EXPECT_EQ(part_to_stock(b, 1, o), 0) << "no time left";
  o.stock_spare = 0;
  b.time_limit = -1.0;
  EXPECT_EQ(part_to_stock(b, 1, o), 0) << "stocking off";
}

TEST(Stock, APartCaughtOnlyBeyondTheRailSpanIsNotStored) {
  MethodOptions o;
  Belief b;
  // Arm 1's rail spans y in [0.92 - 1.18, 0.92 + 1.18]; a pulley 0.5 m below that span's low
  // end would be caught farther down still.
  const double lo = L::kArmBaseY[0] - L::kRailTravel;
  const int passed = belt_pulley(b, lo - 0.5);
  EXPECT_EQ(part_to_stock(b, 1, o), 0);
  EXPECT_LT(belt_intercept_y(b, 1, *b.find(passed), o), lo);
  const int coming = belt_pulley(b, 3.0);
  EXPECT_EQ(part_to_stock(b, 1, o), coming);
  EXPECT_GE(belt_intercept_y(b, 1, *b.find(coming), o), lo);
}

// ---- m_reclaim: a part from another kit's tray (issue 19) ----

namespace {

/// Order "o" (announced first, weight 1) with one gear for agv1, placed and checked on agv1's
/// tray; order "p" (announced later, weight 3) with one gear for agv2, pending; both kits bound.
/// No other gear anywhere. Returns the placed gear's id.
int gear_on_first_orders_tray(Belief& b) {
  b.announce(one_product("o", "gear_part", "agv1"));
  b.announce(one_product("p", "gear_part", "agv2"));
  b.kits[0].agv = 1;
  b.kits[1].agv = 2;
  const int id = b.add_part("gear_part", at(L::tray_origin(1).x(), L::tray_origin(1).y(),
                                            L::tray_origin(1).z()),
                            Where::Tray, 1);
  b.find(id)->ours = true;
  Slot& sl = b.kits[0].slots[0];
  sl.state = SlotState::Placed;
  sl.part = id;
  sl.checked = true;
  return id;
}

const SlotRef kFirst{"o", 0, 0}, kLater{"p", 0, 0};

}  // namespace

TEST(Reclaim, OrdersWeighAsTheScorerWeighsThem) {
  Belief b;
  MethodOptions o;
  gear_on_first_orders_tray(b);
  EXPECT_EQ(order_weight(b, "o", o), 1);
  EXPECT_EQ(order_weight(b, "p", o), 3);
  o.later_order_weight = 2;
  EXPECT_EQ(order_weight(b, "p", o), 2);
}

TEST(Reclaim, APriorityOrdersSlotTakesThePausedOrdersCheckedPart) {
  Belief b;
  MethodOptions o;
  const int gear = gear_on_first_orders_tray(b);
  ASSERT_FALSE(part_left_for(b, kLater, o));
  ASSERT_EQ(donor_slot(b, kLater, gear).has_value(), true);
  EXPECT_EQ(donor_slot(b, kLater, gear)->order, "o");
  EXPECT_EQ(donor_slot(b, kLater, gear)->slot, 0);
  EXPECT_FALSE(donor_slot(b, kFirst, gear)) << "a kit does not take its own part";
  // p completes with it: 3 x (2 + 1); o loses its only product and its bonus: 1 x (2 + 1).
  EXPECT_TRUE(kit_can_complete(b, b.kits[1], 0, o));
  EXPECT_FALSE(kit_can_complete(b, b.kits[1], -1, o)) << "its one slot has no part left";
  EXPECT_EQ(reclaim_worth(b, kLater, kFirst, o), 9 - 3);
  // Arm1 reaches agv1's tray, not agv2's: picked by arm1, placed by arm2 through a relay.
  using Bindings = std::vector<std::array<int, 3>>;
  EXPECT_EQ(reclaim_bindings(b, kLater, o), (Bindings{{gear, 1, 2}}));
  EXPECT_TRUE(can_reclaim(b, kLater, gear, 1, 2, o));
  EXPECT_FALSE(can_reclaim(b, kLater, gear, 2, 2, o)) << "not one of the bindings";
  MethodOptions off = o;
  off.reclaim = false;
  EXPECT_FALSE(can_reclaim(b, kLater, gear, 1, 2, off));
}

TEST(Reclaim, OnlyACheckedGoodUprightPartOfAnUndeliveredKit) {
  Belief b;
  MethodOptions o;
  const int gear = gear_on_first_orders_tray(b);
  BeliefPart& p = *b.find(gear);
  Kit& giver = b.kits[0];
  giver.slots[0].checked = false;
  EXPECT_FALSE(donor_slot(b, kLater, gear)) << "unchecked: it may be faulty";
  giver.slots[0].checked = true;
  p.faulty = true;
  EXPECT_FALSE(donor_slot(b, kLater, gear));
  p.faulty = false;
  p.pose.rpy.x() = std::numbers::pi;
  EXPECT_FALSE(donor_slot(b, kLater, gear)) << "upside down";
  p.pose.rpy.x() = 0;
  for (bool* ended : {&giver.finished, &giver.delivered, &giver.cancelled}) {
    *ended = true;
    EXPECT_FALSE(donor_slot(b, kLater, gear));
    *ended = false;
  }
  p.reserved = true;
  EXPECT_FALSE(donor_slot(b, kLater, gear)) << "on its way already";
  p.reserved = false;
  EXPECT_TRUE(donor_slot(b, kLater, gear));
}

TEST(Reclaim, NeverWhenItCostsAsMuchAsItGains) {
  Belief b;
  MethodOptions o;
  gear_on_first_orders_tray(b);
  // The first order's slot taking the priority order's part: 1 x 3 gained, 3 x 3 lost.
  b.kits[0].slots[0].state = SlotState::Pending;
  const int g = b.add_part("gear_part", at(L::tray_origin(2).x(), L::tray_origin(2).y(),
                                           L::tray_origin(2).z()),
                           Where::Tray, 2);
  b.find(g)->ours = true;
  b.kits[1].slots[0].state = SlotState::Placed;
  b.kits[1].slots[0].part = g;
  b.kits[1].slots[0].checked = true;
  b.remove_part(b.kits[0].slots[0].part);
  b.kits[0].slots[0].part = 0;
  EXPECT_EQ(reclaim_worth(b, kFirst, kLater, o), 3 - 9);
  EXPECT_TRUE(reclaim_bindings(b, kFirst, o).empty());
  // Equal weights: a complete kit for a complete kit gains nothing.
  o.later_order_weight = 1;
  EXPECT_EQ(reclaim_worth(b, kFirst, kLater, o), 0);
  EXPECT_TRUE(reclaim_bindings(b, kFirst, o).empty());
}

TEST(Reclaim, NotWhileAPartIsLeftOrTheBeltBringsOneSoon) {
  Belief b;
  MethodOptions o;
  const int gear = gear_on_first_orders_tray(b);
  const int binned = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_FALSE(can_reclaim(b, kLater, gear, 1, 2, o)) << "a gear in a bin";
  b.remove_part(binned);
  gears_passed_on_the_belt(b);  // the next gear expected at 43 s
  ASSERT_TRUE(belt_expects(b, "gear_part", o));
  EXPECT_FALSE(can_reclaim(b, kLater, gear, 1, 2, o)) << "wait for the belt first";
  b.kits[1].slots[0].waited = true;
  EXPECT_TRUE(can_reclaim(b, kLater, gear, 1, 2, o)) << "it waited in vain";
  b.time_limit = 100.0;
  b.set_time(100.0 - o.time_reserve + 1.0);
  EXPECT_FALSE(can_reclaim(b, kLater, gear, 1, 2, o)) << "out of time";
}

TEST(Reclaim, AShipmentThatCannotCompleteGivesToOneThatThenDoes) {
  // One order, two shipments of two gears each, both kits built at once: shipment 1 has one
  // gear placed and checked and one slot lost, shipment 0 one placed and one pending, no gear
  // left. Shipment 0 completes with shipment 1's gear (+2 +2 bonus), shipment 1 loses 2.
  Belief b;
  MethodOptions o;
  orders::Order ord = with_product(two_kits("o", "agv1", "agv2"), "gear_part");
  ord.products[0].pose.xyz = Eigen::Vector3d(0.1, 0.1, 0);
  ord.products[1].pose.xyz = Eigen::Vector3d(0.1, -0.1, 0);
  b.announce(ord);
  b.kits[0].agv = 1;
  b.kits[1].agv = 2;
  auto place = [&](Kit& k, int slot) { return place_checked_gear(b, k, slot); };
  place(b.kits[0], 0);
  const int given = place(b.kits[1], 0);
  b.kits[1].slots[1].state = SlotState::Lost;
  const SlotRef taker{"o", 0, 1}, giver{"o", 1, 0};
  EXPECT_EQ(reclaim_worth(b, taker, giver, o), (2 + 2) - 2);
  ASSERT_FALSE(reclaim_bindings(b, taker, o).empty());
  EXPECT_EQ(reclaim_bindings(b, taker, o).front()[0], given);
  EXPECT_TRUE(reclaim_bindings(b, SlotRef{"o", 1, 1}, o).empty())
      << "a lost slot does not take (and shipment 0 would lose its bonus)";
  // Shipment 1 complete: a bonus for a bonus gains nothing.
  b.kits[1].slots[1].state = SlotState::Pending;
  place(b.kits[1], 1);
  EXPECT_EQ(reclaim_worth(b, taker, giver, o), (2 + 2) - (2 + 2));
  EXPECT_TRUE(reclaim_bindings(b, taker, o).empty());
}

TEST(Reclaim, AShipmentTwoPartsShortTakesBothFromOneThatCannotComplete) {
  // One order, two shipments of three gears each: shipment 0 has one placed and two pending,
  // shipment 1 two placed (checked) and one lost, no gear left. Taking one gear alone would not
  // complete shipment 0 (2 - 2 = 0: before, it never took the first); both complete it.
  Belief b;
  MethodOptions o;
  orders::Order ord = with_product(with_product(two_kits("o", "agv1", "agv2"), "gear_part"),
                                   "gear_part");
  for (int i = 0; i < 3; ++i) ord.products[i].pose.xyz = Eigen::Vector3d(0.1, 0.1 * (i - 1), 0);
  b.announce(ord);
  b.kits[0].agv = 1;
  b.kits[1].agv = 2;
  auto place = [&](Kit& k, int slot) { return place_checked_gear(b, k, slot); };
  place(b.kits[0], 0);
  const int first = place(b.kits[1], 0), second = place(b.kits[1], 1);
  b.kits[1].slots[2].state = SlotState::Lost;
  const SlotRef taker{"o", 0, 1}, giver{"o", 1, 0};
  EXPECT_FALSE(kit_can_complete(b, b.kits[0], 1, o));
  EXPECT_TRUE(kit_can_complete_by_reclaim(b, b.kits[0], 1, first, o)) << "the second gear";
  EXPECT_FALSE(kit_can_complete_by_reclaim(b, b.kits[0], -1, first, o)) << "one gear short";
  EXPECT_EQ(reclaim_worth(b, taker, giver, o), (2 + 3) - 2);
  ASSERT_EQ(reclaim_bindings(b, taker, o).size(), 2u) << "either gear, by arm2 and a relay";
  EXPECT_EQ(reclaim_bindings(b, taker, o)[0][0], first);
  EXPECT_EQ(reclaim_bindings(b, taker, o)[1][0], second);
}

TEST(Reclaim, WhilePossibleTheSlotNeitherWaitsNorGivesUpUntilATransferFailed) {
  // RAE chooses among applicable methods arbitrarily: beside a reclaim that scores more, a wait
  // for nothing and a give-up are not applicable.
  Belief b;
  MethodOptions o;
  gear_on_first_orders_tray(b);
  ASSERT_TRUE(reclaim_possible(b, kLater, o));
  EXPECT_FALSE(should_wait_for_part(b, kLater, o));
  Slot& sl = b.kits[1].slots[0];
  sl.waited = true;
  EXPECT_FALSE(must_give_up(b, kLater, o));
  sl.attempts = 1;  // a reclaim failed: it may give up now
  EXPECT_TRUE(must_give_up(b, kLater, o));
  // No reclaim (off): it waits, then gives up, as before.
  o.reclaim = false;
  sl.attempts = 0;
  sl.waited = false;
  EXPECT_TRUE(should_wait_for_part(b, kLater, o));
  sl.waited = true;
  EXPECT_TRUE(must_give_up(b, kLater, o));
}

TEST(Reclaim, APromisedPartIsNotTheGivingKitsToDiscardAndNoLongerOnceGripped) {
  Belief b;
  const int gear = gear_on_first_orders_tray(b);
  Kit& giver = b.kits[0];
  giver.slots[0].state = SlotState::Lost;
  b.find(gear)->ours = false;
  EXPECT_EQ(unwanted_on_tray(b, giver), (std::vector<int>{gear})) << "an unclaimed stray";
  b.find(gear)->promised = true;
  EXPECT_TRUE(unwanted_on_tray(b, giver).empty());
  b.mark_held(2, gear);
  EXPECT_FALSE(b.find(gear)->promised);
  EXPECT_FALSE(giver.holds_placed());
}

// ---- a paused kit and the priority order's AGVs (issue 19) ----

TEST(PausedKit, GivesUpItsAgvWhenThePriorityOrdersKitsOneAtATimeWouldNotFit) {
  MethodOptions o;  // slot_time 25 s, time_reserve 45 s
  Belief b;
  b.time_limit = 500.0;
  orders::Order first = one_product("o", "gear_part", "agv2");
  first.products.push_back(first.products[0]);
  b.announce(first);
  orders::Order prio = two_kits("p", "any", "any");
  prio.products.assign(5, prio.products[0]);
  b.announce(prio);
  Kit& paused_kit = b.kits[0];
  paused_kit.agv = 2;
  paused_kit.slots[0].state = SlotState::Placed;
  b.paused = {"o"};
  // 2 kits x (5 slots + a delivery) + the paused kit's one slot: 13 x 25 s = 325 s.
  b.set_time(500.0 - 45.0 - 324.0);
  EXPECT_TRUE(yields_agv_when_paused(b, paused_kit, o)) << "324 s left";
  b.set_time(500.0 - 45.0 - 326.0);
  EXPECT_FALSE(yields_agv_when_paused(b, paused_kit, o)) << "326 s left: all of it fits";
  b.set_time(300.0);
  EXPECT_TRUE(yields_agv_when_paused(b, paused_kit, o));
  // The priority order cannot use agv2, or has one kit: nothing to gain.
  Belief one = b;
  one.kits[2].finished = true;
  EXPECT_FALSE(yields_agv_when_paused(one, one.kits[0], o)) << "one kit left to build";
  Belief elsewhere = b;
  elsewhere.kits[1].destination = elsewhere.kits[2].destination = "agv1";
  EXPECT_FALSE(yields_agv_when_paused(elsewhere, elsewhere.kits[0], o)) << "agv1 only";
  Belief open_ended = b;
  open_ended.time_limit = -1.0;
  EXPECT_FALSE(yields_agv_when_paused(open_ended, open_ended.kits[0], o)) << "no time limit";
}

TEST(PausedKit, GivesUpItsAgvAtOnceToAKitThatMayGoOnNoFreeOne) {
  // The priority order's kit may go only where the paused kit is: the paused order resumes only
  // after that order, so holding the AGV ends at the deadline however much time is left.
  MethodOptions o;
  Belief b;
  b.time_limit = 500.0;
  b.announce(one_product("o", "gear_part", "agv2"));
  b.announce(one_product("p", "gear_part", "agv2"));
  Kit& paused_kit = b.kits[0];
  paused_kit.agv = 2;
  paused_kit.slots[0].state = SlotState::Placed;
  b.paused = {"o"};
  b.set_time(10.0);
  EXPECT_TRUE(yields_agv_when_paused(b, paused_kit, o));
  // A kit that may go on either AGV, the other free: it goes there, nothing to give up.
  Belief any = b;
  any.kits[1].destination = "any";
  EXPECT_FALSE(yields_agv_when_paused(any, any.kits[0], o));
  // ... unless another paused kit holds the other one.
  Belief both = any;
  both.announce(one_product("q", "gear_part", "agv1"));
  both.kits[2].agv = 1;
  both.paused = {"o", "q"};
  EXPECT_TRUE(yields_agv_when_paused(both, both.kits[0], o));
}

// A paused kit about to leave gives the priority order the part it cannot get otherwise: into a
// bin first (the reclaim needs the donor tray, which leaves).
TEST(PausedKit, UnloadsAPartThePriorityOrderNeedsAndCannotGetOtherwise) {
  Belief b;
  MethodOptions o;
  const int gear = gear_on_first_orders_tray(b);
  b.paused = {"o"};
  SlotRef taker;
  EXPECT_EQ(part_to_unload(b, b.kits[0], o, &taker), gear);
  EXPECT_EQ(taker.order, "p");
  EXPECT_EQ(taker.slot, 0);
  EXPECT_EQ(part_to_unload(b, b.kits[1], o), 0) << "p's tray holds nothing to give";
  // Not when a gear is left for p (in a bin), nor unchecked, nor when p wants none, nor out of
  // time, nor with the reclaim off.
  Belief left = b;
  left.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_EQ(part_to_unload(left, left.kits[0], o), 0) << "p fetches the bin's gear";
  Belief unchecked = b;
  unchecked.kits[0].slots[0].checked = false;
  EXPECT_EQ(part_to_unload(unchecked, unchecked.kits[0], o), 0) << "it may be faulty";
  Belief p_done = b;
  p_done.kits[1].slots[0].state = SlotState::Placed;
  EXPECT_EQ(part_to_unload(p_done, p_done.kits[0], o), 0) << "p wants no gear";
  Belief late = b;
  late.time_limit = 100.0;
  late.set_time(60.0);
  EXPECT_EQ(part_to_unload(late, late.kits[0], o), 0) << "out of time";
  MethodOptions off = o;
  off.reclaim = false;
  EXPECT_EQ(part_to_unload(b, b.kits[0], off), 0) << "--no-reclaim";
}

// Not only paused: a complete kit about to leave gives what the other order is short of, counted
// over its slots (one gear in a bin, two wanted: one short), not slot by slot.
TEST(PausedKit, ACompleteKitGivesWhatTheOtherOrdersSlotsAreShortOf) {
  Belief b;
  MethodOptions o;
  const int gear = gear_on_first_orders_tray(b);
  Kit& p = b.kits[1];
  p.slots.push_back(p.slots[0]);  // p wants two gears
  b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  ASSERT_TRUE(part_left_for(b, kLater, o)) << "each slot alone sees the bin's gear";
  EXPECT_EQ(part_to_unload(b, b.kits[0], o), gear) << "o is not paused: it leaves complete";
  b.add_part("gear_part", in_bin(4), Where::Bin, 4);
  EXPECT_EQ(part_to_unload(b, b.kits[0], o), 0) << "two gears for two slots";
}

TEST(PutBack, APartToDiscardIsWorthKeepingWhenTheLiveKitsWantMoreOfItsTypeThanTheBinsHold) {
  MethodOptions o;
  Belief b;
  b.time_limit = 500.0;
  b.announce(one_product("o", "gear_part", "agv1"));
  const int gear = b.add_part("gear_part", at(L::kAgvX, L::kAgvY[1], L::kTrayZ), Where::Tray, 2);
  EXPECT_TRUE(worth_putting_back(b, gear, o)) << "o's slot wants a gear, the bins have none";
  Belief stocked = b;
  stocked.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_FALSE(worth_putting_back(stocked, gear, o)) << "the bin's gear is for o's slot";
  Belief faulty = b;
  faulty.find(gear)->faulty = true;
  EXPECT_FALSE(worth_putting_back(faulty, gear, o));
  Belief other_type = b;
  other_type.kits[0].slots[0].product.type = "pulley_part";
  EXPECT_FALSE(worth_putting_back(other_type, gear, o)) << "no kit wants a gear";
  Belief done = b;
  done.kits[0].finished = true;
  EXPECT_FALSE(worth_putting_back(done, gear, o)) << "o's kit is finished";
  Belief late = b;
  late.set_time(480.0);
  EXPECT_FALSE(worth_putting_back(late, gear, o)) << "out of time: thrown away, the quicker";
  // The arm over agv2 puts it back into a bin on its side; arm 1 does not reach agv2's tray.
  EXPECT_TRUE(can_put_back(b, 2, gear, o, 2));
  EXPECT_FALSE(can_put_back(b, 1, gear, o, 2));
  EXPECT_FALSE(can_put_back(stocked, 2, gear, o, 2));
}
