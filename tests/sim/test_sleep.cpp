// Sleeping parts (WorldOptions::sleep): parts at rest stop colliding and are held in place until
// something nears them. Compared against full physics.
#include <gtest/gtest.h>

#include <cstring>

#include "cell_helpers.hpp"
#include "raekit/sim/world.hpp"

using namespace raekit;
using namespace raekit::sim;

namespace {

struct Fixture : simtest::Final01Cell {
  WorldOptions opts(bool sleep) const {
    WorldOptions o = quiet();
    o.sleep = sleep;
    return o;
  }
};

std::vector<mjtNum> qpos(const World& w) {
  return {w.data()->qpos, w.data()->qpos + w.model()->nq};
}

double max_part_offset(const World& a, const World& b) {
  double worst = 0;
  for (const auto& p : a.registry().parts)
    worst = std::max(worst, (a.part_pose(p.name).xyz - b.part_pose(p.name).xyz).norm());
  return worst;
}

}  // namespace

TEST(Sleep, WithNothingAsleepTheContactFilterIsMuJoCosOwn) {
  // The filter replaces MuJoCo's contype/conaffinity test for every World of the process once a
  // sleeping World exists: a World without sleep must then step bit for bit as before.
  Fixture f;
  World before(f.cell.model, f.cell.parts, f.trial, f.opts(false));
  (void)before.run_for(1.0);
  { World installs(f.cell.model, f.cell.parts, f.trial, f.opts(true)); }
  World after(f.cell.model, f.cell.parts, f.trial, f.opts(false));
  (void)after.run_for(1.0);
  const auto a = qpos(before), b = qpos(after);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(mjtNum)), 0);
}

TEST(Sleep, RestingBinPartsFallAsleepWhereFullPhysicsLeavesThem) {
  Fixture f;
  World full(f.cell.model, f.cell.parts, f.trial, f.opts(false));
  World sleepy(f.cell.model, f.cell.parts, f.trial, f.opts(true));
  EXPECT_EQ(sleepy.asleep_count(), 0);
  (void)full.run_for(3.0);
  (void)sleepy.run_for(3.0);
  EXPECT_EQ(full.asleep_count(), 0);
  // Every bin part settles within 0.5 s and nothing moves near them: all 24 sleep.
  EXPECT_EQ(sleepy.asleep_count(), 24);
  EXPECT_LT(max_part_offset(full, sleepy), 1e-3);
  // Asleep they do not move at all.
  const Pose p = sleepy.part_pose("gear_part_0");
  (void)sleepy.run_for(1.0);
  EXPECT_EQ(sleepy.part_pose("gear_part_0").xyz, p.xyz);
}

TEST(Sleep, APartDroppedOnASleeperWakesItAndLandsOnIt) {
  // A gear dropped from 15 cm onto a sleeping gear: the sleeper wakes (the falling gear is a
  // mover) and the dropped one comes to rest on top of it, as in full physics.
  Fixture f;
  auto drop = [&](bool sleep, bool* woke) {
    auto w = std::make_unique<World>(f.cell.model, f.cell.parts, f.trial, f.opts(sleep));
    (void)w->run_for(2.0);
    Pose above = w->part_pose("gear_part_0");
    above.xyz.z() += 0.15;
    w->debug_place_part("gear_part_1", above);
    for (int i = 0; i < 200; ++i) {
      (void)w->step();
      if (woke && !w->asleep("gear_part_0")) *woke = true;
    }
    return w;
  };
  bool woke = false;
  const auto full = drop(false, nullptr);
  const auto sleepy = drop(true, &woke);
  EXPECT_TRUE(woke);
  const double z0 = sleepy->part_pose("gear_part_0").xyz.z();
  EXPECT_GT(sleepy->part_pose("gear_part_1").xyz.z(), z0 + 0.005);  // on it, not through it
  EXPECT_NEAR(sleepy->part_pose("gear_part_1").xyz.z(), full->part_pose("gear_part_1").xyz.z(),
              0.01);
}

TEST(Sleep, AnArmReachingIntoABinWakesThePartsNearIt) {
  Fixture f;
  World w(f.cell.model, f.cell.parts, f.trial, f.opts(true));
  (void)w.run_for(2.0);
  ASSERT_EQ(w.asleep_count(), 24);
  // arm2 (the -y arm) over bin 2's gears: IK to 2 cm above the first gear, cup down.
  const Eigen::Vector3d target = w.part_pose("gear_part_0").xyz + Eigen::Vector3d(0, 0, 0.08);
  ArmVector q = w.arm_state(1).q;
  const double err = simtest::solve_ik(w.model(), 1, target, {0, 0, -1}, q);
  ASSERT_LT(err, 0.01);
  simtest::move_arm(w, 1, w.arm_state(1).q, q, 2.0, 0.5);
  EXPECT_FALSE(w.asleep("gear_part_0"));
  EXPECT_LT(w.asleep_count(), 24);
}

// A part resting on a kit tray stays awake (the scorer reads its pose; docs/physics.md), and the
// departing AGV carries it as in full physics.
TEST(Sleep, APartOnAKitTrayStaysAwakeAndLeavesWithTheTray) {
  Fixture f;
  auto run = [&](bool sleep) {
    auto w = std::make_unique<World>(f.cell.model, f.cell.parts, f.trial, f.opts(sleep));
    Pose on_tray;
    on_tray.xyz = w->tray_pose(1).xyz + Eigen::Vector3d(0.1, 0.1, 0.02);
    w->debug_place_part("gear_part_0", on_tray);
    (void)w->run_for(2.0);
    EXPECT_FALSE(w->asleep("gear_part_0"));
    if (sleep) EXPECT_GT(w->asleep_count(), 0);  // the bin parts do sleep
    EXPECT_TRUE(w->deliver(1));
    (void)w->run_for(3.0);
    return w;
  };
  const auto full = run(false);
  const auto sleepy = run(true);
  const Eigen::Vector3d a = full->part_pose("gear_part_0").xyz;
  const Eigen::Vector3d b = sleepy->part_pose("gear_part_0").xyz;
  EXPECT_GT(a.y() - (layout::kAgvY[0] + 0.1), 0.5);  // it went with the tray
  EXPECT_LT((a - b).norm(), 0.01);
}
