// transfer(order, shipment, slot): which arm(s) bring a part to the slot, and how (m_flip turns
// it over on the way).
#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

/// get_part(arm `param(0)`, the slot's type): the first leg of both methods.
Stmt get_part_for_slot() {
  return acting::step([](const Context& c) -> Step {
    return Subtask{
        Task{"get_part", {c.param(0), slot_of(belief(c), slot_ref(c)).product.type}}, {}};
  });
}

/// Arm `param(putter)` puts its part down at a free hand-off spot in bin 3 or 4 (kept in its
/// ArmBelief::belt_target, scratch for the steps that follow).
std::vector<Stmt> put_down_at_spot(std::size_t putter, const Options& o) {
  using namespace acting;
  IntOf put = [putter](const Context& c) { return to_int(c.param(putter)); };
  std::vector<Stmt> s = {assign<Belief>("hand-off spot", [put](Belief& b, const Context& c) {
    Eigen::Vector3d spot;
    const BeliefPart* held = b.find(b.arm(put(c)).held);
    if (!held || !handoff_spot(b, held->type, &spot))
      spot = Eigen::Vector3d(L::kBinX, L::kBinY[3], L::kBinFloorZ);
    b.arm(put(c)).belt_target = spot;
  })};
  return cat(std::move(s), release_steps(put,
                                         [put](const Context& c) {
                                           Pose p;
                                           p.xyz = belief(c).arm(put(c)).belt_target;
                                           return p;
                                         },
                                         o));
}

/// Arm `param(taker)` picks up the part of the slot's type that arm `param(putter)` put down at
/// its hand-off spot (put_down_at_spot).
Stmt pick_up_from_spot(std::size_t putter, std::size_t taker) {
  return acting::step([putter, taker](const Context& c) -> Step {
    const Belief& b = belief(c);
    const int id = handoff_part(b, b.arm(to_int(c.param(putter))).belt_target,
                                slot_of(b, slot_ref(c)).product.type);
    if (id) return Subtask{Task{"pick_from", {c.param(taker), id}}, {}};
    return acting::Fail{"hand-off part not found"};
  });
}

}  // namespace

Stmt clear_hands_of_kit() {
  return acting::step([](const Context& c) -> Step {
    return Subtask{Task{"clear_hands", {kit_owner(c)}}, {}};
  });
}

std::vector<Stmt> relay_through_spot(std::size_t putter, std::size_t taker, const Options& o) {
  using namespace acting;
  IntOf put = [putter](const Context& c) { return to_int(c.param(putter)); };
  return cat(put_down_at_spot(putter, o),
             {
                 motion(put, [put](const Context& c) { return cmd::move_home(put(c)); }),
                 pick_up_from_spot(putter, taker),
                 subtask("place_part", {param(taker), arg(0), arg(1), arg(2)}),
             });
}

namespace {

/// The part a flip hands over: a bin part when arm `param(0)` fetches one (pick_from), else
/// whatever get_part finds. A part caught on the belt sits off-centre under the cup, by up to the
/// cup's radius and unseen by any camera: turned sideways for the hand-over, such a pulley
/// tilted in the cup and touched the arm's own wrist (ARIAC qual_b_1 seed 5: "arm2_link6
/// touches pulley_part_8" on every try).
Stmt get_part_for_flip(const Options& o) {
  return acting::step([o](const Context& c) -> Step {
    const Belief& b = belief(c);
    const std::string& type = slot_of(b, slot_ref(c)).product.type;
    const auto bin = fetchable_at(b, to_int(c.param(0)), type, Where::Bin, o);
    if (!bin.empty()) return Subtask{Task{"pick_from", {c.param(0), bin.front()}}, {}};
    return Subtask{Task{"get_part", {c.param(0), type}}, {}};
  });
}

/// No camera saw where the fetched part sits under the cup (a belt grasp, off-centre by up to
/// the cup's radius): turned sideways for the hand-over such a pulley met the arm's own wrist
/// (ARIAC qual_b_1 seed 3, "arm2_link6 touches pulley_part_5" on every turn), so it is put down
/// and picked again. Not for a part seen off-centre in a bin grasp: re-grasping those (over 1.5
/// cm off) cost more than it saved (qual_a_3 seed 1: a pulley dropped on the way to the spot).
bool needs_regrasp(const Context& c) {
  const ArmBelief& a = belief(c).arm(to_int(c.param(0)));
  return a.held != 0 && !a.offset_seen;
}

/// A flip's first half: both arms claimed, the flip counted, arm `param(0)` fetches a part
/// (re-grasped centred if need be: put down at a hand-off spot and picked up again) and hands it
/// over to arm `param(1)` (hand_over, flip.cpp), which then holds it by its underside.
std::vector<Stmt> fetch_and_hand_over(const Options& o) {
  using namespace acting;
  std::vector<Stmt> regrasp = put_down_at_spot(0, o);
  regrasp.push_back(pick_up_from_spot(0, 0));
  return {
      claim_arms([](const Context& c) { return std::vector<int>{1, 2}; }, kit_owner, o),
      assign<Belief>("slot.flips += 1",
                     [](Belief& b, const Context& c) { ++slot_of(b, slot_ref(c)).flips; }),
      clear_hands_of_kit(),
      get_part_for_flip(o),
      if_(needs_regrasp, std::move(regrasp)),
      subtask("hand_over", {param(0), param(1)}),
  };
}

}  // namespace

void register_transfer(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  // The two-arm methods' parameters: (1, 2) and (2, 1).
  const auto both_ways = [](const Task&, const State&) {
    return std::vector<Values>{{1, 2}, {2, 1}};
  };
  lib.add(MethodTemplate{
      .name = "m_direct",
      .task = "transfer",
      .parameters = {"arm"},
      .params = [](const Task&, const State&) { return std::vector<Values>{{1}, {2}}; },
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        return can_transfer_direct(b, task_slot(t), to_int(p[0]), o);
      }),
      .body = program({
          claim_arms([](const Context& c) { return std::vector<int>{to_int(c.param(0))}; },
                     kit_owner, o),
          clear_hands_of_kit(),
          get_part_for_slot(),
          subtask("place_part", {param(0), arg(0), arg(1), arg(2)}),
      }),
      .finally = release_arms(kit_owner)});
  // One arm fetches and puts the part down at a hand-off spot in bin 3 or 4; the tray's arm
  // picks it up there and places it.
  lib.add(MethodTemplate{
      .name = "m_relay",
      .task = "transfer",
      .parameters = {"from", "to"},
      .params = both_ways,
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        return can_relay(b, task_slot(t), to_int(p[0]), to_int(p[1]), o);
      }),
      .body = program(cat(
          {
              claim_arms([](const Context& c) { return std::vector<int>{1, 2}; }, kit_owner, o),
              clear_hands_of_kit(),
              get_part_for_slot(),
          },
          relay_through_spot(0, 1, o))),
      .finally = release_arms(kit_owner)});
  // An upside-down target: the giver fetches the part, hands it over to the tray's arm, which
  // then holds it by its underside and places it so (flip.cpp).
  lib.add(MethodTemplate{
      .name = "m_flip",
      .task = "transfer",
      .parameters = {"giver", "receiver"},
      .params = both_ways,
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        return can_flip(b, task_slot(t), to_int(p[0]), to_int(p[1]), o);
      }),
      .body = program(
          cat(fetch_and_hand_over(o), {subtask("place_part", {param(1), arg(0), arg(1), arg(2)})})),
      .finally = release_arms(kit_owner)});
  // An upside-down target whose parts only the tray's arm fetches: it picks the part and hands
  // it to the other arm, which puts it down upside down at a hand-off spot; the tray's arm picks
  // it up there (by its underside, now on top) and places it.
  lib.add(MethodTemplate{
      .name = "m_flip_relay",
      .task = "transfer",
      .parameters = {"arm", "helper"},
      .params = both_ways,
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        return can_flip_relay(b, task_slot(t), to_int(p[0]), to_int(p[1]), o);
      }),
      .body = program(cat(fetch_and_hand_over(o), relay_through_spot(1, 0, o))),
      .finally = release_arms(kit_owner)});
}

}  // namespace raekit::domain::methods
