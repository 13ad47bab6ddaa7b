// transfer(order, shipment, slot): which arm(s) bring a part to the slot.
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

/// clear_hands(the kit's claim key): the arms this kit holds (and free ones), never the other
/// kit's.
Stmt clear_hands_of_kit() {
  return acting::step([](const Context& c) -> Step {
    return Subtask{Task{"clear_hands", {kit_owner(c)}}, {}};
  });
}

}  // namespace

void register_transfer(MethodLibrary& lib, const Options& o) {
  using namespace acting;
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
      .params = [](const Task&, const State&) { return std::vector<Values>{{1, 2}, {2, 1}}; },
      .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
        return can_relay(b, task_slot(t), to_int(p[0]), to_int(p[1]), o);
      }),
      .body = program(cat(
          {
              claim_arms([](const Context& c) { return std::vector<int>{1, 2}; }, kit_owner, o),
              clear_hands_of_kit(),
              get_part_for_slot(),
              assign<Belief>("hand-off spot",
                             [](Belief& b, const Context& c) {
                               Eigen::Vector3d spot;
                               if (!handoff_spot(b, &spot))
                                 spot = Eigen::Vector3d(L::kBinX, L::kBinY[3], L::kBinFloorZ);
                               // scratch for the release
                               b.arm(to_int(c.param(0))).belt_target = spot;
                             }),
          },
          cat(release_steps([](const Context& c) { return to_int(c.param(0)); },
                            [](const Context& c) {
                              Pose p;
                              p.xyz = belief(c).arm(to_int(c.param(0))).belt_target;
                              return p;
                            },
                            o),
              {
                  motion([](const Context& c) { return to_int(c.param(0)); },
                         [](const Context& c) { return cmd::move_home(to_int(c.param(0))); }),
                  step([](const Context& c) -> Step {
                    // The part we just put down at the spot.
                    const Belief& b = belief(c);
                    const int id = handoff_part(b, b.arm(to_int(c.param(0))).belt_target,
                                                slot_of(b, slot_ref(c)).product.type);
                    if (id) return Subtask{Task{"pick_from", {c.param(1), id}}, {}};
                    return Fail{"hand-off part not found"};
                  }),
                  subtask("place_part", {param(1), arg(0), arg(1), arg(2)}),
              }))),
      .finally = release_arms(kit_owner)});
}

}  // namespace raekit::domain::methods
