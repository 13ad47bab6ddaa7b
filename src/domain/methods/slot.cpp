// fill_slot(order, shipment, slot): transfers until a part is placed and checked, a wait for a
// part, or the slot given up.
//
// A flipped target (roll pi) is filled like any other, with the part upright: no method here
// turns a part over (a vacuum cup holds it by its top face), and ARIAC gives a part of the right
// type its presence point and the all-products bonus whatever its orientation; only the pose
// point is lost (scoring README, "Flipped parts"). The kit's end notes it (kit.cpp).
#include <string>

#include <fmt/format.h>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

/// A fill_slot precondition over (belief, slot).
template <class F>
acting::Applicability slot_condition(F f) {
  return acting::applicable<Belief>(
      [f](const Task& t, const Values&, const Belief& b) { return f(b, task_slot(t)); });
}

/// The slot is lost for `why`, with its note.
void lose_slot(Belief& b, const Context& c, const std::string& why) {
  Slot& sl = slot_of(b, slot_ref(c));
  sl.state = SlotState::Lost;
  sl.reason = why;
  b.notes.push_back(slot_note(c.arg(0).as_string(), to_int(c.arg(1)), sl, why));
}

}  // namespace

void register_slot(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  lib.add(MethodTemplate{
      .name = "m_out_of_reach",
      .task = "fill_slot",
      .applicable = slot_condition(slot_out_of_reach),
      .body = program({assign<Belief>("slot lost: out of reach", [](Belief& b, const Context& c) {
        lose_slot(b, c, fmt::format("target out of every arm's reach on agv{}", task_kit(b, c).agv));
      })})});
  auto account = assign<Belief>("account failed transfers", [](Belief& b, const Context& c) {
    Slot& sl = slot_of(b, slot_ref(c));
    sl.failures += sl.attempts - sl.transfers;
    sl.transfers = sl.attempts;
  });
  auto waits_for_arm = [=](const Context& c) {
    return transfer_waits_for_arm(belief(c), slot_ref(c), o);
  };
  auto transfer_loop = while_(
      [=](const Context& c) {
        const Slot& sl = slot_of(belief(c), slot_ref(c));
        return sl.state == SlotState::Pending && sl.attempts < o.max_attempts &&
               part_left_for(belief(c), slot_ref(c), o) && !out_of_time(belief(c), o) &&
               !paused(c);
      },
      {// The arm(s) the transfer needs are another kit's for now: wait, without an attempt.
       while_(
           [=](const Context& c) {
             return waits_for_arm(c) && !out_of_time(belief(c), o) && !paused(c);
           },
           {command(cmd::wait(0.5))}),
       if_([=](const Context& c) { return !waits_for_arm(c); },
           {assign<Belief>("attempts += 1",
                           [](Belief& b, const Context& c) { ++slot_of(b, slot_ref(c)).attempts; }),
            subtask("transfer", {arg(0), arg(1), arg(2)}),
            assign<Belief>("transfers += 1",
                           [](Belief& b, const Context& c) { ++slot_of(b, slot_ref(c)).transfers; }),
            subtask("check_part", {arg(0), arg(1), arg(2)})})});
  lib.add(MethodTemplate{
      .name = "m_fill",
      .task = "fill_slot",
      .applicable = slot_condition(
          [=](const Belief& b, const SlotRef& r) { return can_fill(b, r, false, o); }),
      .body = program({account, transfer_loop})});
  // The previous transfer failed (every arm/part/route tried): try once more in the new state
  // (a dropped part re-seen, another part now in reach).
  lib.add(MethodTemplate{
      .name = "m_fill_again",
      .task = "fill_slot",
      .applicable = slot_condition(
          [=](const Belief& b, const SlotRef& r) { return can_fill(b, r, true, o); }),
      .body = program({account, command(cmd::wait(1.0)), transfer_loop})});
  // No part of the type is left anywhere (the bins' and the belt's are spent, or turned out
  // faulty) and the belt prior expects none: take a checked good part from another undelivered
  // kit's tray when that gains more points than it costs (reclaim_worth: a priority order's
  // slot, or a shipment it completes, before one that cannot complete anyway). Found in ARIAC
  // 2019 sample_not_enough_products: both shipments took disks, the QC sensor then rejected two,
  // and each ended a disk short, neither with its bonus (16 of 22 on 4 of 5 seeds); and in a
  // held-out 2019 trial whose priority order needed the parts on the paused order's tray. The
  // giving slot is lost ("no good part", it had none left either) before the part moves, so
  // the giving kit never refills it from its own tray; the part is promised (not the giving
  // kit's to discard) and reserved (no other slot's to fetch) until an arm grips it.
  lib.add(MethodTemplate{
      .name = "m_reclaim",
      .task = "fill_slot",
      .parameters = {"part", "from", "to"},
      .params = bindings<Belief>([=](const Task& t, const Belief& b) {
        std::vector<Values> out;
        for (const auto& [part, from, to] : reclaim_bindings(b, task_slot(t), o))
          out.push_back({part, from, to});
        return out;
      }),
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        return can_reclaim(b, task_slot(t), to_int(p[0]), to_int(p[1]), to_int(p[2]), o);
      }),
      .body = program({
          account,
          claim_arms(
              [](const Context& c) {
                const int from = to_int(c.param(1)), to = to_int(c.param(2));
                return from == to ? std::vector<int>{from} : std::vector<int>{from, to};
              },
              kit_owner, o),
          assign<Belief>(
              "giving slot lost, part promised",
              [](Belief& b, const Context& c) {
                const int id = to_int(c.param(0));
                const SlotRef to = slot_ref(c);
                const auto from = donor_slot(b, to, id);
                if (!from) return;  // the part moved meanwhile: the pick below fails
                Slot& given = slot_of(b, *from);
                given.state = SlotState::Lost;
                given.part = 0;
                given.reason = fmt::format(
                    "no good part of this type available (its part given to {} shipment {})",
                    to.order, to.shipment);
                b.notes.push_back(
                    slot_note(from->order, from->shipment, given, given.reason));
                BeliefPart* p = b.find(id);
                p->ours = false;
                p->promised = true;
                p->reserved = true;
                p->reserved_by = to_int(c.param(1));
              }),
          assign<Belief>("attempts += 1",
                         [](Belief& b, const Context& c) { ++slot_of(b, slot_ref(c)).attempts; }),
          clear_hands_of_kit(),
          subtask("pick_from", {param(1), param(0)}),
          if_([](const Context& c) { return c.param(1) == c.param(2); },
              {subtask("place_part", {param(2), arg(0), arg(1), arg(2)})},
              relay_through_spot(1, 2, o)),
          assign<Belief>("transfers += 1",
                         [](Belief& b, const Context& c) { ++slot_of(b, slot_ref(c)).transfers; }),
          subtask("check_part", {arg(0), arg(1), arg(2)}),
      }),
      // A part never gripped (the claim's wait or the pick failed) is a stray on the giving
      // kit's tray again: the slot's next method may fetch it, and that kit's AGV may leave.
      .finally = [release = release_arms(kit_owner)](acting::State& s, const Context& c) {
        release(s, c);
        if (BeliefPart* p = acting::state_as<Belief>(s).find(to_int(c.param(0)));
            p && p->promised) {
          p->promised = false;
          p->reserved = false;
        }
      }});
  lib.add(MethodTemplate{
      .name = "m_fill_wait",
      .task = "fill_slot",
      .applicable = slot_condition(
          [=](const Belief& b, const SlotRef& r) { return should_wait_for_part(b, r, o); }),
      .body = program({
          account,
          assign<Belief>("slot.waited := true, since := now",
                         [](Belief& b, const Context& c) {
                           Slot& sl = slot_of(b, slot_ref(c));
                           sl.waited = true;
                           sl.wait_since = b.time();
                         }),
          while_(
              [=](const Context& c) {
                // Past wait_for_part, on while the belt prior expects one of the type soon.
                const Belief& b = belief(c);
                const Slot& sl = slot_of(b, slot_ref(c));
                return !part_left_for(b, slot_ref(c), o) &&
                       (b.time() - sl.wait_since < o.wait_for_part ||
                        belt_expects(b, sl.product.type, o)) &&
                       !out_of_time(b, o) && !paused(c);
              },
              {command(cmd::wait(0.5))}),
          if_(paused,
              // Paused while waiting: wait again from scratch when the order resumes.
              {assign<Belief>("slot.waited := false",
                              [](Belief& b, const Context& c) {
                                slot_of(b, slot_ref(c)).waited = false;
                              })},
              {if_(
                   [=](const Context& c) {
                     return !part_left_for(belief(c), slot_ref(c), o);
                   },
                   {fail("no part arrived")}),
               // A part came: this wait is spent, not a reason to give up later. With `waited`
               // left set, a slot whose belt part was missed or whose transfer failed after the
               // wait was given up at once ("no good part") while the belt still brought more
               // (a generated trial: a belt-only gasket lost at 34 s of 500).
               assign<Belief>("slot.waited := false (a part came)",
                              [](Belief& b, const Context& c) {
                                slot_of(b, slot_ref(c)).waited = false;
                              }),
               transfer_loop}),
      })});
  lib.add(MethodTemplate{
      .name = "m_give_up",
      .task = "fill_slot",
      .applicable = slot_condition(
          [=](const Belief& b, const SlotRef& r) { return must_give_up(b, r, o); }),
      .body = program({assign<Belief>("slot lost", [=](Belief& b, const Context& c) {
        const Slot& sl = slot_of(b, slot_ref(c));
        std::string why;
        if (out_of_time(b, o))
          why = "out of time";
        else if (failed_transfers(sl) >= 2)
          why = "could not transfer a part (every method failed twice)";
        else if (sl.attempts >= o.max_attempts)
          why = fmt::format("gave up after {} attempts", sl.attempts);
        else
          why = "no good part of this type available";
        lose_slot(b, c, why);
      })})});
}

}  // namespace raekit::domain::methods
