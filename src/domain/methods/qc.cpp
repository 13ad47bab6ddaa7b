// check_part(order, shipment, slot): quality control of a placed part.
#include <fmt/format.h>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

void register_qc(MethodLibrary& lib, const Options&) {
  using namespace acting;
  auto sense_tray = command([](const Context& c) {
    return cmd::sense(fmt::format("quality_control_sensor_{}", task_kit(c).agv));
  });
  lib.add(MethodTemplate{
      .name = "m_qc_sense",
      .task = "check_part",
      .applicable = applicable<Belief>(
          [](const Task&, const Values&, const Belief& b) { return !b.blackout(); }),
      .body = program({
          sense_tray,
          // One more report so that a part that just settled is seen.
          sense_tray,
          if_(
              [](const Context& c) {
                const Slot& sl = slot_of(belief(c), slot_ref(c));
                const BeliefPart* p = belief(c).find(sl.part);
                return sl.state == SlotState::Placed && p && p->faulty;
              },
              {step([](const Context& c) -> Step {
                return Subtask{
                    Task{"discard", {task_kit(c).agv, slot_of(belief(c), slot_ref(c)).part}}, {}};
              })},
              {assign<Belief>("slot checked", [](Belief& b, const Context& c) {
                Slot& sl = slot_of(b, slot_ref(c));
                sl.checked = true;
                // Placed but the tray camera lost it (slid, dropped): fill it again.
                if (sl.state == SlotState::Placed && !b.find(sl.part)) {
                  sl.state = SlotState::Pending;
                  sl.checked = false;
                }
              })}),
      })});
  lib.add(MethodTemplate{
      .name = "m_qc_deferred",
      .task = "check_part",
      .applicable = applicable<Belief>(
          [](const Task&, const Values&, const Belief& b) { return b.blackout(); }),
      .body = program({assign("check deferred (blackout)", [](State&, const Context&) {})})});
}

}  // namespace raekit::domain::methods
