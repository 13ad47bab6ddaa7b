// World::reset: a reused World must behave bit for bit like a freshly built one given the same
// registry, trial and options (the premise of one World per RAE-Plan rollout worker).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "cell_helpers.hpp"
#include "raekit/sim/belief_world.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

using namespace raekit;
using namespace raekit::sim;

namespace {

/// qpos, qvel, act and time of a World, as raw bytes (bitwise comparison, NaN-safe).
std::vector<unsigned char> state_bytes(const World& w) {
  const mjModel* m = w.model();
  const mjData* d = w.data();
  std::vector<unsigned char> out;
  auto add = [&out](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    out.insert(out.end(), b, b + n);
  };
  add(&d->time, sizeof(d->time));
  add(d->qpos, sizeof(mjtNum) * m->nq);
  add(d->qvel, sizeof(mjtNum) * m->nv);
  add(d->act, sizeof(mjtNum) * m->na);
  add(d->ctrl, sizeof(mjtNum) * m->nu);
  add(d->qacc_warmstart, sizeof(mjtNum) * m->nv);
  return out;
}

/// Drives both arms to a reach pose with suction on (contacts, grip logic, PRNG for slips).
void exercise(World& w, double seconds) {
  ArmVector q1 = {0.4, 0.3, -1.2, 1.4, -1.7, -1.5708, 0.2};
  ArmVector q2 = {-0.3, -0.2, -1.3, 1.6, -1.8, -1.5708, -0.1};
  const ArmVector zero{};
  w.set_arm_reference(0, q1, zero, zero);
  w.set_arm_reference(1, q2, zero, zero);
  w.set_suction(0, true);
  (void)w.run_for(seconds);
}

struct Fixture {
  orders::Trial trial = simtest::final01_trial();
  Cell cell = build_cell(trial, 1);
};

}  // namespace

TEST(WorldResetSlow, ResetWorldStepsBitIdenticalToAFreshOne) {
  Fixture f;
  f.trial.raekit.grip_slip_prob = 0.5;  // the PRNG must be reseeded too
  WorldOptions o;
  o.seed = 42;
  o.sensors = true;
  World fresh(f.cell.model, f.cell.parts, f.trial, o);

  // Another seed, other flags, other arm starts, a used state: then reset to fresh's inputs.
  WorldOptions other = o;
  other.seed = 7;
  other.initial_arms = std::array<ArmVector, 2>{ArmVector{0.2, 0.1, -1.4, 1.5, -1.6, -1.5, 0},
                                                ArmVector{-0.2, 0.1, -1.4, 1.5, -1.6, -1.5, 0}};
  PartRegistry reg = f.cell.parts;
  for (auto& e : reg.parts) e.faulty = !e.faulty;
  World reused(f.cell.model, reg, f.trial, other);
  exercise(reused, 1.5);
  (void)reused.deliver(1);
  (void)reused.take_sensor_reports();
  reused.reset(f.cell.parts, f.trial, o);

  EXPECT_EQ(state_bytes(reused), state_bytes(fresh));
  EXPECT_EQ(reused.time(), 0.0);
  EXPECT_EQ(reused.agv_phase(1), AgvPhase::AtStation);
  exercise(fresh, 2.0);
  exercise(reused, 2.0);
  EXPECT_EQ(state_bytes(reused), state_bytes(fresh));
  EXPECT_EQ(reused.gripping(0), fresh.gripping(0));
  EXPECT_EQ(reused.take_sensor_reports().size(), fresh.take_sensor_reports().size());
  const GroundTruth a = fresh.ground_truth(), b = reused.ground_truth();
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) EXPECT_EQ(a.parts[i].faulty, b.parts[i].faulty);
}

TEST(WorldResetSlow, ResetBeliefWorldEqualsAFreshBeliefWorld) {
  Fixture f;
  World probe(f.cell.model, f.cell.parts, f.trial);
  const std::vector<PartState> truth = probe.ground_truth().parts;
  BeliefSnapshot s;
  for (std::size_t i = 0; i < 8 && i < truth.size(); ++i) {
    BelievedPart b;
    b.type = truth[i].type;
    b.pose = truth[i].pose;
    b.pose.xyz.x() += 0.01;
    s.parts.push_back(b);
  }
  s.arms_known = {true, true};
  s.arms[0] = {0.3, 0.2, -1.4, 1.5, -1.6, -1.5708, 0.1};
  s.arms[1] = {-0.3, -0.2, -1.4, 1.5, -1.6, -1.5708, 0.1};
  BeliefWorldOptions o;
  o.seed = 11;
  o.faulty_prior = 0.3;
  BeliefWorldInfo fi, ri;
  auto fresh = make_belief_world(f.cell.model, f.cell.parts, f.trial, s, o, &fi);
  // `probe` was used with the full trial and other parts: reset it into the belief world.
  exercise(probe, 1.0);
  reset_belief_world(probe, f.cell.parts, f.trial, s, o, &ri);
  EXPECT_EQ(fi.matched, ri.matched);
  EXPECT_EQ(fi.faulty, ri.faulty);
  EXPECT_EQ(state_bytes(probe), state_bytes(*fresh));
  exercise(*fresh, 1.5);
  exercise(probe, 1.5);
  EXPECT_EQ(state_bytes(probe), state_bytes(*fresh));
  std::printf("belief world: fresh build %.3f s, reset %.3f s (+ setup %.3f / %.3f s)\n",
              fi.build_s, ri.build_s, fi.setup_s, ri.setup_s);
}

TEST(WorldResetSlow, ResetRefusesAnotherRegistry) {
  Fixture f;
  World w(f.cell.model, f.cell.parts, f.trial);
  PartRegistry reg = f.cell.parts;
  reg.parts.pop_back();
  EXPECT_THROW(w.reset(reg, f.trial, {}), std::invalid_argument);
  reg = f.cell.parts;
  std::swap(reg.parts[0], reg.parts[1]);
  EXPECT_THROW(w.reset(reg, f.trial, {}), std::invalid_argument);
  WorldOptions bad;
  bad.control_period = 0.0123;
  EXPECT_THROW(w.reset(f.cell.parts, f.trial, bad), std::invalid_argument);
}
