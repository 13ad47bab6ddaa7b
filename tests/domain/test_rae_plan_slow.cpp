// RAE-Plan on the kitting cell: kitting rollouts in belief worlds (reused per worker, equal to
// fresh ones), the planner never peeking at ground truth, decisions and their outcomes in the
// trace, and results independent of the thread count. Slow: MuJoCo and motion planning.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "raekit/acting/engine.hpp"
#include "raekit/common/error.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/domain/engines.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/rollout.hpp"
#include "raekit/domain/run.hpp"
#include "raekit/exec/platform.hpp"
#include "raekit/exec/run_loop.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/sim/belief_world.hpp"
#include "raekit/sim/scene.hpp"
#include "domain/slow_helpers.hpp"

using namespace raekit;
using namespace raekit::domain;

namespace {

std::string order_path(const std::string& name) {
  return std::string(RAEKIT_SOURCE_DIR) + "/orders/" + name;
}

std::string trace_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "raekit_rae_plan";
  std::filesystem::create_directories(dir);
  return (dir / (name + ".jsonl")).string();
}

std::vector<nlohmann::json> read_jsonl(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

/// The agent's side of a run after `seconds` of watching the cell: the belief fed by the
/// cameras (as in run_order), and the true cell it watched.
struct Watched {
  orders::Trial trial;
  sim::Cell cell;
  std::unique_ptr<sim::World> world;
  std::unique_ptr<exec::CellPlatform> platform;
  std::unique_ptr<exec::RunLoop> loop;
  Belief belief;

  Watched(const std::string& order, double seconds, std::uint64_t seed = 1)
      : trial(orders::load_trial(order_path(order))), cell(sim::build_cell(trial, seed)) {
    sim::WorldOptions wo;
    wo.seed = seed;
    world = std::make_unique<sim::World>(cell.model, cell.parts, trial, wo);
    platform = std::make_unique<exec::CellPlatform>(*world);
    loop = std::make_unique<exec::RunLoop>(*world, *platform);
    BeliefOptions bo;
    bo.belt_speed = trial.raekit.belt_speed;
    belief = Belief(bo);
    loop->subscribe([this](const std::vector<sim::SensorReport>& r) { belief.observe(r); });
    const long n = std::lround(seconds / 0.01);
    for (long i = 0; i < n; ++i) {
      (void)loop->step();
      belief.set_time(world->time());
      for (int a = 0; a < 2; ++a) {
        const sim::ArmState st = world->arm_state(a);
        belief.set_arm(a + 1, world->gripping(a), st.q, world->tcp_pose(a).xyz);
      }
    }
    for (const auto& o : trial.orders) belief.announce(o);
  }
};

/// The instance of `method` that the library offers for `task` in belief `b`, if any.
std::optional<acting::MethodInstance> instance_of(const acting::MethodLibrary& lib,
                                                  const acting::Task& task, const Belief& b,
                                                  const std::string& method) {
  for (const auto& m : lib.instances(task, b))
    if (m.method == method) return m;
  return std::nullopt;
}

/// The get_part(1, gear_part) decision of the default order after 1 s of watching: four gears.
struct GearDecision {
  Watched w{"default.yaml", 1.0};
  acting::MethodLibrary lib = make_library();
  acting::Task task{"get_part", {1, std::string("gear_part")}};
  std::vector<acting::MethodInstance> cands = lib.instances(task, w.belief);
};

planning::RolloutRequest request(const acting::Task& task, const acting::MethodInstance& m,
                                 const Belief& b, std::uint64_t seed, std::size_t worker = 0) {
  planning::RolloutRequest r;
  r.task = task;
  r.method = m;
  r.state = b.clone();
  r.seed = seed;
  r.depth = 16;
  r.worker = worker;
  return r;
}

metrics::RunResult run(const std::string& order, const std::string& engine, std::uint64_t seed,
                       std::size_t threads, const std::string& trace = "",
                       RolloutFidelity fidelity = {}) {
  RunOptions o;
  o.rollout_fidelity = fidelity;
  o.order = order_path(order);
  o.engine = engine;
  o.seed = seed;
  o.quiet = true;
  o.trace = trace;
  o.plan.threads = threads;
  o.plan.samples = 2;
  return run_order(o);
}

}  // namespace

// A kitting rollout picks a believed part in the belief world and reports success and cost;
// a reused (reset) world gives exactly the outcome of a freshly built one.
TEST(RaePlanKittingSlow, RolloutRunsInABeliefWorldAndReuseChangesNothing) {
  Watched w("default.yaml", 1.0);
  const acting::MethodLibrary lib = make_library();
  const acting::Task task{"get_part", {1, std::string("gear_part")}};
  const auto cands = lib.instances(task, w.belief);
  ASSERT_GE(cands.size(), 2u) << "default.yaml has four gears in bin 3";

  KittingRolloutOptions fresh_opts;
  fresh_opts.reuse_worlds = false;
  const planning::RolloutFn fresh =
      make_kitting_rollout(w.trial, lib, fresh_opts);
  const planning::RolloutFn reused = make_kitting_rollout(w.trial, lib);

  const planning::RolloutOutcome a = fresh(request(task, cands[0], w.belief, 5));
  EXPECT_TRUE(a.success);
  EXPECT_GT(a.cost, 0.0);
  EXPECT_GT(a.sim_time, 1.0);
  EXPECT_FALSE(a.truncated);
  // The same worker's World used first for another candidate, then reset for this one.
  (void)reused(request(task, cands[1], w.belief, 9));
  const planning::RolloutOutcome b = reused(request(task, cands[0], w.belief, 5));
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.sim_time, b.sim_time);
  std::printf("rollout get_part: success %d cost %.2f sim %.2f s\n", a.success, a.cost,
              a.sim_time);

  // A horizon stops it unfinished.
  planning::RolloutRequest h = request(task, cands[0], w.belief, 5);
  h.horizon_s = 0.5;
  const planning::RolloutOutcome c = reused(h);
  EXPECT_TRUE(c.truncated);
  EXPECT_FALSE(c.success);
}

// A rollout's `sense` commands complete on the belief world's sensor reports, as in the cell
// (KittingRolloutOptions::world has the sensors on).
// Without sensors every sense timed out: each rollout of a belt pick by arm1 (which shows the
// part to the belt camera) failed, so RAE-Plan never chose one and, for the tray of arm1, took
// the relay through arm2 instead (uncertain_belt.yaml seed 3: relay 61.3 against a "failed"
// m_direct(1)).
TEST(RaePlanKittingSlow, ABeltPickByArm1SucceedsInARollout) {
  Watched w("belt_only.yaml", 24.0);  // the first gear arrives at 20 s, 0.8 m down the belt
  const acting::MethodLibrary lib = make_library();
  const acting::Task task{"get_part", {1, std::string("gear_part")}};
  const auto belt = instance_of(lib, task, w.belief, "m_from_belt");
  ASSERT_TRUE(belt) << "the belt gear is not a candidate for arm1 at 24 s";
  const planning::RolloutFn rollout = make_kitting_rollout(w.trial, lib);
  for (std::uint64_t seed : {3u, 4u}) {
    const planning::RolloutOutcome o = rollout(request(task, *belt, w.belief, seed));
    EXPECT_TRUE(o.success) << "seed " << seed << ": " << o.reason;
    EXPECT_FALSE(o.truncated);
    std::printf("belt rollout seed %d: success %d cost %.2f sim %.2f s %s\n",
                static_cast<int>(seed), o.success, o.cost, o.sim_time, o.reason.c_str());
  }
}

// Future belt arrivals are sampled in rollouts from the belief's belt prior (learned from the belt
// camera), and the rollout's belief sees them: waiting for the next belt gear succeeds in the
// rollout at a cost that depends on the sampled arrival. With arrivals not sampled (as before),
// nothing comes and every rollout of the wait fails. The gears of bin 1 are out of arm1's reach.
TEST(RaePlanKittingSlow, ARolloutOfAwaitBeltCatchesASampledArrival) {
  Watched w("uncertain_belt_gaps.yaml", 87.0);  // gears came at 29.4 and 63.7 s, the next at 88.7
  ASSERT_GE(w.belief.belt_sightings().size(), 2u);
  const auto prior = w.belief.belt_prior(w.belief.time(), w.belief.time() + 30.0);
  ASSERT_FALSE(prior.empty());
  std::printf("belt prior at %.1f s: next gear at %.1f s (sd %.1f)\n", w.belief.time(),
              prior[0].mean, prior[0].sd);
  const acting::MethodLibrary lib = make_library();
  const acting::Task task{"get_part", {1, std::string("gear_part")}};
  const auto await = instance_of(lib, task, w.belief, "m_await_belt");
  ASSERT_TRUE(await) << "m_await_belt is not a candidate for arm1 at 87 s";
  // No grip slips in the rollouts (the trial's 5%): the subject is the sampled arrival, and a
  // slip while lifting a part off the belt drops it back onto the belt, which carries it away
  // (seed 1 drew one since slips come by distance lifted, sim::World).
  w.trial.raekit.grip_slip_prob = 0.0;
  const planning::RolloutFn rollout = make_kitting_rollout(w.trial, lib);
  // Every rollout catches the sampled arrival: none fails for want of a part. (What follows the
  // pick is physics: with the grasp at 0.8 of the limits, seed 1's gear falls from the cup as it
  // is lifted and lands on the belt, out of reach; seeds 2 and 3 place it.)
  std::vector<double> costs;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const planning::RolloutOutcome o = rollout(request(task, *await, w.belief, seed));
    std::printf("await rollout seed %d: success %d cost %.2f sim %.2f s %s\n",
                static_cast<int>(seed), o.success, o.cost, o.sim_time, o.reason.c_str());
    EXPECT_EQ(o.reason.find("no belt part came"), std::string::npos) << "seed " << seed;
    EXPECT_TRUE(o.success || o.reason.find("pick_from(1, ") != std::string::npos)
        << "seed " << seed << " failed before its pick: " << o.reason;
    if (o.success) costs.push_back(o.cost);
  }
  ASSERT_GE(costs.size(), 2u);
  EXPECT_NE(costs[0], costs[1]) << "the arrival time is sampled per rollout";
  // One level up, the transfer for arm1's tray: wait for the belt (m_direct(1)) or relay a bin-1
  // gear through arm2; the rollouts price both.
  ASSERT_FALSE(w.belief.kits.empty());
  w.belief.kits[0].agv = 1;
  const acting::Task transfer{"transfer", {w.belief.kits[0].order, 0, 0}};
  std::vector<std::string> names;
  for (const auto& m : lib.instances(transfer, w.belief)) {
    names.push_back(m.to_string());
    const planning::RolloutOutcome b = rollout(request(transfer, m, w.belief, 1));
    std::printf("%s rollout: success %d cost %.2f %s\n", m.to_string().c_str(), b.success, b.cost,
                b.reason.c_str());
  }
  EXPECT_EQ(names, (std::vector<std::string>{"m_direct(1)", "m_relay(2, 1)"}));
  KittingRolloutOptions off;
  off.world.sample_arrivals = false;
  const planning::RolloutFn blind =
      make_kitting_rollout(w.trial, lib, off);
  const planning::RolloutOutcome o = blind(request(task, *await, w.belief, 1));
  EXPECT_FALSE(o.success);
  EXPECT_NE(o.reason.find("no belt part came"), std::string::npos) << o.reason;
}

// QC reports reach a rollout's belief: a part the prior makes faulty is found by the QC sense of
// check_part and thrown away in the rollout (cost of a pick and a throw), one the prior keeps good
// is only checked.
TEST(RaePlanKittingSlow, ARolloutFindsASampledFaultyPartByQc) {
  Watched w("faulty.yaml", 1.0);
  const acting::MethodLibrary lib = make_library();
  ASSERT_FALSE(w.belief.kits.empty());
  Kit& kit = w.belief.kits[0];
  kit.agv = 1;
  // One of the bin's gears, believed placed in slot 0.
  ASSERT_FALSE(w.belief.parts().empty());
  const int id = w.belief.parts().front().id;
  BeliefPart* part = w.belief.find(id);
  ASSERT_EQ(part->type, kit.slots[0].product.type);
  part->pose.xyz = slot_target(kit, 0);
  part->where = Where::Tray;
  part->bin = 0;
  part->agv = 1;
  part->ours = true;
  kit.slots[0].state = SlotState::Placed;
  kit.slots[0].part = id;
  const acting::Task task{"check_part", {kit.order, 0, 0}};
  const auto cands = lib.instances(task, w.belief);
  ASSERT_FALSE(cands.empty());
  ASSERT_EQ(cands[0].method, "m_qc_sense");
  std::map<double, planning::RolloutOutcome> by_prior;
  for (double prior : {0.0, 1.0}) {
    KittingRolloutOptions ro;
    ro.world.faulty_prior = prior;
    const planning::RolloutFn rollout =
        make_kitting_rollout(w.trial, lib, ro);
    by_prior[prior] = rollout(request(task, cands[0], w.belief, 7));
    const auto& o = by_prior[prior];
    std::printf("check_part rollout, prior %.0f: success %d cost %.2f sim %.2f s %s\n", prior,
                o.success, o.cost, o.sim_time, o.reason.c_str());
    EXPECT_TRUE(o.success) << "prior " << prior << ": " << o.reason;
  }
  EXPECT_LT(by_prior[0.0].cost, 1.0) << "a good part is only sensed";
  EXPECT_GT(by_prior[1.0].cost, 5.0) << "a faulty part is picked and thrown away";
}

// The belief world comes from the belief only: it is built over a rollout cell sized from the
// belief (pool_capacity), a part that is truly faulty but that no QC sensor reported is not
// faulty in the rollout's world (prior 0), and truly present parts the belief does not hold
// have no body there.
TEST(RaePlanKittingSlow, PlannerNeverPeeks) {
  Watched w("default.yaml", 1.0);
  const sim::BeliefSnapshot snap = snapshot_of(w.belief);
  ASSERT_FALSE(snap.parts.empty());
  for (const auto& p : snap.parts) EXPECT_FALSE(p.faulty_known);
  // The rollout cell: the static cell and pool bodies per believed type, enough for the belief
  // and fewer than twice as many.
  const sim::PoolCapacity cap = sim::pool_capacity(snap);
  std::map<std::string, int> believed;
  for (const auto& p : snap.parts) ++believed[p.type];
  for (const auto& [type, n] : believed) {
    ASSERT_TRUE(cap.count(type)) << type;
    EXPECT_GE(cap.at(type), n) << type;
    EXPECT_LT(cap.at(type), 2 * n) << type << ": the next power of two";
  }
  EXPECT_EQ(cap.size(), believed.size()) << "no body of a type the belief does not hold";
  const sim::Cell pool = sim::build_pool_cell(cap);

  sim::BeliefWorldOptions o;
  o.faulty_prior = 0.0;
  sim::BeliefWorldInfo info;
  auto bw = sim::make_belief_world(pool.model, pool.parts, w.trial, snap, o, &info);
  EXPECT_EQ(info.unplaced, 0);
  for (bool f : info.faulty) EXPECT_FALSE(f);
  for (const auto& p : bw->ground_truth().parts) EXPECT_FALSE(p.faulty) << p.name;
  // Each believed part is where the belief puts it (the true cell's bodies are not there at all).
  for (std::size_t b = 0; b < snap.parts.size(); ++b) {
    ASSERT_GE(info.matched[b], 0);
    const sim::PartEntry& e = pool.parts.parts[info.matched[b]];
    EXPECT_EQ(e.type, snap.parts[b].type);
    EXPECT_LT((bw->part_pose(e.name).xyz - snap.parts[b].pose.xyz).norm(), 0.01) << e.name;
    EXPECT_LT(w.cell.parts.find(e.name), 0) << e.name << " is a body of the true cell";
  }

  // Forget one believed gear: the body it had is parked in the belief world.
  sim::BeliefSnapshot less = snap;
  less.parts.erase(less.parts.begin());
  sim::BeliefWorldInfo info2;
  sim::reset_belief_world(*bw, pool.parts, w.trial, less, o, &info2);
  EXPECT_EQ(info2.parked, info.parked + 1);
  int at_staging = 0;
  for (const auto& e : pool.parts.parts)
    at_staging += (bw->part_pose(e.name).xyz - e.park_pose.xyz).norm() < 0.01;
  EXPECT_EQ(at_staging, info2.parked);

  // A QC report (the agent's knowledge) is kept: a known-faulty part is faulty.
  sim::BeliefSnapshot known = snap;
  known.parts[0].faulty_known = true;
  known.parts[0].faulty = true;
  sim::BeliefWorldInfo info3;
  sim::reset_belief_world(*bw, pool.parts, w.trial, known, o, &info3);
  ASSERT_GE(info3.matched[0], 0);
  EXPECT_TRUE(info3.faulty[info3.matched[0]]);

  // The kinematic rollouts' belief worlds are these (the option changes how they step only).
  sim::BeliefWorldOptions ko = o;
  ko.world.kinematic = true;
  sim::BeliefWorldInfo info4;
  auto kw = sim::make_belief_world(pool.model, pool.parts, w.trial, snap, ko, &info4);
  EXPECT_EQ(info4.matched, info.matched);
  EXPECT_EQ(info4.faulty, info.faulty);
  EXPECT_EQ(info4.unplaced, 0);
  for (std::size_t b = 0; b < snap.parts.size(); ++b) {
    const sim::PartEntry& e = pool.parts.parts[info4.matched[b]];
    EXPECT_LT((kw->part_pose(e.name).xyz - snap.parts[b].pose.xyz).norm(), 0.01) << e.name;
  }
}

// The rollout a planner runs depends on the belief and the static cell only: the same request
// gives the same outcome when the trial handed to make_kitting_rollout has other ground truth —
// other parts in the bins (other poses, another count per type, a type the cell does not have),
// another belt schedule, every listed part faulty, a drop region over the bin the gears are
// picked from, the orders replaced. make_kitting_rollout takes no part registry: the rollout
// cell comes from the belief (pool_capacity), whatever the true count of a type.
TEST(RaePlanKittingSlow, ScrambledGroundTruthGivesTheSameRollouts) {
  GearDecision g;
  const Watched& w = g.w;
  const acting::MethodLibrary& lib = g.lib;
  const acting::Task& task = g.task;
  const auto& cands = g.cands;
  ASSERT_GE(cands.size(), 2u);

  orders::Trial trial = w.trial;
  ASSERT_FALSE(trial.bins.empty());
  for (auto& bin : trial.bins) {
    bin.num_x += 1;  // more parts of each type, elsewhere in the bin
    bin.xyz_start.x() += 0.03;
  }
  orders::BinGrid extra = trial.bins.front();
  extra.type = "pulley_part";
  trial.bins.push_back(extra);
  orders::BeltArrival late;
  late.type = "gear_part";
  late.time = 5.0;
  trial.belt.push_back(late);
  trial.belt_cycles = 3;
  trial.faulty = {"gear_part_0", "gear_part_1", "piston_rod_part_0"};
  orders::DropRegion drop;
  drop.name = "over_the_bins";
  drop.frame = "world";
  drop.min = Eigen::Vector3d(-5, -5, 0);
  drop.max = Eigen::Vector3d(5, 5, 3);
  drop.type = "gear_part";
  trial.drops.push_back(drop);
  trial.orders.clear();
  // The scrambled truth is another cell indeed: other bodies, another count of gears.
  const sim::Cell other_cell = sim::build_cell(trial, 1);
  const auto gears = [](const sim::PartRegistry& r) {
    int n = 0;
    for (const auto& e : r.parts) n += e.type == "gear_part";
    return n;
  };
  ASSERT_NE(gears(other_cell.parts), gears(w.cell.parts));

  // In either rollout physics: the kinematic one reads nothing but the rollout's own World.
  for (const RolloutPhysics physics : {RolloutPhysics::full, RolloutPhysics::kinematic}) {
    SCOPED_TRACE(to_string(physics));
    KittingRolloutOptions ro;
    ro.physics = physics;
    const planning::RolloutFn truth = make_kitting_rollout(w.trial, lib, ro);
    const planning::RolloutFn other = make_kitting_rollout(trial, lib, ro);
    for (std::size_t c = 0; c < 2; ++c) {
      const planning::RolloutOutcome a = truth(request(task, cands[c], w.belief, 11 + c));
      const planning::RolloutOutcome b = other(request(task, cands[c], w.belief, 11 + c));
      EXPECT_TRUE(a.success) << a.reason;
      EXPECT_EQ(a.success, b.success) << cands[c].to_string() << ": " << b.reason;
      EXPECT_EQ(a.cost, b.cost) << cands[c].to_string();
      EXPECT_EQ(a.sim_time, b.sim_time) << cands[c].to_string();
      EXPECT_EQ(a.reason, b.reason);
    }
  }
}

// The cheap rollouts estimate what the full ones do: on the first get_part decision of the
// default order, every gear candidate's kinematic rollout succeeds as the full one does, at a
// cost within 5 % + 0.2 (simulated seconds and travel: the transits are the planned ones, only
// the tracking lag and the settling differ).
TEST(RaePlanKittingSlow, KinematicRolloutsEstimateWhatFullOnesDo) {
  GearDecision g;
  ASSERT_GE(g.cands.size(), 2u);
  KittingRolloutOptions ko;
  ko.physics = RolloutPhysics::kinematic;
  const planning::RolloutFn full = make_kitting_rollout(g.w.trial, g.lib);
  const planning::RolloutFn kin = make_kitting_rollout(g.w.trial, g.lib, ko);
  for (std::size_t c = 0; c < g.cands.size(); ++c) {
    const std::string m = g.cands[c].to_string();
    const planning::RolloutOutcome a = full(request(g.task, g.cands[c], g.w.belief, 21 + c));
    const planning::RolloutOutcome b = kin(request(g.task, g.cands[c], g.w.belief, 21 + c));
    EXPECT_TRUE(a.success) << m << ": " << a.reason;
    EXPECT_EQ(a.success, b.success) << m << ": " << b.reason;
    EXPECT_NEAR(a.cost, b.cost, 0.05 * a.cost + 0.2) << m;
    std::printf("%s: full %d %.2f, kinematic %d %.2f\n", m.c_str(), a.success, a.cost, b.success,
                b.cost);
  }
}

// rae-plan on the default order: every planned decision is in the trace with its candidates'
// estimates and the choice, and each is followed by what actually happened to the chosen method.
TEST(RaePlanKittingSlow, TraceHasDecisionsAndTheirOutcomes) {
  const std::string path = trace_file("default_plan");
  const metrics::RunResult r = run("default.yaml", "rae-plan", 1, 2, path);
  EXPECT_GT(r.rollouts, 0);
  EXPECT_GT(r.planning_time, 0.0);
  EXPECT_GT(r.decisions, 0);
  auto [decided, happened] = domain::testing::planned_decisions(read_jsonl(path));
  ASSERT_FALSE(decided.empty());
  for (const auto& [d, e] : decided) {
    ASSERT_GE(e["candidates"].size(), 2u);
    for (const auto& c : e["candidates"]) {
      EXPECT_TRUE(c.contains("success"));
      EXPECT_TRUE(c.contains("cost"));
    }
    EXPECT_GE(e["wall_s"].get<double>(), 0.0);
    const auto chosen = e["chosen"].get<std::size_t>();
    EXPECT_EQ(e["method"], e["candidates"][chosen]["method"]);
    ASSERT_TRUE(happened.count(d)) << "no outcome for decision " << d << ": " << e.dump();
    EXPECT_EQ(happened[d]["method"], e["method"]);
    EXPECT_GE(happened[d]["cost"].get<double>(), 0.0);
  }
  // RAE-Plan prefers the cheaper place (m_place, not m_place_again with its extra move_home).
  for (const auto& [d, e] : decided) {
    if (e["task"].get<std::string>().rfind("place_part", 0) == 0 && !e["retry"].get<bool>()) {
      EXPECT_EQ(e["method"], "m_place()") << e.dump();
    }
  }
}

// Same order and seed: the same metrics whatever the number of rollout threads.
TEST(RaePlanKittingSlow, ResultsDoNotDependOnThreads) {
  const metrics::RunResult a = run("default.yaml", "rae-plan", 2, 1);
  const metrics::RunResult b = run("default.yaml", "rae-plan", 2, 2);
  domain::testing::expect_same_metrics(a, b);
  std::printf("rae-plan default seed 2: wall %.1f s (1 thread) / %.1f s (2 threads), planning "
              "%.1f / %.1f s, %ld rollouts\n",
              a.wall_time, b.wall_time, a.planning_time, b.planning_time, a.rollouts);
}

// The kinematic rollouts are as deterministic: the same run with 1 and 2 threads. A full run
// with a kinematic shadow is the full run (the shadow only traces where it chose otherwise).
TEST(RaePlanKittingSlow, KinematicResultsDoNotDependOnThreadsAndAShadowChangesNothing) {
  RolloutFidelity kin;
  kin.physics = RolloutPhysics::kinematic;
  const metrics::RunResult a = run("default.yaml", "rae-plan", 2, 1, "", kin);
  const metrics::RunResult b = run("default.yaml", "rae-plan", 2, 2, "", kin);
  domain::testing::expect_same_metrics(a, b);
  std::printf("rae-plan default seed 2, kinematic rollouts: planning %.1f s (1 thread) / %.1f s "
              "(2 threads), %ld rollouts\n",
              a.planning_time, b.planning_time, a.rollouts);

  RolloutFidelity shadowed;
  shadowed.shadow = RolloutPhysics::kinematic;
  const std::string path = trace_file("default_shadow");
  const metrics::RunResult full = run("default.yaml", "rae-plan", 2, 2);
  const metrics::RunResult with_shadow = run("default.yaml", "rae-plan", 2, 2, path, shadowed);
  domain::testing::expect_same_metrics(full, with_shadow);
  std::size_t decisions = 0, shadows = 0;
  for (const auto& e : read_jsonl(path)) {
    if (e.value("event", "") == "plan_decision") ++decisions;
    if (e.value("event", "") != "plan_shadow") continue;
    ++shadows;
    EXPECT_EQ(e["agree"].get<bool>(), e["chosen"] == e["shadow_chosen"]) << e.dump();
    EXPECT_GT(e["shadow_rollouts"].get<int>(), 0);
  }
  EXPECT_GT(decisions, 0u);
  EXPECT_EQ(shadows, decisions) << "every planned decision is shadowed";
}

TEST(RaePlanKitting, EngineIsRegistered) {
  EXPECT_TRUE(engine_known("rae-plan"));
  EXPECT_TRUE(engine_known("rae"));
  // Without the trial and the library it cannot plan: a clear input error, not a crash.
  EXPECT_THROW((void)make_selector("rae-plan", SelectorContext{}), InputError);
  // The rollouts' fidelity and its shadow are parameters (full and none by default).
  RunOptions o;
  o.engine = "rae-plan";
  const ParamSet ps = o.engine_params();
  EXPECT_EQ(o.rollout_fidelity.physics, RolloutPhysics::full);
  EXPECT_FALSE(o.rollout_fidelity.shadow);
  ps.set("rollout_physics=kinematic");
  ps.set("shadow_physics=full");
  EXPECT_EQ(o.rollout_fidelity.physics, RolloutPhysics::kinematic);
  EXPECT_EQ(o.rollout_fidelity.shadow, RolloutPhysics::full);
  ps.set("shadow_physics=none");
  EXPECT_FALSE(o.rollout_fidelity.shadow);
  EXPECT_THROW(ps.set("rollout_physics=cheap"), std::invalid_argument);
}

namespace {

struct TransferChoice {
  std::string method;  ///< the chosen instance for the first transfer of the gasket
  bool failed = false;  ///< RAE retried it (the engine's retry line)
};

/// The first transfer(order_0, 0, 0) decision of a trace with two candidates, and whether the
/// chosen instance was retried (failed) afterwards.
TransferChoice first_transfer(const std::vector<nlohmann::json>& trace) {
  TransferChoice c;
  for (const auto& e : trace) {
    if (c.method.empty() && e.value("k", "") == "decision" &&
        e["task"] == "transfer(order_0, 0, 0)" && e["candidates"].size() >= 2)
      c.method = e["chosen"].get<std::string>();
    if (!c.method.empty() && e.value("k", "") == "retry" && e["task"] == "transfer(order_0, 0, 0)" &&
        e["method"] == c.method)
      c.failed = true;
  }
  return c;
}

}  // namespace

// orders/uncertain_relay.yaml: the gasket can go to agv2 directly (arm2 from bin 3) or through a
// hand-off (arm1 from bin 6, release in bin 3/4, arm2 picks it again): two grasps, each of which
// can slip (grip_slip_prob 0.2), and about four times the cost. With seed 1, RAE's arbitrary
// choice is the relay, which can fail (the hand-off part slipping while arm2 lifts it). At
// the same choice point RAE-Plan's rollouts estimate the relay far costlier and choose
// m_direct(2). Its outcome is traced too; it is not asserted: the direct route can also lose
// its part to a slip (with seed 1 its first pick does, which no rollout can foresee), but the
// run costs less. (Seed 1's choices and slips are deterministic; a change of the methods or the
// layout may move them, then pick another seed with the same story.)
TEST(RaePlanKittingSlow, ArbitraryRelayPlannerTakesTheDirectRoute) {
  const std::string rae_trace = trace_file("relay_rae_1");
  const metrics::RunResult rae = run("uncertain_relay.yaml", "rae", 1, 1, rae_trace);
  const TransferChoice arbitrary = first_transfer(read_jsonl(rae_trace));
  ASSERT_EQ(arbitrary.method, "m_relay(1, 2)") << "seed 1 no longer picks the relay";
  // Whether this relay fails depends on the slips of this seed in the current cell (it did on
  // 2026-12-14 06:10 UTC, not after later method changes): reported, not asserted.
  std::printf("rae seed 1: arbitrary m_relay(1, 2) %s\n",
              arbitrary.failed ? "failed (retried)" : "succeeded");

  const std::string plan_trace = trace_file("relay_plan_1");
  const metrics::RunResult plan = run("uncertain_relay.yaml", "rae-plan", 1, 2, plan_trace);
  const auto trace = read_jsonl(plan_trace);
  EXPECT_EQ(first_transfer(trace).method, "m_direct(2)");
  bool decided = false, outcome = false;
  std::uint64_t decision = 0;
  for (const auto& e : trace) {
    if (e.value("event", "") == "plan_decision" && e["task"] == "transfer(order_0, 0, 0)" &&
        !decided) {
      decided = true;
      decision = e["decision"].get<std::uint64_t>();
      EXPECT_EQ(e["method"], "m_direct(2)");
      const auto& c = e["candidates"];
      ASSERT_EQ(c.size(), 2u);
      EXPECT_EQ(c[1]["method"], "m_relay(1, 2)");
      EXPECT_GT(c[1]["cost"].get<double>(), 2.0 * c[0]["cost"].get<double>()) << e.dump();
    }
    if (decided && e.value("event", "") == "plan_outcome" &&
        e["decision"].get<std::uint64_t>() == decision) {
      outcome = true;
      std::printf("planned m_direct(2): actual %s, cost %.1f %s\n",
                  e["success"].get<bool>() ? "success" : "failure", e["cost"].get<double>(),
                  e["reason"].get<std::string>().c_str());
    }
  }
  EXPECT_TRUE(decided);
  EXPECT_TRUE(outcome);
  EXPECT_LT(plan.cost, rae.cost);
  std::printf("uncertain_relay seed 1: rae cost %.1f retries %d score %d; rae-plan cost %.1f "
              "retries %d score %d\n",
              rae.cost, rae.retries, rae.score, plan.cost, plan.retries, plan.score);
}

// The arbitrary choice fails and RAE-Plan's does not: orders/relay_deadline.yaml is the cell of
// uncertain_relay.yaml without slips or faults and with a 74 s time limit, which the direct
// route meets and the relay does not. With seed 1 RAE's arbitrary choice for the gasket is the
// relay, and the disk is then lost "out of time"; at the same choice point RAE-Plan's rollouts
// find both routes succeed but the relay more than twice as costly, choose m_direct(2), and the
// order is delivered with its full score. Checked through both traces.
TEST(RaePlanKittingSlow, ArbitraryRelayMissesTheDeadlinePlannerMeetsIt) {
  const std::string rae_trace = trace_file("deadline_rae_1");
  const metrics::RunResult rae = run("relay_deadline.yaml", "rae", 1, 1, rae_trace);
  ASSERT_EQ(first_transfer(read_jsonl(rae_trace)).method, "m_relay(1, 2)")
      << "seed 1 no longer picks the relay";
  EXPECT_FALSE(rae.success);
  EXPECT_LT(rae.score, rae.max_score);
  bool out_of_time = false;
  for (const auto& l : rae.lost) out_of_time |= l.find("out of time") != std::string::npos;
  EXPECT_TRUE(out_of_time) << "RAE lost something else than time";

  const std::string plan_trace = trace_file("deadline_plan_1");
  const metrics::RunResult plan = run("relay_deadline.yaml", "rae-plan", 1, 1, plan_trace);
  const auto trace = read_jsonl(plan_trace);
  EXPECT_EQ(first_transfer(trace).method, "m_direct(2)");
  std::optional<std::uint64_t> decision;
  bool outcome = false;
  for (const auto& e : trace) {
    if (!decision && e.value("event", "") == "plan_decision" &&
        e["task"] == "transfer(order_0, 0, 0)") {
      decision = e["decision"].get<std::uint64_t>();
      EXPECT_EQ(e["method"], "m_direct(2)");
      const auto& c = e["candidates"];
      ASSERT_EQ(c.size(), 2u);
      EXPECT_EQ(c[0]["method"], "m_direct(2)");
      EXPECT_EQ(c[1]["method"], "m_relay(1, 2)");
      EXPECT_EQ(c[0]["success"].get<double>(), 1.0);
      EXPECT_GT(c[1]["cost"].get<double>(), 2.0 * c[0]["cost"].get<double>()) << e.dump();
    }
    if (decision && e.value("event", "") == "plan_outcome" &&
        e["decision"].get<std::uint64_t>() == *decision) {
      outcome = true;
      EXPECT_TRUE(e["success"].get<bool>()) << e.dump();
    }
  }
  EXPECT_TRUE(decision.has_value());
  EXPECT_TRUE(outcome);
  EXPECT_TRUE(plan.success) << (plan.lost.empty() ? "" : plan.lost.front());
  EXPECT_EQ(plan.score, plan.max_score);
  EXPECT_LT(plan.sim_time, rae.sim_time);
}
