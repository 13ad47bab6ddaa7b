// place_part(arm, order, shipment, slot): release the held part at the slot's target.
// recover_part(arm, type): after a drop, re-pick the dropped part where the cameras now see it,
// or another.
#include <utility>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

Pose slot_pose(const Belief& b, const SlotRef& r) {
  const Kit& k = kit_of(b, r.order, r.shipment);
  Pose p;
  p.xyz = slot_target(k, r.slot);
  // The yaw as the part will lie (for an upside-down target Rz(yaw) Rx(pi): (0, pi, 0) is yaw
  // pi); a part held by its underside is believed upside down once released (mark_released).
  const orders::Product& product = k.slots.at(r.slot).product;
  p.rpy = Eigen::Vector3d(0, 0, product.flipped() ? lying_yaw(product.pose) : product.pose.rpy.z());
  return p;
}

}  // namespace

void register_place(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  IntOf arm0 = [](const Context& c) { return to_int(c.arg(0)); };
  // m_place and m_place_again share their precondition and body; only the leading steps
  // (`first`) differ.
  auto place_method = [=](std::string name, std::vector<Stmt> first) {
    std::vector<Stmt> body = std::move(first);
    body.push_back(assign<Belief>("slot.part := held", [](Belief& b, const Context& c) {
      slot_of(b, slot_ref(c, 1)).part = b.arm(to_int(c.arg(0))).held;
    }));
    body = cat(std::move(body),
               release_steps(
                   arm0, [](const Context& c) { return slot_pose(belief(c), slot_ref(c, 1)); }, o,
                   /*throw_if_faulty=*/true));
    body.push_back(assign<Belief>("slot placed", [](Belief& b, const Context& c) {
      Slot& sl = slot_of(b, slot_ref(c, 1));
      const BeliefPart* p = b.find(sl.part);
      sl.checked = false;
      sl.state = p && p->where == Where::Tray ? SlotState::Placed : SlotState::Pending;
      sl.upside_down = p && upside_down(p->pose);
    }));
    return MethodTemplate{.name = std::move(name),
                          .task = "place_part",
                          .applicable = applicable<Belief>(
                              [](const Task& t, const Values&, const Belief& b) {
                                return can_place(b, int_arg(t, 0));
                              }),
                          .body = program(std::move(body))};
  };
  lib.add(place_method("m_place", {}));
  // The place failed with the part still held (e.g. a tracking error near the reach limit):
  // up, then once more.
  lib.add(place_method(
      "m_place_again",
      {command([](const Context& c) { return cmd::move_home(to_int(c.arg(0))); })}));
  // A drop on the way (grip slip, drop region): recover, then place again (a fresh place_part).
  lib.add(MethodTemplate{
      .name = "m_recover",
      .task = "place_part",
      .applicable = applicable<Belief>([](const Task& t, const Values&, const Belief& b) {
        return can_recover_drop(b, int_arg(t, 0));
      }),
      .body = program({
          command(cmd::wait(1.0)),  // let it land and the cameras see where
          step([](const Context& c) -> Step {
            return Subtask{
                Task{"recover_part",
                     {c.arg(0), slot_of(belief(c), slot_ref(c, 1)).product.type}},
                {}};
          }),
          subtask("place_part", {arg(0), arg(1), arg(2), arg(3)}),
      })});

  lib.add(MethodTemplate{
      .name = "m_repick_dropped",
      .task = "recover_part",
      .parameters = {"part"},
      .params = bindings<Belief>([=](const Task& t, const Belief& b) {
        std::vector<Values> out;
        for (int id : dropped_candidates(b, int_arg(t, 0), t.args.at(1).as_string(), o))
          out.push_back({id});
        return out;
      }),
      .body = program({
          subtask("pick_from", {arg(0), param(0)}),
      })});
  lib.add(MethodTemplate{
      .name = "m_fetch_another",
      .task = "recover_part",
      .applicable = applicable<Belief>([=](const Task& t, const Values&, const Belief& b) {
        return can_fetch_another(b, int_arg(t, 0), t.args.at(1).as_string(), o);
      }),
      .body = program({subtask("get_part", {arg(0), arg(1)})})});
}

}  // namespace raekit::domain::methods
