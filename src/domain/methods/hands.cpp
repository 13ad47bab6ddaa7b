// clear_hands([owner]): let go of whatever an arm still holds (after an abort, before a transfer
// or a delivery): the arms `owner` (a kit's claim key) holds and the free ones, never an arm
// another kit holds (it may be carrying that kit's part). No owner: the free arms only.
#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

/// Let go of arm `arm`'s part where the cup is now: it is forgotten (found again by the
/// cameras, or lost).
std::vector<Stmt> drop_here(int arm) {
  using namespace acting;
  return cat(release_grip([arm](const Context&) { return arm; }),
             {assign<Belief>("dropped", [=](Belief& b, const Context&) { b.mark_discarded(arm); })});
}

/// clear_hands(owner)'s owner: its argument, "" (no kit: only unclaimed arms) without one.
std::string owner_arg(const Task& t) { return t.args.empty() ? std::string() : t.args[0].as_string(); }

/// Whether clear_hands clears arm `arm` (clears_arm: it grips and its owner is the task's or
/// nobody).
bool clears(const Context& c, int arm) { return clears_arm(belief(c), arm, owner_arg(c.task)); }

/// The claim on a free arm that clear_hands(owner) clears: held for the clearing only, and
/// never the owner's own claim (a transfer that holds the arm keeps it after its clear_hands).
std::string clearing_owner(const Context& c) { return owner_arg(c.task) + "#clear"; }

/// A free arm's claim for the clearing (the check and the claim in one Progress): two kits'
/// clear_hands, or a kit's clear_hands and the other kit's transfer, never move one arm at once
/// (the second's commands failed "arm 1 is busy", and each failure cost its kit a slot).
Stmt claim_for_clearing(int arm) {
  return acting::assign<Belief>("claim arm to clear", [=](Belief& b, const Context& c) {
    if (b.arm(arm).owner.empty()) b.arm(arm).owner = clearing_owner(c);
  });
}

/// A finally update: the arms claimed for clearing are free again.
void release_clearing(acting::State& s, const Context& c) {
  Belief& b = acting::state_as<Belief>(s);
  for (int a : {1, 2})
    if (b.arm(a).owner == clearing_owner(c)) b.arm(a).owner.clear();
}

/// One arm's part: (back out straight up,) over the discard area, let go.
Stmt clear_arm(int arm, bool back_out, const Options& o) {
  std::vector<Stmt> body{claim_for_clearing(arm)};
  IntOf arm_of = [=](const Context&) { return arm; };
  if (back_out) body.push_back(retreat_lift(arm_of, o));
  body.push_back(motion(arm_of, [=](const Context&) {
    return cmd::move_above(arm, throw_spot(arm), 0.0);
  }));
  body = cat(std::move(body), drop_here(arm));
  return acting::if_([=](const Context& c) { return clears(c, arm); }, body);
}

}  // namespace

void register_hands(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  // An alternative needing no motion (so it works when no plan can start): let go right there,
  // over a bin or the floor, where the part is found again or lost. Never over a tray: a part
  // let go where a place just failed lies in (or tilted across) the slot and blocks every later
  // place of it (ARIAC qual_b_1 lost a pulley slot so); m_clear moves away first.
  lib.add(MethodTemplate{
      .name = "m_release_here",
      .task = "clear_hands",
      .applicable = applicable<Belief>(
          [](const Task& t, const Values&, const Belief& b) {
            return can_release_here(b, owner_arg(t));
          }),
      .body = program({
          if_([](const Context& c) { return clears(c, 1); }, cat({claim_for_clearing(1)}, drop_here(1))),
          if_([](const Context& c) { return clears(c, 2); }, cat({claim_for_clearing(2)}, drop_here(2))),
      }),
      .finally = release_clearing});
  lib.add(MethodTemplate{
      .name = "m_clear",
      .task = "clear_hands",
      .body = program({clear_arm(1, false, o), clear_arm(2, false, o)}),
      .finally = release_clearing});
  // The plan from where the arm is was refused (a failed place left the held part or the cup
  // touching a tray or a bin wall: "start in collision"): back out straight up first, a
  // Cartesian line that needs no plan, then as m_clear. Without it a failed place over a tray
  // failed clear_hands, and with it the whole order (ARIAC-like generated trials lost all of
  // their shipments so).
  lib.add(MethodTemplate{
      .name = "m_back_out",
      .task = "clear_hands",
      .applicable = applicable<Belief>(
          [](const Task& t, const Values&, const Belief& b) { return can_back_out(b, owner_arg(t)); }),
      .body = program({clear_arm(1, true, o), clear_arm(2, true, o)}),
      .finally = release_clearing});
}

}  // namespace raekit::domain::methods
