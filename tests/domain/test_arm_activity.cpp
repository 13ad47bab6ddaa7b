// ArmActivityTracker: what the overlay's arm lines say, from agendas built by hand (no run).
#include <gtest/gtest.h>

#include <vector>

#include "raekit/domain/run.hpp"

using namespace raekit;
using acting::Command;
using acting::MethodInstance;
using acting::RefinementStack;
using acting::StackElement;
using acting::Task;

namespace {

StackElement element(Task task, std::string method, acting::Values params = {},
                     std::optional<Command> command = std::nullopt) {
  StackElement e;
  e.task = std::move(task);
  e.method.method = std::move(method);
  e.method.task = e.task;
  e.method.params = std::move(params);
  e.command = std::move(command);
  return e;
}

/// fulfil_order > build_kit > fill_slot > [top...]
RefinementStack kit_stack(acting::StackId id, std::vector<StackElement> top) {
  RefinementStack s;
  s.id = id;
  s.task = Task{"fulfil_order", {"order_0"}};
  s.elements = {element(s.task, "m_fulfil"), element(Task{"build_kit", {"order_0", 0}}, "m_on_agv", {2}),
                element(Task{"fill_slot", {"order_0", 0, 1}}, "m_fill")};
  for (auto& e : top) s.elements.push_back(std::move(e));
  return s;
}

}  // namespace

TEST(ArmActivity, AnArmCommandNamesItsArm) {
  domain::ArmActivityTracker t;
  const auto a = t.update({kit_stack(1, {element(Task{"transfer", {"order_0", 0, 1}}, "m_direct", {1}),
                                         element(Task{"get_part", {1, "gear_part"}}, "m_from_bin",
                                                 {"gear_part_3"},
                                                 Command{"move_above", {1, 0.1, 0.2, 1.0, 0.0}})})});
  EXPECT_EQ(a[0].task, "get_part(1, gear_part)");
  EXPECT_EQ(a[0].method, "m_from_bin(gear_part_3)");
  EXPECT_EQ(a[0].command.rfind("move_above(1", 0), 0u) << a[0].command;
  EXPECT_TRUE(a[1].task.empty()) << "arm2 runs nothing";
}

TEST(ArmActivity, ASenseOrWaitRunsForTheArmOfItsRefinement) {
  domain::ArmActivityTracker t;
  // The belt camera check inside get_part(2, ...): arm2's, though sense names no arm.
  auto a = t.update({kit_stack(1, {element(Task{"get_part", {2, "gear_part"}}, "m_from_belt",
                                           {"gear_part_9"},
                                           Command{"sense", {"logical_camera_belt"}})})});
  EXPECT_EQ(a[1].command, "sense(logical_camera_belt)");
  EXPECT_TRUE(a[0].task.empty());
  // m_direct(1) > a wait: arm1's.
  a = t.update({kit_stack(1, {element(Task{"transfer", {"order_0", 0, 1}}, "m_direct", {1},
                                      Command{"wait", {1.0}})})});
  EXPECT_EQ(a[0].command, "wait(1.0)");
  EXPECT_TRUE(a[1].task.empty());
}

TEST(ArmActivity, TheQcCheckAfterAPlaceIsTheArmThatPlaced) {
  // What a frame of ARIAC final_01 at 100 s showed as "idle" for both arms: arm1 placed a part
  // on tray 1 and waits over it while check_part senses the tray's QC sensor (its refinement
  // names no arm: check_part(o, s, k) > m_qc_sense > sense).
  domain::ArmActivityTracker t;
  (void)t.update({kit_stack(7, {element(Task{"transfer", {"order_0", 0, 1}}, "m_direct", {1}),
                                element(Task{"place_part", {1, "order_0", 0, 1}}, "m_place", {},
                                        Command{"suction", {1, 0}})})});
  const auto qc = kit_stack(7, {element(Task{"check_part", {"order_0", 0, 1}}, "m_qc_sense", {},
                                        Command{"sense", {"quality_control_sensor_1"}})});
  auto a = t.update({qc});
  EXPECT_EQ(a[0].task, "check_part(order_0, 0, 1)");
  EXPECT_EQ(a[0].command, "sense(quality_control_sensor_1)");
  EXPECT_TRUE(a[1].task.empty());
  // Still so on the next tick (the sense lasts until the next report).
  a = t.update({qc});
  EXPECT_EQ(a[0].command, "sense(quality_control_sensor_1)");
  // A stack that never commanded an arm: its sense is nobody's.
  domain::ArmActivityTracker fresh;
  a = fresh.update({qc});
  EXPECT_TRUE(a[0].task.empty());
  EXPECT_TRUE(a[1].task.empty());
}

TEST(ArmActivity, ADeliveryDrivesNoArmAndAnArmCommandWins) {
  domain::ArmActivityTracker t;
  (void)t.update({kit_stack(3, {element(Task{"place_part", {2, "order_0", 0, 1}}, "m_place", {},
                                        Command{"retreat", {2, 0.1}})})});
  auto deliver = kit_stack(3, {});
  deliver.elements.push_back(element(Task{"deliver_kit", {"order_0", 0}}, "m_deliver", {},
                                     Command{"deliver", {2}}));
  auto a = t.update({deliver});
  EXPECT_TRUE(a[0].task.empty());
  EXPECT_TRUE(a[1].task.empty()) << "the AGV drives, no arm does";
  EXPECT_EQ(a[1].waits_for, "deliver(2)") << "arm2 served this stack";
  EXPECT_TRUE(a[0].waits_for.empty()) << "arm1 never did";
  // Two stacks: the let_go event's suction(1, 0) and the kit's wait under m_throw_away(1): the
  // arm command is shown.
  RefinementStack let_go;
  let_go.id = 9;
  let_go.task = Task{"let_go", {1}};
  let_go.is_event = true;
  let_go.elements = {element(let_go.task, "m_let_go", {}, Command{"suction", {1, 0}})};
  auto kit = kit_stack(3, {element(Task{"discard", {1, "gear_part_2"}}, "m_throw_away", {1},
                                   Command{"wait", {0.1}})});
  a = t.update({kit, let_go});
  EXPECT_EQ(a[0].command, "suction(1, 0)");
}

TEST(ArmActivity, ArmsWaitForTheirStacksDeliveryAndAreIdleOnlyWithoutOne) {
  domain::ArmActivityTracker t;
  (void)t.update({kit_stack(4, {element(Task{"place_part", {1, "order_0", 0, 0}}, "m_place", {},
                                        Command{"suction", {1, 0}})})});
  (void)t.update({kit_stack(4, {element(Task{"place_part", {2, "order_0", 1, 0}}, "m_place", {},
                                        Command{"retreat", {2, 0.1}})})});
  auto deliver = kit_stack(4, {});
  deliver.elements.push_back(element(Task{"deliver_kit", {"order_0", 1}}, "m_deliver", {},
                                     Command{"deliver", {2}}));
  auto a = t.update({deliver});
  // Both arms served this stack, which now waits 18 s for the AGV: neither is "idle".
  EXPECT_TRUE(a[0].task.empty());
  EXPECT_EQ(a[0].waits_for, "deliver(2)");
  EXPECT_EQ(a[1].waits_for, "deliver(2)");
  // Its stack gone (the order done): idle.
  a = t.update({});
  EXPECT_TRUE(a[0].waits_for.empty());
  EXPECT_TRUE(a[1].waits_for.empty());
}
