#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstdio>
#include <cstring>

#include <fmt/format.h>

#include "exec_helpers.hpp"

using namespace raekit;
using namespace raekit::exec;
using acting::Command;
using acting::CommandState;
using exectest::Cell;
namespace L = sim::layout;

namespace {

bool contains(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

}  // namespace

TEST(CellPlatform, BadArgumentsAreFailedStatusesNotCrashes) {
  Cell c;
  auto& p = *c.platform;
  // The whole reason, word for word: callers and traces match on it.
  const std::vector<std::pair<Command, std::string>> bad = {
      {{"fly", {1}}, "unknown command 'fly'"},
      {{"move_above", {1, 0.0, 0.5}}, "move_above takes 5 argument(s), got 3"},
      {{"move_above", {3, 0.0, 0.5, 1.0, 0.0}}, "move_above: arm must be an integer 1..2, got '3'"},
      {{"move_above", {1, "x", 0.5, 1.0, 0.0}}, "move_above: x must be a number, got 'x'"},
      {{"move_above", {1, 0.0, 0.5, std::nan(""), 0.0}}, "move_above: z is not finite"},
      {{"suction", {1, 2}}, "suction: on must be 0 or 1, got '2'"},
      {{"approach", {2, -0.1}}, "approach: dz must be > 0"},
      {{"retreat", {2, 0}}, "retreat: dz must be > 0"},
      {{"advance", {1, 0.0}}, "advance: d must be > 0"},
      {{"withdraw", {2, -0.2}}, "withdraw: d must be > 0"},
      {{"move_tool", {1, 0.0, 0.5, 1.0}}, "move_tool takes 7 argument(s), got 4"},
      {{"move_tool", {1, 0.0, 0.5, 1.0, std::nan(""), 0.0, 0.0}}, "move_tool: roll is not finite"},
      {{"rail", {1, 5.0}}, fmt::format("rail: y = {} outside +-{}", 5.0, L::kRailTravel)},
      {{"deliver", {0}}, "deliver: agv must be an integer 1..2, got '0'"},
      {{"sense", {"camera_of_nowhere"}}, "sense: unknown camera 'camera_of_nowhere'"},
      {{"sense", {3}}, "sense: camera must be a name"},
      {{"wait", {-1.0}}, "wait: seconds must be >= 0"},
  };
  for (const auto& [cmd, why] : bad) {
    const auto id = p.start(cmd);
    const auto s = p.status(id);
    EXPECT_EQ(s.state, CommandState::failed) << cmd.to_string();
    EXPECT_EQ(s.reason, "bad arguments: " + why) << cmd.to_string();
    EXPECT_DOUBLE_EQ(s.cost, kFailurePenalty);
  }
  EXPECT_EQ(p.status(9999).state, CommandState::failed);
  EXPECT_EQ(p.running(), 0);
  EXPECT_FALSE(p.arm_busy(0));
  EXPECT_FALSE(p.arm_busy(1));
}

// The hand-over's motions: the cup turned sideways (move_tool), then straight along its axis
// (advance: nothing there, "free") and back (withdraw), the cup's orientation kept.
TEST(CellPlatform, MoveToolAdvanceAndWithdrawFollowTheCupsAxis) {
  Cell c;
  const Eigen::Vector3d at(L::kBinX, 0.6, 1.25);
  auto run = [&](const Command& cmd) {
    const auto s = c.run(cmd);
    EXPECT_EQ(s.state, CommandState::done) << cmd.to_string() << ": " << s.reason;
    return s;
  };
  auto tcp = [&] {
    return c.platform->collision_model().kinematics(0).tcp_pose(measured_config(*c.world, 0));
  };
  run(cmd::move_tool(1, at, {std::numbers::pi / 2, 0, 0}));  // the cup's axis along -y
  EXPECT_LT((tcp().translation() - at).norm(), 0.005);
  EXPECT_GT(tcp().linear().col(2).dot(Eigen::Vector3d(0, -1, 0)), 0.999);
  const auto adv = run(cmd::advance(1, 0.05));
  EXPECT_EQ(adv.result.at(1), acting::Value("free"));
  EXPECT_LT((tcp().translation() - (at - Eigen::Vector3d(0, 0.05, 0))).norm(), 0.005);
  run(cmd::withdraw(1, 0.05));
  EXPECT_LT((tcp().translation() - at).norm(), 0.005);
  EXPECT_GT(tcp().linear().col(2).dot(Eigen::Vector3d(0, -1, 0)), 0.999);
}

TEST(CellPlatform, UnreachableTargetFailsWithReason) {
  Cell c;
  const double t0 = c.world->time();
  // arm1 cannot reach agv2's tray at the far end of the other rail.
  const auto id = c.platform->start(cmd::move_above(1, {L::kAgvX, L::kAgvY[1], 0.9}, 0.0));
  const auto s = c.platform->status(id);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "unreachable")) << s.reason;
  EXPECT_EQ(c.world->time(), t0);  // planning takes no simulated time
  EXPECT_FALSE(c.platform->arm_busy(0));
}

TEST(CellPlatform, WaitSuctionAndSenseFinishInSimulatedTime) {
  Cell c;
  const double t0 = c.world->time();
  auto s = c.run(cmd::wait(0.5));
  EXPECT_EQ(s.state, CommandState::done);
  EXPECT_NEAR(c.world->time() - t0, 0.5, 0.011);
  EXPECT_NEAR(s.cost, 0.5, 0.011);
  s = c.run(cmd::suction(1, true));  // nothing under the cup at home
  EXPECT_EQ(s.state, CommandState::done);
  ASSERT_EQ(s.result.size(), 2u);
  EXPECT_EQ(s.result[0], acting::Value(0));
  EXPECT_EQ(s.result[1], acting::Value("empty"));
  s = c.run(cmd::suction(1, false));
  EXPECT_EQ(s.state, CommandState::done);
  s = c.run(cmd::sense("logical_camera_bin4"));
  EXPECT_EQ(s.state, CommandState::done) << s.reason;
  ASSERT_EQ(s.result.size(), 1u);
  EXPECT_EQ(s.result[0], acting::Value(1));  // the gasket in bin 4
}

TEST(CellPlatform, DeliverOfAnAgvAlreadyAwayFails) {
  Cell c;
  const auto first = c.platform->start(cmd::deliver(1));
  EXPECT_EQ(c.platform->status(first).state, CommandState::running);
  for (int i = 0; i < 20; ++i) (void)c.loop->step();
  const auto second = c.platform->start(cmd::deliver(1));
  const auto s = c.platform->status(second);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "not at its station")) << s.reason;
  EXPECT_EQ(c.platform->status(first).state, CommandState::running);
}

TEST(CellPlatform, SecondMotionOnABusyArmFailsAndCancelHolds) {
  Cell c;
  const auto a = c.platform->start(cmd::rail(1, 0.5));
  ASSERT_EQ(c.platform->status(a).state, CommandState::running) << c.platform->status(a).reason;
  const auto b = c.platform->start(cmd::rail(1, 0.2));
  EXPECT_EQ(c.platform->status(b).state, CommandState::failed);
  EXPECT_EQ(c.platform->status(b).reason,
            fmt::format("bad arguments: rail: arm 1 is busy with command {}", a));
  // Suction is not a motion: it may run while its arm moves.
  const auto on = c.platform->start(cmd::suction(1, true));
  EXPECT_EQ(c.platform->status(on).state, CommandState::running);
  for (int i = 0; i < 30; ++i) (void)c.loop->step();
  c.platform->cancel(a);
  EXPECT_EQ(c.platform->status(a).state, CommandState::failed);
  EXPECT_FALSE(c.platform->arm_busy(0));
  const double y = c.world->arm_state(0).q[0];
  for (int i = 0; i < 100; ++i) (void)c.loop->step();
  EXPECT_NEAR(c.world->arm_state(0).q[0], y, 0.02);  // it stopped (held)
}

TEST(CellPlatform, ConflictingRailMotionsAreRefused) {
  Cell c;
  // arm1 drives to the -y end of its rail (base at y = -0.26): arm2 may not drive to its +y end.
  const auto a = c.platform->start(cmd::rail(1, -1.1));
  ASSERT_EQ(c.platform->status(a).state, CommandState::running) << c.platform->status(a).reason;
  const auto b = c.platform->start(cmd::rail(2, 1.1));
  const auto s = c.platform->status(b);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "arm conflict")) << s.reason;
  std::printf("%s\n", s.reason.c_str());
}

TEST(CellPlatform, ArmsCloserThanTheMarginMayMoveApartButNotCloser) {
  // A margin wider than the arms' clearance at home (about 1 m): every start is too close, as
  // after a part gripped next to the other arm. Moving apart is the way out and is let through;
  // coming closer is refused. (Before, both were refused: two arms stuck side by side each
  // refused every retreat because of the other, until the kit gave up.)
  PlatformOptions po;
  po.arm_margin = 2.0;
  Cell c(po);
  const auto away1 = c.platform->start(cmd::rail(1, 0.5));  // arm1's base to +y, away
  EXPECT_EQ(c.platform->status(away1).state, CommandState::running)
      << c.platform->status(away1).reason;
  const auto closer2 = c.platform->start(cmd::rail(2, 0.5));  // arm2's base to +y, closer
  EXPECT_EQ(c.platform->status(closer2).state, CommandState::failed);
  EXPECT_TRUE(contains(c.platform->status(closer2).reason, "arm conflict"))
      << c.platform->status(closer2).reason;
  const auto away2 = c.platform->start(cmd::rail(2, -0.5));
  EXPECT_EQ(c.platform->status(away2).state, CommandState::running)
      << c.platform->status(away2).reason;
}

TEST(CellPlatform, MotionPastItsTimeoutFails) {
  PlatformOptions po;
  po.timeout_factor = 0.2;  // timeout = 0.2 x duration: the motion cannot finish in time
  po.timeout_extra = 0.0;
  Cell c(po);
  const auto id = c.platform->start(cmd::rail(1, 0.6));
  ASSERT_EQ(c.platform->status(id).state, CommandState::running) << c.platform->status(id).reason;
  const double t0 = c.world->time();
  const auto s = c.loop->wait_for(id, 10);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "timeout")) << s.reason;
  EXPECT_LT(c.world->time() - t0, 1.0);
  EXPECT_LT(c.world->arm_state(0).q[0], 0.5) << "stopped on the way";
  EXPECT_GT(s.cost, kFailurePenalty);
}

TEST(CommandTable, EachCommandHasASpecAndABuilder) {
  const std::vector<Command> built = {
      cmd::move_above(1, {0.1, 0.2, 0.3}, 0.4), cmd::move_home(2), cmd::rail(1, 0.5),
      cmd::approach(1, 0.1), cmd::descend_to(2, 0.9), cmd::retreat(1, 0.1),
      cmd::suction(2, true), cmd::deliver(1), cmd::sense("logical_camera_bin4"), cmd::wait(0.5),
      cmd::move_tool(1, {0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}), cmd::advance(2, 0.1),
      cmd::withdraw(1, 0.1)};
  // Every builder names a row of the table with its arity (a new row needs no edit here).
  for (const auto& c : built) {
    const CommandSpec* spec = find_command(c.name);
    ASSERT_NE(spec, nullptr) << c.name;
    EXPECT_EQ(c.args.size(), spec->args.size()) << c.name;
  }
  EXPECT_EQ(command_specs().size(), 13u);
  EXPECT_EQ(find_command("fly"), nullptr);
  // The builders give the values the methods used to spell out (an int arm, double positions).
  EXPECT_EQ(cmd::move_above(2, {0.1, 0.2, 0.3}, 0.4),
            (Command{"move_above", {2, 0.1, 0.2, 0.3, 0.4}}));
  EXPECT_EQ(cmd::suction(1, false), (Command{"suction", {1, 0}}));
  EXPECT_EQ(cmd::sense("quality_control_sensor_1"),
            (Command{"sense", {"quality_control_sensor_1"}}));
}

TEST(CommandTable, TheArmOfACommand) {
  EXPECT_EQ(command_arm(cmd::rail(2, 0.1)), 2);
  EXPECT_EQ(command_arm(cmd::suction(1, true)), 1);  // names an arm, though not a motion
  EXPECT_EQ(command_arm(cmd::deliver(2)), 0);
  EXPECT_EQ(command_arm(cmd::wait(1.0)), 0);
  EXPECT_EQ(command_arm({"fly", {1}}), 0);
  EXPECT_EQ(command_arm({"rail", {3, 0.1}}), 0);
  EXPECT_EQ(command_arm({"rail", {}}), 0);
  EXPECT_EQ(find_command("move_above")->arm_arg(), 0);
  EXPECT_EQ(find_command("sense")->arm_arg(), -1);
  EXPECT_TRUE(find_command("retreat")->motion);
  EXPECT_FALSE(find_command("suction")->motion);
}
