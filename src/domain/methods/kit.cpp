// build_kit(order, shipment): on an allowed, free AGV; rework; fill; check; deliver.
// deliver_kit(order, shipment).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

bool has_pending(const Kit& k) {
  return std::any_of(k.slots.begin(), k.slots.end(),
                     [](const Slot& s) { return s.state == SlotState::Pending; });
}
int first_unchecked(const Kit& k) {
  for (std::size_t i = 0; i < k.slots.size(); ++i)
    if (k.slots[i].state == SlotState::Placed && !k.slots[i].checked) return static_cast<int>(i);
  return -1;
}
/// Unwanted parts on `k`'s tray to discard, or placed parts to check.
bool discards_or_checks_left(const Belief& b, const Kit& k) {
  return !unwanted_on_tray(b, k).empty() || first_unchecked(k) >= 0;
}

/// A part on `k`'s tray is promised to another kit's slot (m_reclaim) and not yet taken: the
/// AGV must not leave with it (nor under the arm picking it).
bool promised_on_tray(const Belief& b, const Kit& k) {
  if (!k.agv) return false;
  for (int id : b.on_tray(k.agv))
    if (b.find(id)->promised) return true;
  return false;
}

/// What build_kit's loop still has to do for `k`: discards, checks, pending slots, and a
/// promised part to see taken.
bool work_left(const Belief& b, const Kit& k) {
  return discards_or_checks_left(b, k) || has_pending(k) || promised_on_tray(b, k);
}

/// What a paused kit could still do: as work_left, but a pending slot counts only while a part
/// is left for it (part_left_for) or the belt prior expects one soon (belt_expects, what
/// m_fill_wait waits for).
bool work_left_now(const Belief& b, const Kit& k, const Options& o) {
  if (discards_or_checks_left(b, k) || promised_on_tray(b, k)) return true;
  for (std::size_t i = 0; i < k.slots.size(); ++i) {
    const Slot& sl = k.slots[i];
    if (sl.state != SlotState::Pending) continue;
    if (part_left_for(b, SlotRef{k.order, k.shipment, static_cast<int>(i)}, o) ||
        belt_expects(b, sl.product.type, o))
      return true;
  }
  return false;
}

/// check_part for the kit's first placed, unchecked slot.
Stmt check_first_unchecked() {
  return acting::step([](const Context& c) -> Step {
    return Subtask{Task{"check_part", {c.arg(0), c.arg(1), first_unchecked(task_kit(c))}}, {}};
  });
}

/// Rework when the kit is bound to an AGV: parts already on its tray at the target of a slot
/// (the right type, not faulty, within 2 cm and 0.08 rad) fill it; every other slot not lost is
/// pending again.
void bind_agv(Belief& b, Kit& k, int agv) {
  k.agv = agv;
  for (std::size_t i = 0; i < k.slots.size(); ++i) {
    Slot& sl = k.slots[i];
    if (sl.state == SlotState::Placed && b.find(sl.part) && b.find(sl.part)->where == Where::Tray)
      continue;
    if (sl.state == SlotState::Lost) continue;
    sl.state = SlotState::Pending;
    const Eigen::Vector3d t = slot_target(k, static_cast<int>(i));
    for (int id : b.on_tray(k.agv)) {
      const BeliefPart* p = b.find(id);
      bool taken = false;
      for (const auto& other : k.slots)
        if (other.state == SlotState::Placed && other.part == id) taken = true;
      const double dyaw = std::abs(wrap_angle(p->pose.rpy.z() - sl.product.pose.rpy.z()));
      if (!taken && !p->faulty && p->type == sl.product.type &&
          (p->pose.xyz - t).head<2>().norm() < 0.02 && dyaw < 0.08) {
        sl.state = SlotState::Placed;
        sl.part = id;
        break;
      }
    }
  }
}

}  // namespace

void register_kit(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  // The end of a kit (not when paused): the delivery, the notes. Every check is done in the
  // loop below, which ends only with nothing left to do, out of time (then parts go unchecked)
  // or paused.
  const std::vector<Stmt> finish_kit = {
      if_(
          [](const Context& c) { return task_kit(c).holds_placed(); },
          {subtask("deliver_kit", {arg(0), arg(1)})},
          {assign<Belief>("nothing to deliver",
                          [](Belief& b, const Context& c) {
                            b.notes.push_back(fmt::format(
                                "{} shipment {}: nothing placed, not delivered",
                                c.arg(0).as_string(), to_int(c.arg(1))));
                          })}),
      assign<Belief>("kit finished",
                     [=](Belief& b, const Context& c) {
                       Kit& k = task_kit(b, c);
                       k.finished = true;
                       // Paused with work left: it leaves for the priority order's AGV.
                       if (paused(c) && work_left_now(b, k, o))
                         note_kit_end(b, k, kUncheckedInBlackout,
                                      "out of time (delivered early: its AGV went to the "
                                      "priority order)");
                       else
                         note_kit_end(b, k);
                     }),
  };
  // The kit ends here (not when paused with work it can do now and its AGV to keep).
  auto leaving = [=](const Context& c) {
    return !paused(c) || !work_left_now(belief(c), task_kit(c), o) ||
           yields_agv_when_paused(belief(c), task_kit(c), o);
  };
  lib.add(MethodTemplate{
      .name = "m_on_agv",
      .task = "build_kit",
      .parameters = {"agv"},
      .params = bindings<Belief>([](const Task& t, const Belief& b) {
        std::vector<Values> out;
        for (int a : agv_candidates(b, t.args.at(0).as_string(), int_arg(t, 1))) out.push_back({a});
        return out;
      }),
      .applicable = applicable<Belief>([](const Task& t, const Values& p, const Belief& b) {
        return can_build_on(b, t.args.at(0).as_string(), int_arg(t, 1), to_int(p[0]));
      }),
      .body = program({
          assign<Belief>("kit.agv := agv",
                         [](Belief& b, const Context& c) {
                           bind_agv(b, task_kit(b, c), to_int(c.param(0)));
                         }),
          // One loop for all the kit's work, so that a check after a blackout that finds a
          // faulty part (the slot pending again) is followed by its refill and the remaining
          // checks: with the blackout wait after this loop, the kit was delivered after that
          // one check, its slot empty and its other parts unchecked.
          while_(
              [=](const Context& c) {
                const Kit& k = task_kit(c);
                if (out_of_time(belief(c), o) || paused(c)) return false;
                return work_left(belief(c), k);
              },
              {if_([](const Context& c) {
                     return !unwanted_on_tray(belief(c), task_kit(c)).empty();
                   },
                   {step([](const Context& c) -> Step {
                     const Kit& k = task_kit(c);
                     return Subtask{
                         Task{"discard", {k.agv, unwanted_on_tray(belief(c), k).front()}}, {}};
                   })},
                   {if_([](const Context& c) { return has_pending(task_kit(c)); },
                        {step([=](const Context& c) -> Step {
                          const Kit& k = task_kit(c);
                          return Subtask{Task{"fill_slot", {c.arg(0), c.arg(1),
                                                            next_slot_to_fill(belief(c), k, o)}},
                                         {}};
                        })},
                        // Sensors blacked out with only checks left: wait for them to
                        // come back (until the time reserve: then it is delivered unchecked).
                        // Nothing to check: a promised part waits to be taken.
                        {if_([](const Context& c) { return belief(c).blackout(); },
                             {command(cmd::wait(1.0))},
                             {if_([](const Context& c) { return first_unchecked(task_kit(c)) >= 0; },
                                  {check_first_unchecked()}, {command(cmd::wait(0.5))})})})})}),
          // Paused: leave the kit as it is (its AGV stays bound, its placed parts stay valid),
          // unless nothing can be done in it (work_left_now): then it is delivered, which frees
          // its AGV for the order that paused it. Left, a finished kit held its AGV until it
          // resumed (ARIAC 2019 qual_b_3: the interrupting order got one AGV for 280 s, one kit
          // at a time), and so did a kit whose last slot had no part left to wait for.
          // Leaving (done, or paused with nothing to do now or yielding its AGV): first the
          // parts on its tray that the other orders need and cannot get otherwise go into a bin
          // (part_to_unload; their slots here are lost), then it leaves with the rest.
          while_(
              [=](const Context& c) {
                return leaving(c) && part_to_unload(belief(c), task_kit(c), o) != 0;
              },
              {assign<Belief>("a part put into a bin for another order",
                              [=](Belief& b, const Context& c) {
                                Kit& k = task_kit(b, c);
                                SlotRef taker;
                                k.unloading = part_to_unload(b, k, o, &taker);
                                for (Slot& sl : k.slots) {
                                  if (sl.state != SlotState::Placed || sl.part != k.unloading)
                                    continue;
                                  sl.state = SlotState::Lost;
                                  sl.part = 0;
                                  sl.reason = fmt::format(
                                      "no good part of this type available (its part put into a "
                                      "bin for {} shipment {})",
                                      taker.order, taker.shipment);
                                  b.notes.push_back(slot_note(k.order, k.shipment, sl, sl.reason));
                                }
                                if (BeliefPart* p = b.find(k.unloading)) p->ours = false;
                              }),
               step([](const Context& c) -> Step {
                 const Kit& k = task_kit(c);
                 return Subtask{Task{"discard", {k.agv, k.unloading}}, {}};
               })}),
          if_(leaving, finish_kit),
      })});

  lib.add(MethodTemplate{
      .name = "m_deliver",
      .task = "deliver_kit",
      .body = program({
          // The arms this kit holds (none between transfers) and free ones: never the other
          // kit's, which builds on meanwhile.
          step([](const Context& c) -> Step {
            return Subtask{Task{"clear_hands", {arm_owner(task_kit(c).agv)}}, {}};
          }),
          // The intent, just before the command: the AGV leaves when the command starts (the
          // World's submission time), and the command ends only when it is back, so the record
          // cannot wait for the end. A record whose delivery never happened (the AGV was not at
          // its station) is superseded by the next on that AGV (score_deliveries).
          assign<Belief>("record delivery",
                         [](Belief& b, const Context& c) {
                           const Kit& k = task_kit(b, c);
                           b.deliveries.push_back(
                               DeliveryRecord{k.order, k.root, k.shipment, k.agv, b.time()});
                         }),
          command([](const Context& c) { return cmd::deliver(task_kit(c).agv); }),
          assign<Belief>("kit delivered",
                         [](Belief& b, const Context& c) {
                           Kit& k = task_kit(b, c);
                           k.delivered = true;
                           for (int id : b.on_tray(k.agv)) b.remove_part(id);
                         }),
      })});
}

}  // namespace raekit::domain::methods

namespace raekit::domain {

void note_kit_end(Belief& b, const Kit& k, const std::string& unchecked_why,
                  const std::string& pending_why) {
  using methods::slot_note;
  for (const Slot& sl : k.slots) {
    if (sl.state == SlotState::Pending)
      b.notes.push_back(slot_note(k.order, k.shipment, sl, pending_why));
    if (sl.state == SlotState::Placed && sl.product.flipped() && !sl.upside_down)
      b.notes.push_back(slot_note(k.order, k.shipment, sl,
                                  sl.flips > 0 ? "placed upright (flipping failed)"
                                               : "placed upright (flipping not possible)"));
    if (sl.state == SlotState::Placed && !sl.checked)
      b.notes.push_back(slot_note(k.order, k.shipment, sl, unchecked_why));
  }
}

void note_unfinished_kits(Belief& b) {
  for (const Kit& k : b.kits) {
    if (k.finished || k.cancelled) continue;
    for (const Slot& sl : k.slots)
      if (sl.state == SlotState::Pending)
        b.notes.push_back(methods::slot_note(k.order, k.shipment, sl, "out of time"));
  }
}

}  // namespace raekit::domain
