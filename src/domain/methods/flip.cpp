// hand_over(giver, receiver): the giver's part, held by its top face, taken by the receiver's cup
// on its underside. With the cup pointing down again, the receiver holds the part upside down:
// m_flip (transfer.cpp) places it so on an upside-down target.
//
// A vacuum cup holds a part by the face it touches, so one arm cannot turn a part over. The two
// cups meet over a middle bin: the giver turns its cup sideways (along the rail, towards the
// receiver), the receiver's cup comes from the other side, advances until it touches the part's
// underside and grips it, and only then does the giver let go and back away. The physics decides
// whether the receiver holds it (its vacuum sensor); a part lost on the way falls into the bin.
#include <array>
#include <numbers>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

/// m from the receiver's cup face to the part's underside where it waits before advancing.
constexpr double kMeetGap = 0.06;
/// m the advance may go beyond the believed underside (the part may sit off under the giver's
/// cup); not more: the conflict check takes the whole line, and the wrists meet beyond it.
constexpr double kAdvancePast = 0.015;
/// m the giver backs away from the part after letting go: clear of the receiver's held part.
constexpr double kGiverWithdraw = 0.3;

/// The giver's cup axis at the hand-over: along the rail towards the receiver (arm1 is always at
/// +y of arm2: the two carriages share the rail).
Eigen::Vector3d giver_axis(int giver) { return Eigen::Vector3d(0, giver == 1 ? -1.0 : 1.0, 0); }

/// The cup frame whose axis (z) is `axis` (+-y), turned by `turn` about it: roll -+pi/2, then
/// pitch `turn` (a rotation about world y, the axis). Unturned, the receiver's frame is the
/// giver's turned by pi about its x axis; any turn is fine for the belief
/// (Belief::mark_handed_over computes the part's pose under the receiver from the measured
/// joints).
Eigen::Vector3d cup_rpy(const Eigen::Vector3d& axis, double turn = 0.0) {
  return {axis.y() < 0 ? std::numbers::pi / 2 : -std::numbers::pi / 2, turn, 0};
}

/// The receiver's turns about its cup's axis: a turn moves its wrist links around the axis, so
/// that a hand-over refused in one (an advance within the arm margin of the giver's links) may
/// be made in another (Retry takes the next). Turned by pi, the receiver's fourth link meets the
/// pulley's rim on the advance (ExecHandOverSlow: unexpected contact), so not that one.
constexpr std::array<double, 3> kTurns = {0.0, std::numbers::pi / 2, -std::numbers::pi / 2};

/// A cup's point on the hand-over axis of hand_over(giver `arg(0)`, ...): the giver's (side -1)
/// on the part's top face, the receiver's (side +1) `gap` short of the part's underside.
Eigen::Vector3d cup_point(const Context& c, int side, double gap) {
  const int g = to_int(c.arg(0));
  const double h = top_of(held_type(belief(c), g));
  return handover_point() + side * (h / 2 + L::kCupMargin + gap) * giver_axis(g);
}

/// withdraw(arm_of(c), d), its failure left in Context::last (a shorter one may follow).
acting::Stmt try_withdraw(IntOf arm_of, double d) {
  return acting::step([arm_of, d](const Context& c) -> Step {
    return acting::TryCommand{cmd::withdraw(arm_of(c), d)};
  });
}

bool failed_last(const Context& c) {
  return c.last && c.last->state == acting::CommandState::failed;
}

/// The receiver is at the hand-over (receiver_at_handover): a hand-over in another turn failed
/// and Retry is here with the next.
bool receiver_still_there(const Context& c) {
  return receiver_at_handover(belief(c), to_int(c.arg(1)));
}

}  // namespace

void register_flip(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  IntOf giver = [](const Context& c) { return to_int(c.arg(0)); };
  IntOf receiver = [](const Context& c) { return to_int(c.arg(1)); };
  lib.add(MethodTemplate{
      .name = "m_hand_over",
      .task = "hand_over",
      .parameters = {"turn"},
      .params = [](const Task&, const State&) {
        std::vector<Values> v;
        for (std::size_t k = 0; k < kTurns.size(); ++k) v.push_back({static_cast<int>(k)});
        return v;
      },
      .applicable = applicable<Belief>([](const Task& t, const Values& p, const Belief& b) {
        return can_hand_over(b, int_arg(t, 0), int_arg(t, 1)) &&
               hand_over_turn_applies(b, int_arg(t, 1), to_int(p[0]));
      }),
      .body = program({
          // After a refused advance (Retry, next turn) the receiver still faces the part, and
          // the giver's presenting motion below is "unreachable: all IK solutions in collision"
          // with it (ARIAC qual_b_1 seeds 4 and 5: both other turns refused so): it lets go and
          // backs away along its axis. Not home: that transit passes the giver within the arm
          // margin (arm conflict); its next stand-off is a hand-over motion, which may.
          // Otherwise it starts from home, before the giver comes: its stand-off is solved
          // nearest where it starts, and coming from another task it faced the part in a
          // posture whose fourth link met the pulley's rim (qual_b_1 seed 4, every turn).
          if_(receiver_still_there,
              {suction_off(receiver), try_withdraw(receiver, kGiverWithdraw),
               if_(failed_last, {try_withdraw(receiver, kGiverWithdraw / 2)})},
              {motion(receiver, [](const Context& c) { return cmd::move_home(to_int(c.arg(1))); })}),
          // The giver presents the part: its top face on the cup, the part's centre at the
          // hand-over point.
          motion(giver,
                 [](const Context& c) {
                   const int g = to_int(c.arg(0));
                   return cmd::move_tool(g, cup_point(c, -1, 0.0), cup_rpy(giver_axis(g)));
                 }),
          // The receiver faces it from the other side, short of the underside.
          motion(receiver,
                 [](const Context& c) {
                   const double turn = kTurns.at(static_cast<std::size_t>(to_int(c.param(0))));
                   return cmd::move_tool(to_int(c.arg(1)), cup_point(c, 1, kMeetGap),
                                         cup_rpy(-giver_axis(to_int(c.arg(0))), turn));
                 }),
          suction_on(receiver),
          motion(receiver,
                 [](const Context& c) { return cmd::advance(to_int(c.arg(1)), kMeetGap + kAdvancePast); }),
          if_([](const Context& c) { return !belief(c).arm(to_int(c.arg(1))).gripping; },
              {suction_off(receiver),
               motion(receiver,
                      [](const Context& c) { return cmd::withdraw(to_int(c.arg(1)), kMeetGap); }),
               fail("hand-over: the receiver's cup did not grip")}),
          // Both cups hold it: the giver lets go.
          seq(release_grip(giver)),
          assign<Belief>("receiver holds the part",
                         [](Belief& b, const Context& c) {
                           b.mark_handed_over(to_int(c.arg(0)), to_int(c.arg(1)));
                         }),
          if_([](const Context& c) { return !belief(c).arm(to_int(c.arg(1))).gripping; },
              {fail("hand-over: the part was lost")}),
          // Back away along the cup's axis, and no further: the giver's stow pose at its rail
          // position is next to the receiver's part (arm conflict); the receiver leaves first.
          // The hand-over is done whatever this costs: a line the arm cannot follow all the way
          // (a joint jump near its reach) is tried shorter, then left to the next motion's plan.
          try_withdraw(giver, kGiverWithdraw),
          if_(failed_last, {try_withdraw(giver, kGiverWithdraw / 2)}),
          if_(failed_last, {try_withdraw(giver, kGiverWithdraw / 4)}),
      })});
  (void)o;
}

}  // namespace raekit::domain::methods
