// Kinematic periods (WorldOptions::kinematic, the rollouts' cheap fidelity): an arm transit
// marked kinematic follows its reference exactly and carries its held part rigidly while nothing
// else can move; a part near the arm, a grip that may change (a slip) and a World without the
// option are left to physics.
#include <gtest/gtest.h>

#include <memory>

#include "raekit/sim/belief_world.hpp"
#include "sim/cell_helpers.hpp"

using namespace raekit;
using namespace raekit::sim;

namespace {

/// A rollout cell with two gasket bodies: one held by arm1 (started at home), one resting in
/// bin 5, under arm1's base (no sensors, no sleep: only the kinematic periods are tested).
struct Kin {
  orders::Trial trial = rollout_trial(simtest::final01_trial());
  Cell cell = build_pool_cell({{"gasket_part", 2}});
  BeliefSnapshot snap;
  Eigen::Vector3d resting{layout::kBinX, layout::kBinY[4], layout::kBinFloorZ};

  Kin() {
    BelievedPart held;
    held.type = "gasket_part";
    held.held_by = 0;  // placed under the cup by the belief world
    snap.parts.push_back(held);
    BelievedPart bin;
    bin.type = "gasket_part";
    bin.pose.xyz = resting;
    snap.parts.push_back(bin);
  }
  std::unique_ptr<World> world(bool kinematic, double slip = 0.0) {
    BeliefWorldOptions o;
    o.world.kinematic = kinematic;
    orders::Trial t = trial;
    t.raekit.grip_slip_prob = slip;
    return make_belief_world(cell.model, cell.parts, t, snap, o);
  }
  /// The held body (the first gasket in the pool: believed parts take bodies in belief order).
  [[nodiscard]] std::string held_name() const { return cell.parts.parts[0].name; }
  [[nodiscard]] std::string resting_name() const { return cell.parts.parts[1].name; }
};

/// The held part's pose in the cup (TCP) frame.
Eigen::Isometry3d in_cup(const World& w, const std::string& part) {
  return w.tcp_pose(0).isometry().inverse() * w.part_pose(part).isometry();
}

/// A quintic transit of arm1 from its configuration to `to` in T s, marked kinematic as the
/// platform marks a planned transit, to its end (the reference at T, at rest), then held at `to`
/// (the mark cleared) for `hold` s.
void transit(World& w, const ArmVector& to, double T, double hold = 0.0) {
  const ArmVector from = w.arm_state(0).q;
  const double t0 = w.time();
  ArmVector q, qd, qdd;
  w.set_arm_kinematic(0, true);
  while (w.time() - t0 < T + 0.005) {
    simtest::quintic(from, to, T, w.time() - t0, q, qd, qdd);
    w.set_arm_reference(0, q, qd, qdd);
    (void)w.step();
  }
  w.set_arm_kinematic(0, false);
  w.set_arm_reference(0, to, {}, {});
  (void)w.run_for(hold);
}

/// Away from home along the rail and round the shoulder, high over the bins.
ArmVector goal() {
  ArmVector g = WorldOptions{}.home;
  g[0] = -0.6;
  g[1] = 0.9;
  g[2] += 0.3;
  return g;
}

}  // namespace

TEST(KinematicWorld, ATransitEndsAtItsGoalWithTheHeldPartUnderTheCup) {
  Kin k;
  auto w = k.world(true);
  ASSERT_TRUE(w->gripping(0));
  const Eigen::Isometry3d before = in_cup(*w, k.held_name());
  const Pose rest = w->part_pose(k.resting_name());
  const long periods0 = w->periods();
  transit(*w, goal(), 2.0);
  const long periods = w->periods() - periods0;
  EXPECT_GE(w->kinematic_periods(), periods * 9 / 10)
      << "nothing can move or be touched: all but the first periods are kinematic";
  const ArmState s = w->arm_state(0);
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(s.q[j], goal()[j], 1e-9) << "joint " << j;
  EXPECT_TRUE(w->gripping(0));
  const Eigen::Isometry3d after = in_cup(*w, k.held_name());
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-6) << "carried rigidly";
  EXPECT_LT(Eigen::AngleAxisd(after.rotation() * before.rotation().transpose()).angle(), 1e-6);
  // The bin part was never touched, integrated or moved.
  EXPECT_EQ(w->part_pose(k.resting_name()).xyz, rest.xyz);

  // Physics takes over where the transit left the part: it stays gripped, under the cup.
  (void)w->run_for(0.5);
  EXPECT_TRUE(w->gripping(0));
  EXPECT_LT((in_cup(*w, k.held_name()).translation() - before.translation()).norm(), 0.003);
}

TEST(KinematicWorld, EndsWhereFullPhysicsEndsAndTheCellNeverUsesIt) {
  Kin k;
  auto kin = k.world(true);
  auto full = k.world(false);
  transit(*kin, goal(), 2.0, 0.3);
  transit(*full, goal(), 2.0, 0.3);
  EXPECT_EQ(full->kinematic_periods(), 0) << "the mark is ignored without the option";
  EXPECT_GT(kin->kinematic_periods(), 0);
  EXPECT_EQ(kin->time(), full->time());
  EXPECT_TRUE(full->gripping(0));
  EXPECT_TRUE(kin->gripping(0));
  EXPECT_LT((kin->part_pose(k.held_name()).xyz - full->part_pose(k.held_name()).xyz).norm(), 0.01);
  EXPECT_LT((kin->tcp_pose(0).xyz - full->tcp_pose(0).xyz).norm(), 0.005);
}

TEST(KinematicWorld, AnArmNearARestingPartIsPhysics) {
  Kin k;
  auto w = k.world(true);
  // From 0.4 m above the bin part down to 2 cm between the held part and it: the last stretch
  // is within the quiet margin of their geoms' bounding spheres (a gasket's: 0.1 m).
  ArmVector above = WorldOptions{}.home;
  ASSERT_LT(simtest::solve_ik(w->model(), 0,
                              k.resting + Eigen::Vector3d(0, 0, 2 * layout::kGasketHeight + 0.4),
                              Eigen::Vector3d(0, 0, -1), above),
            1e-4);
  transit(*w, above, 2.0);
  const long kin_before = w->kinematic_periods(), all_before = w->periods();
  ArmVector close = above;
  ASSERT_LT(simtest::solve_ik(w->model(), 0,
                              k.resting + Eigen::Vector3d(0, 0, 2 * layout::kGasketHeight + 0.02),
                              Eigen::Vector3d(0, 0, -1), close),
            1e-4);
  transit(*w, close, 1.0);
  const long kin = w->kinematic_periods() - kin_before, all = w->periods() - all_before;
  EXPECT_LT(kin, all) << "the held part nears the resting one: physics";
  EXPECT_GT(kin, 0) << "until it is near";
}

TEST(KinematicWorld, ASlipDueInATransitIsPhysicsAndThePartFalls) {
  Kin k;
  auto w = k.world(true, 1.0);  // every grip slips, 3-40 cm of cup travel after it engages
  ASSERT_TRUE(w->gripping(0));
  transit(*w, goal(), 3.0, 1.0);
  EXPECT_FALSE(w->gripping(0));
  EXPECT_LT(w->part_pose(k.held_name()).xyz.z(), w->tcp_pose(0).xyz.z() - 0.2) << "it fell";
}

// A slip comes by distance, not time: a cup that holds its part still keeps it however long
// (before, every slip came 0.5-2.5 s after the grip), and lets go once it has carried it, within
// 40 cm of travel.
TEST(KinematicWorld, ASlipComesWithTheCupsTravelNotWithTime) {
  Kin k;
  auto w = k.world(false, 1.0);  // every grip slips
  ASSERT_TRUE(w->gripping(0));
  (void)w->run_for(5.0);
  EXPECT_TRUE(w->gripping(0)) << "held still for 5 s";
  const Eigen::Vector3d from = w->tcp_pose(0).xyz;
  transit(*w, goal(), 3.0, 1.0);
  EXPECT_FALSE(w->gripping(0));
  EXPECT_GT((w->tcp_pose(0).xyz - from).norm(), 0.4) << "the transit is longer than the slip";
}
