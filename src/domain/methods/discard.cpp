// discard(agv, part): pick a part from a tray and put it into a bin, throw it away off the tray,
// or leave it.
// let_go(arm): the event of a discard transit over the discard area.
#include <fmt/format.h>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

/// discard(agv, part)'s claim key: the kit on the tray's AGV.
std::string tray_owner(const Context& c) { return arm_owner(to_int(c.arg(0))); }

/// The slots that part `id` filled are to fill again: it left the tray.
void free_slots_of(Belief& b, int id) {
  for (auto& k : b.kits)
    for (auto& sl : k.slots)
      if (sl.state == SlotState::Placed && sl.part == id) {
        sl.state = SlotState::Pending;
        sl.part = 0;
        sl.checked = false;
      }
}

}  // namespace

void register_discard(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  IntOf arm_param = [](const Context& c) { return to_int(c.param(0)); };
  IntOf part_arg = [](const Context& c) { return to_int(c.arg(1)); };
  auto claim_and_try = [=] {
    return std::vector<Stmt>{
        claim_arms([](const Context& c) { return std::vector<int>{to_int(c.param(0))}; },
                   tray_owner, o),
        assign<Belief>("unreserve, tries += 1", [](Belief& b, const Context& c) {
          if (BeliefPart* p = b.find(to_int(c.arg(1)))) {
            p->reserved = false;
            ++p->discard_tries;
          }
        })};
  };
  // A good part that the live kits want more of than the bins hold goes into a bin, not away:
  // after an update, the part the new order no longer wants may be the one a priority order
  // needs (a generated finals trial: the update's unwanted disks thrown away while the priority
  // order announced with it wanted two, the last good ones; both its kits then lacked one).
  lib.add(MethodTemplate{
      .name = "m_put_back",
      .task = "discard",
      .parameters = {"arm"},
      .params = [](const Task&, const State&) { return std::vector<Values>{{1}, {2}}; },
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        return can_put_back(b, to_int(p[0]), int_arg(t, 1), o, int_arg(t, 0));
      }),
      .body = program(cat(cat(claim_and_try(), pick_steps(arm_param, part_arg, false, o, false)),
                          cat(stock_held_steps(arm_param, o),
                              {assign<Belief>("part put back", [](Belief& b, const Context& c) {
                                free_slots_of(b, to_int(c.arg(1)));
                              })}))),
      .finally = release_arms(tray_owner)});
  lib.add(MethodTemplate{
      .name = std::string(kThrowAwayMethod),
      .task = "discard",
      .parameters = {"arm"},
      .params = [](const Task&, const State&) { return std::vector<Values>{{1}, {2}}; },
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        const int part = int_arg(t, 1), agv = int_arg(t, 0);
        return can_throw_away(b, to_int(p[0]), part, o, agv) && !can_put_back(b, 1, part, o, agv) &&
               !can_put_back(b, 2, part, o, agv);
      }),
      .body = program(cat(
          claim_and_try(),
          // Then away from the tray across the discard area.
          cat(cat(pick_steps(arm_param, part_arg, false, o, false), throw_held_steps(arm_param)),
              {
                  assign<Belief>("part thrown away",
                                 [](Belief& b, const Context& c) {
                                   free_slots_of(b, to_int(c.arg(1)));
                                   b.mark_discarded(to_int(c.param(0)));
                                 }),
              }))),
      .finally = release_arms(tray_owner)});
  // Every arm's discard failed (a part that gives no grip, e.g. lying tilted on a tray wall):
  // leave it there rather than fail the kit, and with it the whole order. A faulty part that
  // fills a slot loses that slot (the next part would go on top of it); an unwanted one costs
  // only the all-products bonus.
  lib.add(MethodTemplate{
      .name = "m_leave_on_tray",
      .task = "discard",
      // Only once every arm that reaches it has tried (a planner must not choose it first).
      .applicable = applicable<Belief>([=](const Task& t, const Values&, const Belief& b) {
        return can_leave_on_tray(b, int_arg(t, 1), o);
      }),
      .body = program({assign<Belief>("part left on the tray", [](Belief& b, const Context& c) {
        const int id = to_int(c.arg(1));
        BeliefPart* p = b.find(id);
        if (p) p->left = true;
        for (auto& k : b.kits)
          for (auto& sl : k.slots)
            if (sl.state == SlotState::Placed && sl.part == id && !k.cancelled) {
              sl.state = SlotState::Lost;
              sl.reason = "a faulty part there could not be removed";
              b.notes.push_back(slot_note(k.order, k.shipment, sl, sl.reason));
            }
        b.notes.push_back(fmt::format("agv{}: could not remove {} (part {}) from the tray; left "
                                      "there",
                                      to_int(c.arg(0)), p ? p->type : std::string("a part"), id));
      })})});

  // let_go(arm): the event of a discard transit over the discard area (run.cpp posts it):
  // suction off while the transit goes on.
  IntOf arm_arg = [](const Context& c) { return to_int(c.arg(0)); };
  lib.add(MethodTemplate{
      .name = "m_let_go",
      .task = "let_go",
      .body = program(cat(release_grip(arm_arg),
                          {assign<Belief>("thrown away", [](Belief& b, const Context& c) {
                            b.mark_discarded(to_int(c.arg(0)));
                          })}))});
}

}  // namespace raekit::domain::methods
