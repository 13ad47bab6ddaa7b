// The belief world: parts at believed poses, unbelieved parts parked, faulty flags from the prior
// by seed, measured arm configurations; its construction time is printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "raekit/sim/belief_world.hpp"
#include "sim/cell_helpers.hpp"

using namespace raekit;
using namespace raekit::sim;

namespace {
struct Fixture {
  orders::Trial trial = simtest::final01_trial();
  Cell cell = build_cell(trial, 1);
  std::vector<PartState> truth;
  Fixture() {
    World w(cell.model, cell.parts, trial);
    truth = w.ground_truth().parts;
  }
  /// The first `count` true parts as believed, moved by 1 cm in x (so the pose is the belief's).
  [[nodiscard]] BeliefSnapshot snapshot(std::size_t count) const {
    BeliefSnapshot s;
    for (std::size_t i = 0; i < count && i < truth.size(); ++i) {
      BelievedPart b;
      b.type = truth[i].type;
      b.pose = truth[i].pose;
      b.pose.xyz.x() += 0.01;
      s.parts.push_back(b);
    }
    return s;
  }
};
}  // namespace

TEST(BeliefWorldSlow, PartsAtBelievedPosesOthersParkedFaultyFromThePrior) {
  Fixture f;
  ASSERT_EQ(f.truth.size(), 24u);
  BeliefSnapshot s = f.snapshot(10);
  s.parts[0].faulty_known = true;
  s.parts[0].faulty = true;
  s.parts[1].faulty_known = true;  // known good
  BeliefWorldOptions o;
  o.faulty_prior = 0.5;
  o.seed = 7;
  BeliefWorldInfo info;
  const auto t0 = std::chrono::steady_clock::now();
  auto w = make_belief_world(f.cell.model, f.cell.parts, f.trial, s, o, &info);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("belief world: World ctor %.3f s, setup %.3f s, total %.3f s\n", info.build_s,
              info.setup_s, total);
  EXPECT_EQ(info.parked, 14);
  for (std::size_t b = 0; b < s.parts.size(); ++b) {
    ASSERT_GE(info.matched[b], 0);
    const auto& e = f.cell.parts.parts[info.matched[b]];
    EXPECT_EQ(e.type, s.parts[b].type);
    EXPECT_LT((w->part_pose(e.name).xyz - s.parts[b].pose.xyz).norm(), 0.005) << e.name;
  }
  const auto gt = w->ground_truth();
  for (const auto& e : f.cell.parts.parts) {
    bool believed = false;
    for (int m : info.matched) believed |= m >= 0 && f.cell.parts.parts[m].name == e.name;
    if (!believed) {
      EXPECT_GT((w->part_pose(e.name).xyz - e.spawn_pose.xyz).norm(), 0.5) << e.name;
    }
  }
  EXPECT_TRUE(info.faulty[info.matched[0]]);
  EXPECT_FALSE(info.faulty[info.matched[1]]);
  int faulty = 0;
  for (bool b : info.faulty) faulty += b;
  EXPECT_GT(faulty, 3);
  EXPECT_LT(faulty, 21);
  // Same seed, same flags; another seed, other flags.
  BeliefWorldInfo again, other;
  (void)make_belief_world(f.cell.model, f.cell.parts, f.trial, s, o, &again);
  o.seed = 8;
  (void)make_belief_world(f.cell.model, f.cell.parts, f.trial, s, o, &other);
  EXPECT_EQ(info.faulty, again.faulty);
  EXPECT_NE(info.faulty, other.faulty);
  EXPECT_EQ(info.matched, other.matched);
}

TEST(BeliefWorldSlow, ArmsStartAtTheMeasuredConfiguration) {
  Fixture f;
  BeliefSnapshot s = f.snapshot(2);
  s.arms_known = {true, false};
  s.arms[0] = {0.3, 0.2, -1.4, 1.5, -1.6, -1.5708, 0.1};
  BeliefWorldOptions o;
  auto w = make_belief_world(f.cell.model, f.cell.parts, f.trial, s, o);
  const ArmState a = w->arm_state(0);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(a.q[j], s.arms[0][j]) << j;  // written, not tracked
  (void)w->run_for(0.5);  // and held there
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(w->arm_state(0).q[j], s.arms[0][j], 0.01) << j;
  EXPECT_NEAR(w->arm_state(1).q[2], -1.5708, 0.02);
}

TEST(BeliefWorld, OptionsAndRolloutTrial) {
  BeliefWorldOptions o;
  o.faulty_prior = 1.5;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.settle_s = -1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  orders::Trial t = simtest::final01_trial();
  ASSERT_FALSE(t.orders.empty());
  const orders::Trial r = rollout_trial(t);
  EXPECT_TRUE(r.orders.empty());
  EXPECT_LT(r.time_limit, 0);
  EXPECT_EQ(r.bins.size(), t.bins.size());
}

// A believed held part is put under the cup so that it is gripped (and stays gripped), whatever
// its height: an overlap with the cup would push it away (a drop in every rollout).
TEST(BeliefWorldSlow, HeldPartsAreGripped) {
  Fixture f;
  std::unique_ptr<World> w;
  for (const char* type : {"gear_part", "piston_rod_part", "gasket_part"}) {
    BeliefSnapshot s;
    BelievedPart b;
    b.type = type;
    b.pose.xyz = Eigen::Vector3d(0.0, 0.0, 0.0);  // stale (e.g. where it was picked): replaced
    b.pose.rpy = Eigen::Vector3d::Zero();
    b.held_by = 0;
    s.parts.push_back(b);
    BeliefWorldInfo info;
    if (!w) {
      w = make_belief_world(f.cell.model, f.cell.parts, f.trial, s, {}, &info);
    } else {
      reset_belief_world(*w, f.cell.parts, f.trial, s, {}, &info);
    }
    EXPECT_TRUE(info.gripping[0]) << type;
    EXPECT_FALSE(info.gripping[1]) << type;
    (void)w->run_for(1.0);
    EXPECT_TRUE(w->gripping(0)) << type;
  }
}
