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
