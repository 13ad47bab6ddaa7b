// clear_hands(): let go of whatever an arm still holds (after an abort, before a transfer or a
// delivery).
#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

/// Let go of arm `arm`'s part where the cup is now: it is forgotten (found again by the
/// cameras, or lost).
std::vector<Stmt> drop_here(int arm) {
  using namespace acting;
  return {assign<Belief>("releasing", [=](Belief& b, const Context&) { b.arm(arm).releasing = true; }),
          command(cmd::suction(arm, false)),
          assign<Belief>("dropped", [=](Belief& b, const Context&) { b.mark_discarded(arm); })};
}

/// One arm's part: (back out straight up,) over the discard area, let go.
Stmt clear_arm(int arm, bool back_out, const Options& o) {
  std::vector<Stmt> body;
  if (back_out) body.push_back(retreat_lift([=](const Context&) { return arm; }, o));
  body.push_back(command(cmd::move_above(arm, throw_spot(arm), 0.0)));
  body = cat(std::move(body), drop_here(arm));
  return acting::if_([=](const Context& c) { return belief(c).arm(arm).gripping; }, body);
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
          [](const Task&, const Values&, const Belief& b) { return can_release_here(b); }),
      .body = program({
          if_([](const Context& c) { return belief(c).arm(1).gripping; }, drop_here(1)),
          if_([](const Context& c) { return belief(c).arm(2).gripping; }, drop_here(2)),
      })});
  lib.add(MethodTemplate{
      .name = "m_clear",
      .task = "clear_hands",
      .body = program({clear_arm(1, false, o), clear_arm(2, false, o)})});
  // The plan from where the arm is was refused (a failed place left the held part or the cup
  // touching a tray or a bin wall: "start in collision"): back out straight up first, a
  // Cartesian line that needs no plan, then as m_clear. Without it a failed place over a tray
  // failed clear_hands, and with it the whole order (ARIAC-like generated trials lost all of
  // their shipments so).
  lib.add(MethodTemplate{
      .name = "m_back_out",
      .task = "clear_hands",
      .applicable = applicable<Belief>(
          [](const Task&, const Values&, const Belief& b) { return can_back_out(b); }),
      .body = program({clear_arm(1, true, o), clear_arm(2, true, o)})});
}

}  // namespace raekit::domain::methods
