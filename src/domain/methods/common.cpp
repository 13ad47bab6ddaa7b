#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "raekit/domain/reach.hpp"
#include "raekit/domain/recoveries.hpp"

namespace raekit::domain::methods {

SlotRef slot_ref(const Context& c, std::size_t first) {
  return {c.arg(first).as_string(), to_int(c.arg(first + 1)), to_int(c.arg(first + 2))};
}
SlotRef task_slot(const Task& t, std::size_t first) {
  return {t.args.at(first).as_string(), int_arg(t, first + 1), int_arg(t, first + 2)};
}
const Kit& task_kit(const Context& c) {
  return kit_of(belief(c), c.arg(0).as_string(), to_int(c.arg(1)));
}
Kit& task_kit(Belief& b, const Context& c) {
  return kit_of(b, c.arg(0).as_string(), to_int(c.arg(1)));
}

std::string slot_note(const std::string& order, int shipment, const Slot& sl,
                      const std::string& what) {
  return fmt::format("{} shipment {} {} ({}): {}", order, shipment, sl.product.name,
                     sl.product.type, what);
}

Stmt command(std::function<Command(const Context&)> make) {
  return acting::step([make = std::move(make)](const Context& c) -> Step { return make(c); });
}
Stmt command(Command c) {
  return acting::step([c = std::move(c)](const Context&) -> Step { return c; });
}

double top_of(const std::string& type) { return L::part_height(type); }

bool last_true(const Context& c) {
  return c.last && !c.last->result.empty() && c.last->result[0].as_double() > 0.5;
}
bool paused(const Context& c) { return belief(c).pausing(c.arg(0).as_string()); }

namespace {

/// m: a release re-aims when the cup's target moved this far after its move was planned.
constexpr double kReaim = 0.01;

/// Retreat distance: less near the trays, which are at the edge of the arms' reach.
double lift_at(const Belief& b, int arm, const Options& o) {
  return std::abs(b.arm(arm).tcp.y()) > 2.7 ? o.tray_lift : o.lift;
}

/// Cup pose that puts the held part (offset under the cup as last seen) at `target`.
Pose cup_for(const ArmBelief& a, const Pose& target) {
  if (!a.offset_seen) return target;
  Pose cup = target;
  const double psi = wrap_angle(target.rpy.z() - a.held_yaw + a.grip_yaw);
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Vector2d o(c * a.held_offset.x() - s * a.held_offset.y(),
                          s * a.held_offset.x() + c * a.held_offset.y());
  cup.xyz.head<2>() -= o;
  cup.rpy.z() = psi;
  return cup;
}

}  // namespace

Stmt suction_off(IntOf arm_of) {
  return command([=](const Context& c) { return cmd::suction(arm_of(c), false); });
}
Stmt suction_on(IntOf arm_of) {
  return command([=](const Context& c) { return cmd::suction(arm_of(c), true); });
}

std::vector<Stmt> release_grip(IntOf arm_of) {
  return {acting::assign<Belief>(
              "releasing", [=](Belief& b, const Context& c) { b.arm(arm_of(c)).releasing = true; }),
          suction_off(arm_of)};
}

std::string kit_owner(const Context& c) {
  // Never throws: a finally update may run after the kit was replaced (an update's abort).
  const Kit* k = belief(c).kit(c.arg(0).as_string(), to_int(c.arg(1)));
  return k && k->agv ? arm_owner(k->agv) : std::string();
}

namespace {

/// Wait (0.5 s at a time, while there is time and `may_wait(c)`, when given) while `blocked(c)`;
/// fail with `why` if it still is.
Stmt wait_while_blocked(std::function<bool(const Context&)> blocked, std::string why,
                        const Options& o, std::function<bool(const Context&)> may_wait = {}) {
  using namespace acting;
  return seq({
      while_(
          [=](const Context& c) {
            return blocked(c) && !out_of_time(belief(c), o) && (!may_wait || may_wait(c));
          },
          {command(cmd::wait(0.5))}),
      if_(blocked, {fail(std::move(why))}),
  });
}

}  // namespace

Stmt claim_arms(std::function<std::vector<int>(const Context&)> arms_of, OwnerOf owner_of,
                const Options& o) {
  using namespace acting;
  auto all_free = [=](const Context& c) {
    for (int a : arms_of(c))
      if (!arm_free_for(belief(c), a, owner_of(c))) return false;
    return true;
  };
  return seq({
      wait_while_blocked([=](const Context& c) { return !all_free(c); },
                         "arm claimed by another kit", o),
      assign<Belief>("claim arms",
                     [=](Belief& b, const Context& c) {
                       for (int a : arms_of(c)) b.arm(a).owner = owner_of(c);
                     }),
  });
}

acting::Finally release_arms(OwnerOf owner_of) {
  return [owner_of = std::move(owner_of)](acting::State& s, const Context& c) {
    Belief& b = acting::state_as<Belief>(s);
    const std::string owner = owner_of(c);
    for (int a : {1, 2})
      if (b.arm(a).owner == owner) {  // no owner (no kit bound): the arms nobody claimed
        b.arm(a).owner.clear();
        b.arm(a).work_y.reset();
      }
  };
}

Stmt claim_spot(IntOf arm_of, std::function<double(const Context&)> y_of, const Options& o) {
  using namespace acting;
  auto near = [=](const Context& c) { return near_other_spot(belief(c), arm_of(c), y_of(c), o); };
  auto within_deadline = [=](const Context& c) {
    const Belief& b = belief(c);
    return b.time() - b.arm(arm_of(c)).spot_wait_since < o.spot_wait_max;
  };
  return seq({
      if_(near,
          {// An arm that waits for a spot has left its last one (a failed pick's, or the part
           // it just picked: it is on its way with it): that claim would only hold up the other
           // arm, and two arms each waiting for the other's old spot wait for ever (ARIAC
           // qual_a_3 seed 5: arm1's claim from a failed approach against arm2's place of a
           // stocked part, 400 s to the time limit).
           assign<Belief>("leave the last spot; spot wait since := now",
                          [=](Belief& b, const Context& c) {
                            ArmBelief& a = b.arm(arm_of(c));
                            a.work_y.reset();
                            a.spot_wait_since = b.time();
                          }),
           wait_while_blocked(near, "the other arm works there", o, within_deadline)}),
      assign<Belief>("work spot",
                     [=](Belief& b, const Context& c) { b.arm(arm_of(c)).work_y = y_of(c); }),
  });
}

acting::Finally leave_spot_unless_gripping(IntOf arm_of) {
  return [arm_of = std::move(arm_of)](acting::State& s, const Context& c) {
    ArmBelief& a = acting::state_as<Belief>(s).arm(arm_of(c));
    if (!a.gripping) a.work_y.reset();
  };
}

Stmt leave_spot(IntOf arm_of) {
  return acting::assign<Belief>(
      "left the work spot", [=](Belief& b, const Context& c) { b.arm(arm_of(c)).work_y.reset(); });
}

namespace {

/// The previous command was refused or stopped for the other arm.
bool other_arm_in_the_way(const Context& c) {
  if (!c.last || c.last->state != acting::CommandState::failed) return false;
  const std::string& r = c.last->reason;
  return r.find("arm conflict") != std::string::npos ||
         r.find("arm proximity") != std::string::npos;
}

/// The previous command was a plan refused because the arm starts in collision (a link or the
/// held part touching a bin wall or a tray after a stopped approach or place).
bool started_in_collision(const Context& c) {
  return c.last && c.last->state == acting::CommandState::failed &&
         c.last->reason.find("start in collision") != std::string::npos;
}

}  // namespace

Stmt try_motion(IntOf arm_of, std::function<Command(const Context&)> make) {
  using namespace acting;
  constexpr double kBackOut = 0.12;  // m straight up out of a start in collision
  constexpr int kMaxWaits = 20;
  auto try_it = acting::step([=](const Context& c) -> Step { return TryCommand{make(c)}; });
  return seq({
      try_it,
      while_(
          [=](const Context& c) {
            return other_arm_in_the_way(c) && belief(c).arm(arm_of(c)).conflict_waits < kMaxWaits;
          },
          {assign<Belief>("conflict waits += 1",
                          [=](Belief& b, const Context& c) { ++b.arm(arm_of(c)).conflict_waits; }),
           command(cmd::wait(0.5)), try_it}),
      // A plan that cannot start where the arm is: straight up first (a Cartesian line needs no
      // plan), then once more. Without it an arm stopped with a link on a bin wall failed every
      // later motion, and its kit every slot (ARIAC sample_not_enough_products, both arms at
      // work: 22 -> 6).
      if_(started_in_collision,
          {assign<Belief>(std::string(kRecoveryLabel) + "back out of a start in collision",
                          [](Belief&, const Context&) {}),
           command([=](const Context& c) { return cmd::retreat(arm_of(c), kBackOut); }), try_it}),
      // (Control structures yield no step: a motion that went through at once costs no tick.)
      if_([=](const Context& c) { return belief(c).arm(arm_of(c)).conflict_waits > 0; },
          {assign<Belief>("conflict waits := 0",
                          [=](Belief& b, const Context& c) { b.arm(arm_of(c)).conflict_waits = 0; })}),
  });
}

namespace {

Stmt fail_if_motion_failed() {
  using namespace acting;
  return if_([](const Context& c) { return c.last && c.last->state == CommandState::failed; },
             {acting::step([](const Context& c) -> Step {
               return Fail{"motion failed" + (c.last->reason.empty() ? "" : ": " + c.last->reason)};
             })});
}

}  // namespace

Stmt motion(IntOf arm_of, std::function<Command(const Context&)> make) {
  return acting::seq({try_motion(std::move(arm_of), std::move(make)), fail_if_motion_failed()});
}

bool goal_unreachable(const Context& c) {
  return c.last && c.last->state == acting::CommandState::failed &&
         c.last->reason.find("unreachable") != std::string::npos;
}

Stmt retreat_lift(IntOf arm_of, const Options& o) {
  return motion(arm_of, [=](const Context& c) {
    return cmd::retreat(arm_of(c), lift_at(belief(c), arm_of(c), o));
  });
}

Stmt clear_other_arm(IntOf arm_of, std::function<double(const Context&)> y_of) {
  using namespace acting;
  auto near = [=](const Context& c) {
    const int other = 3 - arm_of(c);
    const double base_y = L::kArmBaseY[other - 1] + belief(c).arm(other).q[0];
    return std::abs(base_y - y_of(c)) < 1.1;
  };
  IntOf other_of = [=](const Context& c) { return 3 - arm_of(c); };
  auto rail_away = motion(other_of, [=](const Context& c) {
    const int other = 3 - arm_of(c);
    return cmd::rail(other, other == 1 ? L::kRailTravel : -L::kRailTravel);
  });
  auto mine = [=](const Context& c) { return belief(c).arm(arm_of(c)).owner; };
  return seq({
      // Ours already (a relay holds both arms, or nothing is claimed: no kit runs concurrently).
      if_([=](const Context& c) {
            return near(c) && belief(c).arm(3 - arm_of(c)).owner == mine(c);
          },
          {rail_away}),
      // Free: claimed for the move only (this method's finally releases it if the move fails).
      if_([=](const Context& c) {
            return near(c) && belief(c).arm(3 - arm_of(c)).owner.empty() && !mine(c).empty();
          },
          {assign<Belief>("claim other arm",
                          [=](Belief& b, const Context& c) {
                            b.arm(3 - arm_of(c)).owner = b.arm(arm_of(c)).owner;
                          }),
           rail_away,
           assign<Belief>("release other arm", [=](Belief& b, const Context& c) {
             b.arm(3 - arm_of(c)).owner.clear();
           })}),
  });
}

std::vector<Stmt> pick_steps(IntOf arm_of, IntOf part_of, bool belt, const Options& o,
                             bool recover, std::function<double(const Context&)> belt_min_y) {
  using namespace acting;
  std::vector<Stmt> s;
  // The part's spot first: where it lies, or where a belt part will be caught (the intercept
  // itself is fixed after any wait for the spot). The belt part's own y was claimed before:
  // upstream, near the other arm's spot, the claim waited until the part had passed.
  s.push_back(claim_spot(
      arm_of,
      [=](const Context& c) {
        const Belief& b = belief(c);
        const BeliefPart* p = b.find(part_of(c));
        if (!p) return b.arm(arm_of(c)).tcp.y();
        return belt ? belt_intercept_y(b, arm_of(c), *p, o) : b.predicted(*p).y();
      },
      o));
  s.push_back(assign<Belief>("reserve part", [=](Belief& b, const Context& c) {
    b.clear_reservations(arm_of(c));
    BeliefPart* p = b.find(part_of(c));
    if (!p) return;
    p->reserved = true;
    p->reserved_by = arm_of(c);
    ++p->pick_tries;
    if (belt) {
      const Eigen::Vector3d x = b.predicted(*p);
      b.arm(arm_of(c)).belt_target =
          Eigen::Vector3d(x.x(), belt_intercept_y(b, arm_of(c), *p, o), x.z());
    }
  }));
  s.push_back(if_([=](const Context& c) { return belief(c).find(part_of(c)) == nullptr; },
                  {fail("part no longer believed")}));
  if (belt) {
    // Waited too long for the work spot: the part went by (the motion to an intercept out of
    // reach would only spend the planner's budget and fail).
    s.push_back(if_(
        [=](const Context& c) {
          const double y = belief(c).arm(arm_of(c)).belt_target.y();
          return y < belt_reach(arm_of(c)).lo || (belt_min_y && y < belt_min_y(c));
        },
        {fail("belt part passed")}));
  }
  s.push_back(clear_other_arm(arm_of, [=](const Context& c) {
    return belief(c).predicted(*belief(c).find(part_of(c))).y();
  }));
  auto above = [=](const Context& c, double dz) {
    const Belief& b = belief(c);
    const BeliefPart& p = *b.find(part_of(c));
    const Eigen::Vector3d x = belt ? b.arm(arm_of(c)).belt_target : b.predicted(p);
    // A part lying upside down has its origin (its bottom face) on top.
    const double top = upside_down(p.pose) ? 0.0 : top_of(p.type);
    return cmd::move_above(arm_of(c), Eigen::Vector3d(x.x(), x.y(), x.z() + top + dz),
                           wrap_angle(p.pose.rpy.z()));
  };
  s.push_back(motion(arm_of, [=](const Context& c) { return above(c, belt ? o.belt_hover : o.pregrasp); }));
  s.push_back(suction_on(arm_of));
  if (belt) {
    // Wait until the part is due under the cup, then approach. Lost or due already: suction off
    // and up before failing, since the cup hovers just above the belt and the part (or the next
    // one) would run into it or be gripped (a retry's first motion then stopped on the contact).
    auto due_in = [=](const Context& c) -> std::optional<double> {
      const Belief& b = belief(c);
      const BeliefPart* p = b.find(part_of(c));
      if (!p) return std::nullopt;
      const double dy = b.predicted(*p).y() - b.arm(arm_of(c)).belt_target.y();
      return dy / b.options().belt_speed - o.belt_descend;
    };
    s.push_back(if_(
        [=](const Context& c) {
          const auto dt = due_in(c);
          return !dt || *dt < 0.0;
        },
        {suction_off(arm_of),
         motion(arm_of, [=](const Context& c) { return cmd::retreat(arm_of(c), o.lift); }),
         step([=](const Context& c) -> Step {
           return Fail{belief(c).find(part_of(c)) ? "belt part missed" : "belt part lost"};
         })}));
    s.push_back(command(
        [=](const Context& c) { return cmd::wait(std::max(0.0, due_in(c).value_or(0.0))); }));
    s.push_back(motion(arm_of, [=](const Context& c) {
      return cmd::approach(arm_of(c), o.belt_hover + o.approach_extra);
    }));
  } else {
    s.push_back(motion(arm_of, [=](const Context& c) {
      return cmd::approach(arm_of(c), o.pregrasp + o.approach_extra);
    }));
  }
  s.push_back(suction_on(arm_of));
  s.push_back(if_([](const Context& c) { return !last_true(c); },
                  {suction_off(arm_of), retreat_lift(arm_of, o), fail("no grip")}));
  s.push_back(assign<Belief>("held := part", [=](Belief& b, const Context& c) {
    const BeliefPart* p = b.find(part_of(c));
    const double cup_yaw = p ? wrap_angle(p->pose.rpy.z()) : 0.0;
    b.mark_held(arm_of(c), part_of(c));
    b.arm(arm_of(c)).grip_yaw = cup_yaw;
  }));
  s.push_back(retreat_lift(arm_of, o));
  // Dropped while lifting (a grip slip): suction off (the vacuum grips again only after it was
  // switched off), then the dropped-part recovery, or fail (a discard's pick).
  std::vector<Stmt> dropped = {suction_off(arm_of)};
  if (recover) {
    dropped.push_back(command(cmd::wait(1.0)));  // let it land and the cameras see where
    dropped.push_back(step([=](const Context& c) -> Step {
      const ArmBelief& a = belief(c).arm(arm_of(c));
      if (a.drop_type.empty()) return Fail{"dropped while lifting"};
      return Subtask{Task{"recover_part", {arm_of(c), a.drop_type}}, {}};
    }));
  } else {
    dropped.push_back(fail("dropped while lifting"));
  }
  s.push_back(if_([=](const Context& c) { return !belief(c).arm(arm_of(c)).gripping; }, dropped));
  if (belt) {
    // A belt grasp is rarely centred: show the part to the belt camera to see where it sits
    // (arm1 only: the camera is beyond arm2's reach).
    const Eigen::Vector3d show(L::kBeltX - 0.1, 2.9, L::kBeltTopZ + 0.25);
    s.push_back(if_([=](const Context& c) { return can_reach(arm_of(c), show, 0.0); },
                    {motion(arm_of, [=](const Context& c) {
                       return cmd::move_above(arm_of(c), show, belief(c).arm(arm_of(c)).grip_yaw);
                     }),
                     command(cmd::sense("logical_camera_belt")),
                     command(cmd::sense("logical_camera_belt"))}));
  }
  return s;
}

std::vector<Stmt> stock_held_steps(IntOf arm_of, const Options& o) {
  using namespace acting;
  std::vector<Stmt> s;
  // The spot, chosen with the part in hand (the bins as the cameras see them now); the belt
  // intercept's scratch field holds it for the release, as the relay's hand-off does.
  auto choose = [=](Belief& b, const Context& c) {
    const int arm = arm_of(c);
    Eigen::Vector3d spot;
    b.arm(arm).belt_target =
        stock_spot(b, arm, held_type(b, arm), &spot) ? spot : Eigen::Vector3d::Zero();
    return !b.arm(arm).belt_target.isZero();
  };
  s.push_back(assign<Belief>("stock spot", [=](Belief& b, const Context& c) { choose(b, c); }));
  s.push_back(if_([=](const Context& c) { return belief(c).arm(arm_of(c)).belt_target.isZero(); },
                  {fail("no free spot in a bin")}));
  // A spot the arm cannot reach above is remembered (stock_spot skips it from then on).
  Retarget another = [=](Belief& b, const Context& c) {
    ArmBelief& a = b.arm(arm_of(c));
    a.unreachable_spots.push_back(a.belt_target);
    return choose(b, c);
  };
  return cat(std::move(s), release_steps(
                               arm_of,
                               [=](const Context& c) {
                                 // The part keeps its yaw (the wrist does not turn): the held
                                 // part's yaw as last seen, else the cup's at the grip.
                                 const ArmBelief& a = belief(c).arm(arm_of(c));
                                 Pose p;
                                 p.xyz = a.belt_target;
                                 p.rpy = Eigen::Vector3d(0, 0, a.offset_seen ? a.held_yaw : a.grip_yaw);
                                 return p;
                               },
                               o, false, another));
}

std::vector<Stmt> throw_held_steps(IntOf arm_of) {
  using namespace acting;
  return {
      assign<Belief>("throw armed",
                     [=](Belief& b, const Context& c) {
                       b.arm(arm_of(c)).throw_state = ArmBelief::Throw::Armed;
                     }),
      motion(arm_of,
             [=](const Context& c) {
               return cmd::move_above(arm_of(c), discard_transit_end(arm_of(c)), 0.0);
             }),
      while_(
          [=](const Context& c) {
            const ArmBelief& a = belief(c).arm(arm_of(c));
            return a.throw_state == ArmBelief::Throw::Fired &&
                   belief(c).time() - a.throw_fired_at < 2.0;
          },
          {command(cmd::wait(0.1))}),
      // No let-go on the way (e.g. a rollout without the run loop): let go here, over the
      // area's far side.
      if_([=](const Context& c) { return belief(c).arm(arm_of(c)).held != 0; },
          release_grip(arm_of)),
  };
}

std::vector<Stmt> release_steps(IntOf arm_of, std::function<Pose(const Context&)> target_of,
                                const Options& o, bool throw_if_faulty, Retarget retarget) {
  using namespace acting;
  auto above_target = [=](const Context& c) {
    const Pose t = cup_for(belief(c).arm(arm_of(c)), target_of(c));
    return cmd::move_above(
        arm_of(c),
        Eigen::Vector3d(t.xyz.x(), t.xyz.y(),
                        t.xyz.z() + top_of(held_type(belief(c), arm_of(c))) + o.place_above),
        wrap_angle(t.rpy.z()));
  };
  auto go_above = [=] {
    return std::vector<Stmt>{
        claim_spot(arm_of, [=](const Context& c) { return target_of(c).xyz.y(); }, o),
        clear_other_arm(arm_of, [=](const Context& c) { return target_of(c).xyz.y(); }),
        try_motion(arm_of, above_target)};
  };
  std::vector<Stmt> s;
  if (retarget) {
    s.push_back(assign<Belief>("retargets := 0",
                               [=](Belief& b, const Context& c) { b.arm(arm_of(c)).retargets = 0; }));
  }
  s = cat(std::move(s), go_above());
  if (retarget) {
    // A target chosen from the belief can still be one no IK solution reaches free of the cell
    // (a bin spot by the rail, with the held part's yaw: gen_ariac2019-finals_23, a disk thrown
    // away for it): another, not the method's failure.
    std::vector<Stmt> again{
        assign<Belief>("another target (the last unreachable)",
                       [=](Belief& b, const Context& c) {
                         ArmBelief& a = b.arm(arm_of(c));
                         const int n = a.retargets + 1;
                         a.retargets = retarget(b, c) ? n : -1;
                       }),
        if_([=](const Context& c) { return belief(c).arm(arm_of(c)).retargets < 0; },
            {fail("no other target")})};
    s.push_back(while_(
        [=](const Context& c) {
          return goal_unreachable(c) && belief(c).arm(arm_of(c)).retargets < kRetargets;
        },
        cat(std::move(again), go_above())));
  }
  s.push_back(fail_if_motion_failed());
  // A part taken over from the other arm's cup sits where the hand-over computed it
  // (Belief::mark_handed_over), which is as good as the giver's grasp was known; the cameras over
  // the tray see it on the way and correct that: aim again when it moved the cup's target by
  // more than kReaim (ARIAC qual_b_1 seed 5: a flipped pulley from a belt grasp, released 3.8 cm
  // off, lost by the tray camera, and the next part pressed onto it). Only for those: for every
  // place, the re-aim's second move crossed final_01's drop region over the tray (seed 1: 18 ->
  // 13 points).
  s.push_back(if_(
      [=](const Context& c) {
        const ArmBelief& a = belief(c).arm(arm_of(c));
        const Pose t = cup_for(a, target_of(c));
        return a.gripping && a.held_flipped &&
               (t.xyz.head<2>() - a.tcp.head<2>()).norm() > kReaim;
      },
      {motion(arm_of, above_target)}));
  // Suction off before failing: after a lost grip the vacuum grips again only once it was
  // switched off (sim::World), so the recovery's re-pick would touch the part and not hold it
  // (a generated trial's drop onto the tray: every re-pick "no grip", the next part pressed
  // onto the dropped one until the place timed out).
  std::vector<Stmt> put_down;
  put_down.push_back(if_([=](const Context& c) { return !belief(c).arm(arm_of(c)).gripping; },
                         {suction_off(arm_of), fail("dropped in transit")}));
  put_down.push_back(motion(arm_of, [=](const Context& c) {
    const Pose t = target_of(c);
    return cmd::descend_to(arm_of(c), t.xyz.z() + top_of(held_type(belief(c), arm_of(c))) +
                                          L::kCupMargin + o.place_gap);
  }));
  for (Stmt& r : release_grip(arm_of)) put_down.push_back(std::move(r));
  put_down.push_back(assign<Belief>("part := released", [=](Belief& b, const Context& c) {
    b.mark_released(arm_of(c), target_of(c));
  }));
  put_down.push_back(retreat_lift(arm_of, o));
  if (!throw_if_faulty) {
    s = cat(std::move(s), put_down);
    s.push_back(leave_spot(arm_of));
    return s;
  }
  // The quality sensor over the tray sees a faulty part carried into its view
  // (Belief::observe_quality): thrown away from the air, it costs no descent, release, check,
  // pick from the tray and lift.
  std::vector<Stmt> throw_away = throw_held_steps(arm_of);
  throw_away.push_back(assign<Belief>("faulty part thrown away", [=](Belief& b, const Context& c) {
    b.mark_discarded(arm_of(c));
  }));
  s.push_back(if_(
      [=](const Context& c) {
        const ArmBelief& a = belief(c).arm(arm_of(c));
        const BeliefPart* p = a.gripping ? belief(c).find(a.held) : nullptr;
        return p && p->faulty;
      },
      throw_away, put_down));
  s.push_back(leave_spot(arm_of));
  return s;
}

std::string held_type(const Belief& b, int arm) {
  const BeliefPart* p = b.find(b.arm(arm).held);
  return p ? p->type : std::string();
}

std::vector<Stmt> cat(std::vector<Stmt> a, const std::vector<Stmt>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace raekit::domain::methods
