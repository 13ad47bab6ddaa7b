#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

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
  const std::vector<std::pair<Command, std::string>> bad = {
      {{"fly", {1}}, "unknown command"},
      {{"move_above", {1, 0.0, 0.5}}, "takes 5"},
      {{"move_above", {3, 0.0, 0.5, 1.0, 0.0}}, "arm must be"},
      {{"move_above", {1, "x", 0.5, 1.0, 0.0}}, "x must be a number"},
      {{"move_above", {1, 0.0, 0.5, std::nan(""), 0.0}}, "not finite"},
      {{"suction", {1, 2}}, "on must be 0 or 1"},
      {{"approach", {2, -0.1}}, "dz must be > 0"},
      {{"rail", {1, 5.0}}, "outside"},
      {{"deliver", {0}}, "agv must be"},
      {{"sense", {"camera_of_nowhere"}}, "unknown camera"},
      {{"sense", {3}}, "must be a name"},
      {{"wait", {-1.0}}, "seconds must be >= 0"},
  };
  for (const auto& [cmd, why] : bad) {
    const auto id = p.start(cmd);
    const auto s = p.status(id);
    EXPECT_EQ(s.state, CommandState::failed) << cmd.to_string();
    EXPECT_TRUE(contains(s.reason, why)) << cmd.to_string() << " -> " << s.reason;
    EXPECT_DOUBLE_EQ(s.cost, kFailurePenalty);
  }
  EXPECT_EQ(p.status(9999).state, CommandState::failed);
  EXPECT_EQ(p.running(), 0);
  EXPECT_FALSE(p.arm_busy(0));
  EXPECT_FALSE(p.arm_busy(1));
}

TEST(CellPlatform, UnreachableTargetFailsWithReason) {
  Cell c;
  const double t0 = c.world->time();
  // arm1 cannot reach agv2's tray at the far end of the other rail.
  const auto id = c.platform->start({"move_above", {1, L::kAgvX, L::kAgvY[1], 0.9, 0.0}});
  const auto s = c.platform->status(id);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "unreachable")) << s.reason;
  EXPECT_EQ(c.world->time(), t0);  // planning takes no simulated time
  EXPECT_FALSE(c.platform->arm_busy(0));
}

TEST(CellPlatform, WaitSuctionAndSenseFinishInSimulatedTime) {
  Cell c;
  const double t0 = c.world->time();
  auto s = c.run({"wait", {0.5}});
  EXPECT_EQ(s.state, CommandState::done);
  EXPECT_NEAR(c.world->time() - t0, 0.5, 0.011);
  EXPECT_NEAR(s.cost, 0.5, 0.011);
  s = c.run({"suction", {1, 1}});  // nothing under the cup at home
  EXPECT_EQ(s.state, CommandState::done);
  ASSERT_EQ(s.result.size(), 2u);
  EXPECT_EQ(s.result[0], acting::Value(0));
  EXPECT_EQ(s.result[1], acting::Value("empty"));
  s = c.run({"suction", {1, 0}});
  EXPECT_EQ(s.state, CommandState::done);
  s = c.run({"sense", {"logical_camera_bin4"}});
  EXPECT_EQ(s.state, CommandState::done) << s.reason;
  ASSERT_EQ(s.result.size(), 1u);
  EXPECT_EQ(s.result[0], acting::Value(1));  // the gasket in bin 4
}

TEST(CellPlatform, DeliverOfAnAgvAlreadyAwayFails) {
  Cell c;
  const auto first = c.platform->start({"deliver", {1}});
  EXPECT_EQ(c.platform->status(first).state, CommandState::running);
  for (int i = 0; i < 20; ++i) (void)c.loop->step();
  const auto second = c.platform->start({"deliver", {1}});
  const auto s = c.platform->status(second);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "not at its station")) << s.reason;
  EXPECT_EQ(c.platform->status(first).state, CommandState::running);
}

TEST(CellPlatform, SecondMotionOnABusyArmFailsAndCancelHolds) {
  Cell c;
  const auto a = c.platform->start({"rail", {1, 0.5}});
  ASSERT_EQ(c.platform->status(a).state, CommandState::running) << c.platform->status(a).reason;
  const auto b = c.platform->start({"rail", {1, 0.2}});
  EXPECT_EQ(c.platform->status(b).state, CommandState::failed);
  EXPECT_TRUE(contains(c.platform->status(b).reason, "busy"));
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
  const auto a = c.platform->start({"rail", {1, -1.1}});
  ASSERT_EQ(c.platform->status(a).state, CommandState::running) << c.platform->status(a).reason;
  const auto b = c.platform->start({"rail", {2, 1.1}});
  const auto s = c.platform->status(b);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "arm conflict")) << s.reason;
  std::printf("%s\n", s.reason.c_str());
}

TEST(CellPlatform, MotionPastItsTimeoutFails) {
  PlatformOptions po;
  po.timeout_factor = 0.2;  // timeout = 0.2 x duration: the motion cannot finish in time
  po.timeout_extra = 0.0;
  Cell c(po);
  const auto id = c.platform->start({"rail", {1, 0.6}});
  ASSERT_EQ(c.platform->status(id).state, CommandState::running) << c.platform->status(id).reason;
  const double t0 = c.world->time();
  const auto s = c.loop->wait_for(id, 10);
  EXPECT_EQ(s.state, CommandState::failed);
  EXPECT_TRUE(contains(s.reason, "timeout")) << s.reason;
  EXPECT_LT(c.world->time() - t0, 1.0);
  EXPECT_LT(c.world->arm_state(0).q[0], 0.5) << "stopped on the way";
  EXPECT_GT(s.cost, kFailurePenalty);
}
