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
struct Fixture : simtest::Final01Cell {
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
  // Only the registry's types and order are read: where its bodies truly are is not (until issue
  // 17 the nearest true spawn pose chose the body), nor its schedule or faulty flags.
  PartRegistry moved = f.cell.parts;
  for (auto& e : moved.parts) {
    e.spawn_pose.xyz += Eigen::Vector3d(0.3, -0.2, 0.0);
    e.spawn_time += 7.0;
    e.faulty = !e.faulty;
  }
  o.seed = 7;
  BeliefWorldInfo m;
  auto wm = make_belief_world(f.cell.model, moved, f.trial, s, o, &m);
  EXPECT_EQ(m.matched, info.matched);
  EXPECT_EQ(m.faulty, info.faulty);
  for (const auto& e : f.cell.parts.parts)
    EXPECT_EQ(wm->part_pose(e.name).xyz, w->part_pose(e.name).xyz) << e.name;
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
  EXPECT_TRUE(r.bins.empty()) << "the file's parts are ground truth";
  EXPECT_FALSE(t.bins.empty());
  EXPECT_EQ(r.raekit.belt_speed, t.raekit.belt_speed);
}

// The rollout cell's pool comes from the snapshot alone: per type, believed parts plus expected
// arrivals (when sampled), rounded up to a power of two; a type the snapshot does not hold has
// no body. The cell built from it has those bodies and nothing of a trial.
TEST(BeliefWorld, PoolCapacityComesFromTheSnapshotOnly) {
  BeliefSnapshot s;
  for (int i = 0; i < 5; ++i) s.parts.push_back({.type = "gear_part"});
  s.parts.push_back({.type = "pulley_part"});
  s.arrivals.push_back({.type = "pulley_part"});
  s.arrivals.push_back({.type = "disk_part"});
  EXPECT_EQ(pool_capacity(s), (PoolCapacity{{"disk_part", 1}, {"gear_part", 8}, {"pulley_part", 2}}));
  EXPECT_EQ(pool_capacity(s, false), (PoolCapacity{{"gear_part", 8}, {"pulley_part", 1}}));
  EXPECT_TRUE(pool_capacity(BeliefSnapshot{}).empty());

  const Cell c = build_pool_cell({{"gear_part", 2}, {"pulley_part", 1}});
  ASSERT_EQ(c.parts.parts.size(), 3u);
  EXPECT_EQ(c.parts.parts[0].name, "gear_part_pool_0");
  EXPECT_EQ(c.parts.parts[1].name, "gear_part_pool_1");
  EXPECT_EQ(c.parts.parts[2].name, "pulley_part_pool_0");
  for (const PartEntry& e : c.parts.parts) {
    EXPECT_FALSE(e.faulty) << e.name;
    EXPECT_FALSE(e.from_belt) << e.name;
    EXPECT_LT((e.spawn_pose.xyz - e.park_pose.xyz).norm(), 1e-12) << e.name << " starts staged";
  }
  EXPECT_THROW((void)build_pool_cell({{"no_such_part", 1}}), std::invalid_argument);
  EXPECT_THROW((void)build_pool_cell({{"gear_part", -1}}), std::invalid_argument);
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

namespace {
/// Gear parts resting on the belt (ground truth).
int gears_on_belt(const World& w) {
  int n = 0;
  for (const PartState& p : w.ground_truth().parts)
    if (p.type == "gear_part" && std::abs(p.pose.xyz.x() - layout::kBeltX) < 0.35 &&
        std::abs(p.pose.xyz.z() - layout::kBeltTopZ) < 0.05)
      ++n;
  return n;
}
}  // namespace

// An arrival the belief expects comes onto the belt's start at a time drawn by the seed from its
// prior, on a free body of its type; nothing is on the belt before that.
TEST(BeliefWorldSlow, ExpectedArrivalsSpawnOnTheBeltAtSampledTimes) {
  Fixture f;
  BeliefSnapshot s = f.snapshot(10);
  ExpectedBeltPart a;
  a.type = "gear_part";
  a.mean_s = 1.0;
  a.sd_s = 0.5;
  a.pose.xyz = Eigen::Vector3d(0.05, 0.0, 0.0);
  s.arrivals.push_back(a);
  a.mean_s = -3.0;  // overdue: it comes at once (drawn given that it is not in the past)
  s.arrivals.push_back(a);
  BeliefWorldOptions o;
  o.seed = 3;
  BeliefWorldInfo info;
  auto w = make_belief_world(f.cell.model, f.cell.parts, f.trial, s, o, &info);
  ASSERT_EQ(info.arrivals.size(), 2u);
  const double t1 = info.arrivals[0];
  EXPECT_GE(t1, 0.0);
  EXPECT_LT(t1, 3.5);
  EXPECT_GE(info.arrivals[1], 0.0);
  EXPECT_LT(info.arrivals[1], 1.5);
  EXPECT_EQ(info.parked, 12) << "24 parts: 10 believed, 2 arriving";
  // Another seed, another time; the same seed, the same.
  BeliefWorldInfo other, same;
  o.seed = 4;
  reset_belief_world(*w, f.cell.parts, f.trial, s, o, &other);
  EXPECT_NE(other.arrivals[0], t1);
  o.seed = 3;
  reset_belief_world(*w, f.cell.parts, f.trial, s, o, &same);
  EXPECT_EQ(same.arrivals, info.arrivals);
  const double first = std::min(info.arrivals[0], info.arrivals[1]);
  const double last = std::max(info.arrivals[0], info.arrivals[1]);
  if (first > 0.1) {
    (void)w->run_for(first - 0.05);
    EXPECT_EQ(gears_on_belt(*w), 0) << "before the first arrival";
  }
  (void)w->run_for(last + 0.5 - w->time());
  EXPECT_EQ(gears_on_belt(*w), 2);
  // Carried along: after 2 s about 0.4 m downstream of the start.
  (void)w->run_for(2.0);
  for (const PartState& p : w->ground_truth().parts) {
    if (p.type == "gear_part" && std::abs(p.pose.xyz.x() - layout::kBeltX) < 0.35) {
      EXPECT_LT(p.pose.xyz.y(), layout::kBeltYStart - 0.3) << p.name;
    }
  }
  // Off: nothing arrives.
  o.sample_arrivals = false;
  BeliefWorldInfo off;
  reset_belief_world(*w, f.cell.parts, f.trial, s, o, &off);
  EXPECT_EQ(off.arrivals, (std::vector<double>{-1.0, -1.0}));
  (void)w->run_for(5.0);
  EXPECT_EQ(gears_on_belt(*w), 0);
}

// A spot where a grip was lost is a drop region with the prior probability: there a held part of
// its type is let go (it falls where it is).
TEST(BeliefWorldSlow, SuspectedDropSpotsAreDropRegionsByThePrior) {
  Fixture f;
  BeliefSnapshot s;
  BelievedPart b;
  b.type = "gear_part";
  b.held_by = 0;
  s.parts.push_back(b);
  BeliefWorldOptions o;
  BeliefWorldInfo info;
  auto w = make_belief_world(f.cell.model, f.cell.parts, f.trial, s, o, &info);
  ASSERT_TRUE(info.gripping[0]);
  const Eigen::Vector3d cup = w->tcp_pose(0).xyz;
  s.drops.push_back({"gear_part", cup});
  o.drop_region_prior = 1.0;
  reset_belief_world(*w, f.cell.parts, f.trial, s, o, &info);
  EXPECT_EQ(info.drop_regions, 1);
  (void)w->run_for(0.5);
  EXPECT_FALSE(w->gripping(0)) << "let go in the region";
  // Another type's spot, or prior 0: held on.
  s.drops[0].type = "disk_part";
  reset_belief_world(*w, f.cell.parts, f.trial, s, o, &info);
  (void)w->run_for(0.5);
  EXPECT_TRUE(w->gripping(0));
  s.drops[0].type = "gear_part";
  o.drop_region_prior = 0.0;
  reset_belief_world(*w, f.cell.parts, f.trial, s, o, &info);
  EXPECT_EQ(info.drop_regions, 0);
  (void)w->run_for(0.5);
  EXPECT_TRUE(w->gripping(0));
  // In between: drawn per spot by the seed, about half of them at 0.5.
  o.drop_region_prior = 0.5;
  s.drops.assign(40, {"gear_part", cup + Eigen::Vector3d(0, 0, 5.0)});  // out of the way
  int regions = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    o.seed = seed;
    reset_belief_world(*w, f.cell.parts, f.trial, s, o, &info);
    regions += info.drop_regions;
  }
  EXPECT_GT(regions, 60);
  EXPECT_LT(regions, 140);
  o.drop_region_prior = 1.5;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}
