// Whole runs on the simulated cell (MuJoCo, motion planning, RAE): slow, in *Slow* suites.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "domain/slow_helpers.hpp"
#include "raekit/domain/run.hpp"
#include "raekit/sim/world.hpp"

using namespace raekit;
using raekit::domain::RunOptions;

namespace {

std::string order_path(const std::string& name) {
  return std::string(RAEKIT_SOURCE_DIR) + "/orders/" + name;
}
std::string ariac(const std::string& name) { return std::string(RAEKIT_ARIAC_DIR) + "/" + name; }

metrics::RunResult run(const std::string& path, std::uint64_t seed = 1,
                       const std::string& trace = "") {
  RunOptions o;
  o.order = path;
  o.seed = seed;
  o.quiet = true;
  o.trace = trace;
  return domain::run_order(o);
}

std::string describe(const metrics::RunResult& r) {
  std::string s = fmt::format("score {}/{} sim {:.1f} s cost {:.1f} retries {}", r.score,
                              r.max_score, r.sim_time, r.cost, r.retries);
  for (const auto& l : r.lost) s += "\n  lost: " + l;
  for (const auto& w : r.warnings) s += "\n  warning: " + w;
  return s;
}

bool lost_mentions(const metrics::RunResult& r, const std::string& needle) {
  for (const auto& l : r.lost)
    if (l.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace

// ---- the default physics against full physics ----

// Whole runs in fast physics (resting parts asleep) against full physics (every part
// integrated, the default): the same outcome, and every part ends where full physics leaves
// it, within ARIAC's pose tolerance (docs/physics.md). final_01 seed 4 is the run where a gear
// that slept on the tray ended outside the tolerance (parts on trays no longer sleep).
TEST(DomainPhysicsSlow, WholeRunsEndAsInFullPhysics) {
  // belt_pulley: the run where staged belt parts asleep changed the arrival (parked parts no
  // longer sleep).
  for (const auto& [trial, seed] :
       {std::pair<std::string, int>{ariac("ariac2019_final_01.yaml"), 1},
        {ariac("ariac2019_final_01.yaml"), 4},
        {ariac("ariac2019_qual_b_2.yaml"), 1},
        {order_path("belt_pulley.yaml"), 1}}) {
    std::map<std::string, Pose> last[2];
    metrics::RunResult r[2];
    for (int fast = 0; fast < 2; ++fast) {
      RunOptions o;
      o.order = trial;
      o.quiet = true;
      o.seed = static_cast<std::uint64_t>(seed);
      o.physics = fast ? domain::PhysicsOptions::fast() : domain::PhysicsOptions::full();
      domain::RunHooks hooks;
      hooks.on_tick = [&last, fast](const sim::World& w, const domain::RunStatus&) {
        last[fast].clear();  // the parts in the cell (parked ones, not yet arrived, are not)
        for (const auto& p : w.ground_truth().parts) last[fast][p.name] = p.pose;
      };
      r[fast] = domain::run_order(o, hooks);
    }
    SCOPED_TRACE(trial + " seed " + std::to_string(seed));
    EXPECT_EQ(r[1].physics, (nlohmann::json{{"timestep", 0.002}, {"sleep", true}}));
    EXPECT_EQ(r[0].physics, (nlohmann::json{{"timestep", 0.002}, {"sleep", false}}));
    EXPECT_EQ(r[1].score, r[0].score) << describe(r[1]);
    EXPECT_EQ(r[1].success, r[0].success);
    EXPECT_NEAR(r[1].sim_time, r[0].sim_time, 0.05 * r[0].sim_time);
    // The runs end within 5% of each other, so a belt arrival may straddle the end (belt_pulley
    // with both kits at once: 48.87 s fast, 48.97 s full, a pulley arrived in between): at most
    // one part is in one cell only; the others must lie where they lie in the other.
    int in_one_only = 0;
    for (int k = 0; k < 2; ++k)
      for (const auto& [name, p] : last[k]) in_one_only += last[1 - k].count(name) == 0;
    EXPECT_LE(in_one_only, 1);
    // A part on the floor (thrown away, fallen) must be on the floor in both runs, but may lie
    // elsewhere: belt_pulley with this agent leaves a pulley on the floor by tray 1 in full
    // physics (-0.40, 3.54) and 25 m away in fast physics, a launch on landing that sleep allows
    // (known difference, noted in issue 16). Everything on the bins, belt and trays must agree.
    auto on_floor = [](const Pose& p) { return p.xyz.z() < 0.3; };
    for (const auto& [name, p] : last[0]) {
      if (!last[1].count(name)) continue;
      const Pose& q = last[1].at(name);
      EXPECT_EQ(on_floor(p), on_floor(q)) << name;
      if (on_floor(p) && on_floor(q)) continue;
      EXPECT_LT((p.xyz - q.xyz).head<2>().norm(), 0.03)
          << name << ": full " << p.xyz.transpose() << ", fast " << q.xyz.transpose();
      EXPECT_LT(std::abs(p.xyz.z() - q.xyz.z()), 0.03) << name;
      EXPECT_GT(std::abs(p.quaternion().dot(q.quaternion())), 0.95) << name;
    }
  }
}

// ---- the shared ARIAC 2019 trials ----

class DomainFinal01Slow : public ::testing::TestWithParam<int> {};

// The requirement: final_01 succeeds with full score for seeds 1..5. Each arm reaches
// its whole tray (the AGV stations at y = +-3.0, layout.hpp; Reach tests), and a held part's
// offset is measured against the cup's yaw of the moment (the former pose miss on seeds 2, 3, 5:
// BeliefHeld tests).
TEST_P(DomainFinal01Slow, FullScore) {
  const auto r = run(ariac("ariac2019_final_01.yaml"), GetParam());
  EXPECT_EQ(r.max_score, 18);
  EXPECT_EQ(r.score, 18) << describe(r);
  EXPECT_TRUE(r.success) << describe(r);
  EXPECT_TRUE(r.lost.empty()) << describe(r);
}
INSTANTIATE_TEST_SUITE_P(Seeds, DomainFinal01Slow, ::testing::Values(1, 2, 3, 4, 5));

// The run ended by itself (not at the maximum sim time), and what it did not score is
// explained. Each caller pins the score it measured.
void expect_runs_to_the_end(const metrics::RunResult& r) {
  EXPECT_GT(r.max_score, 0) << describe(r);
  if (r.score < r.max_score) {
    EXPECT_FALSE(r.lost.empty()) << describe(r);
  }
  for (const auto& w : r.warnings)
    EXPECT_EQ(w.find("maximum sim time"), std::string::npos) << describe(r);
}

TEST(DomainAriacSlow, QualB2FullScore) {
  const auto r = run(ariac("ariac2019_qual_b_2.yaml"));
  expect_runs_to_the_end(r);
  EXPECT_EQ(r.max_score, 24);
  EXPECT_EQ(r.score, 24) << describe(r);
}

// Too few good parts for both shipments: the best achievable is 22/36 (one shipment complete,
// then what is left). The two kits, built at once, each take rods and disks while four of the
// six disks look good; the QC then finds two faulty, and neither kit can complete from the bins.
// Shipment 1 takes two rods and a disk from shipment 0's tray, one m_reclaim at a time: with
// them it completes (kit_can_complete_by_reclaim counts the parts the other tray can give), so
// the first part already gains its bonus. The run reaches the achievable score, and the 14
// points short of the maximum are all for parts that do not exist. Without the reclaim
// (--no-reclaim) each shipment ends short, 16: its lost lines say which products had no good
// part.
TEST(DomainAriacSlow, SampleNotEnoughMovesPartsToTheShipmentTheyComplete) {
  const auto r = run(ariac("ariac2019_sample_not_enough_products.yaml"));
  expect_runs_to_the_end(r);
  EXPECT_EQ(r.max_score, 36);
  EXPECT_EQ(r.achievable_score, 22);  // what exists
  EXPECT_EQ(r.score, 22) << describe(r);
  EXPECT_EQ(r.lost_by_cause, (std::map<std::string, int>{{"no good part", 14}})) << describe(r);
  EXPECT_TRUE(lost_mentions(r, "(its part given to order_0 shipment 1)")) << describe(r);

  RunOptions o;
  o.order = ariac("ariac2019_sample_not_enough_products.yaml");
  o.seed = 1;
  o.quiet = true;
  o.methods.reclaim = false;
  const auto kept = run_order(o);
  EXPECT_EQ(kept.score, 16) << describe(kept);
  EXPECT_EQ(kept.reclaim, 0);
  EXPECT_EQ(kept.lost_by_cause, (std::map<std::string, int>{{"no good part", 8}}))
      << describe(kept);
  EXPECT_TRUE(lost_mentions(kept, "order_0 shipment 0: 1 part(s) missing (disk_part x1)"))
      << describe(kept);
}

// One flipped pulley per shipment (pitch pi): each is flipped by a hand-over between the arms
// and placed upside down, full score at seed 2 (22/24 when they were placed upright, its best
// without flipping). Seeds 1-5 score 12, 24, 24, 24, 18 (upright: 22, 22, 17, 11, 22): on
// seeds 1 and 5 the flips succeed, but a gear relay finds no free hand-off spot in bins 3 and
// 4, and an upright pulley dropped on its tray target makes the next place press onto it.
TEST(DomainAriacSlow, QualB1FlipsItsPulleys) {
  const auto r = run(ariac("ariac2019_qual_b_1.yaml"), 2);
  expect_runs_to_the_end(r);
  EXPECT_EQ(r.max_score, 24);
  EXPECT_EQ(r.achievable_score, 24);
  EXPECT_EQ(r.score, 24) << describe(r);
  EXPECT_TRUE(r.lost_by_cause.empty()) << describe(r);
}

// ARIAC's sample of a flipped product: one upside-down pulley per shipment, the pulleys in
// bins 1 and 3 (arm2's side): one by m_flip, the other (only arm2 reaches a pulley then) by
// m_flip_relay. Full score.
TEST(DomainAriacSlow, SampleFlippedFullScore) {
  const auto r = run(ariac("2019/sample_flipped.yaml"));
  EXPECT_EQ(r.max_score, 12);
  EXPECT_EQ(r.score, 12) << describe(r);
  EXPECT_TRUE(r.success) << describe(r);
}

// ---- our challenge orders ----

TEST(DomainChallengesSlow, Faulty) {
  const auto r = run(order_path("faulty.yaml"));
  EXPECT_TRUE(r.success) << describe(r);
}

// Two piston rods wanted but only one good one exists (the other is faulty): the good rod and
// the gear are delivered in pose, 4 of 9 points (measured at seed 1), which is all that is
// achievable, and the missing rod is said to have no good part.
TEST(DomainChallengesSlow, NotEnoughParts) {
  const auto r = run(order_path("not_enough.yaml"));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.max_score, 9);
  EXPECT_EQ(r.achievable_score, 4);
  EXPECT_EQ(r.score, 4) << describe(r);
  EXPECT_TRUE(r.lost_by_cause.empty()) << "nothing lost by the agent: " << describe(r);
  EXPECT_TRUE(lost_mentions(r, "no good part")) << describe(r);
}

TEST(DomainChallengesSlow, BeltOnly) {
  const auto r = run(order_path("belt_only.yaml"));
  EXPECT_TRUE(r.success) << describe(r);
}

// A pulley gripped on the moving belt is dragged by it until lifted clear: the quick grasp
// (PlatformOptions::grasp_scale) lifts it before it tows the arm or slides off the cup. At the
// slow Cartesian speed of the place, every belt pulley was lost (tracking error or dropped).
TEST(DomainChallengesSlow, BeltPulley) {
  const auto r = run(order_path("belt_pulley.yaml"));
  EXPECT_TRUE(r.success) << describe(r);
  EXPECT_EQ(r.score, 3) << describe(r);
  EXPECT_EQ(r.failed_commands, 0) << describe(r);
}

// Issue 19, the conveyor as a source: the only pulleys pass in the first 20 s, the order that
// wants one comes at 90 s. The idle arm stores one in a bin (a "stock" event), and the late
// order is filled from there; without stocking it finds none.
TEST(DomainChallengesSlow, BeltPartsStoredForALaterOrder) {
  const auto trace = std::filesystem::temp_directory_path() / "raekit_domain_belt_later.jsonl";
  const auto r = run(order_path("belt_later.yaml"), 1, trace.string());
  EXPECT_TRUE(r.success) << describe(r);
  EXPECT_EQ(r.score, 15) << describe(r);
  EXPECT_EQ(r.stock_spare, 2);
  int stocked = 0;
  std::ifstream in(trace);
  std::string line;
  while (std::getline(in, line)) {
    const auto e = nlohmann::json::parse(line);
    if (e.value("event", "") == "stock" && e.value("type", "") == "pulley_part") ++stocked;
  }
  EXPECT_GE(stocked, 1) << "no pulley was stored";
  RunOptions o;
  o.order = order_path("belt_later.yaml");
  o.quiet = true;
  o.methods.stock_spare = 0;
  const auto off = domain::run_order(o);
  EXPECT_EQ(off.score, 6) << describe(off);
  EXPECT_TRUE(lost_mentions(off, "pulley_part): no good part")) << describe(off);
}

// The region drops the gear in transit (a "drop" event in the trace) and the arm recovers it.
TEST(DomainChallengesSlow, Drop) {
  const auto trace = std::filesystem::temp_directory_path() / "raekit_domain_drop.jsonl";
  const auto r = run(order_path("drop.yaml"), 1, trace.string());
  EXPECT_TRUE(r.success) << describe(r);
  int drops = 0, recoveries = 0;
  std::ifstream in(trace);
  std::string line;
  while (std::getline(in, line)) {
    const auto e = nlohmann::json::parse(line);
    if (e.value("event", "") == "drop") ++drops;
    if (e.value("k", "") == "decision" && e.value("task", "").rfind("recover_part", 0) == 0)
      ++recoveries;
  }
  EXPECT_GE(drops, 1) << "the drop region never dropped the gear";
  EXPECT_GE(recoveries, 1);
}

TEST(DomainChallengesSlow, Update) {
  const auto r = run(order_path("update.yaml"));
  EXPECT_TRUE(r.success) << describe(r);
}

TEST(DomainChallengesSlow, RequiredAgv) {
  const auto r = run(order_path("required_agv.yaml"));
  EXPECT_TRUE(r.success) << describe(r);
  ASSERT_EQ(r.shipments.size(), 1u);
  EXPECT_EQ(r.shipments[0].at("agv").get<int>(), 2);
}

TEST(DomainChallengesSlow, Blackout) {
  const auto r = run(order_path("blackout.yaml"));
  EXPECT_TRUE(r.success) << describe(r);
}

TEST(DomainChallengesSlow, TimeLimit) {
  const auto r = run(order_path("time_limit.yaml"));
  EXPECT_LE(r.sim_time, 91.0) << describe(r);
  // Three of the four gears are on the tray in pose when time runs out (seed 1): delivered, 6 of
  // 12 points; the fourth gear's 2 and the all-products bonus (4) are lost to the time limit.
  EXPECT_EQ(r.score, 6) << "what was on the tray was delivered: " << describe(r);
  EXPECT_EQ(r.lost_by_cause, (std::map<std::string, int>{{"out of time", 6}})) << describe(r);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(lost_mentions(r, "out of time")) << describe(r);
}

// The upside-down pulley is flipped: arm2 (the giver: it reaches bin 5, arm1's tray is beyond
// it) hands it over to arm1, whose cup takes it by its underside; placed so, it earns its pose
// point, which ARIAC's quaternion test gives only to a part that lies upside down (6 of 6; 5
// before the flip, the part upright). Without flips (--flip-tries 0) it is placed upright.
TEST(DomainChallengesSlow, Flipped) {
  const std::string trace = domain::testing::trace_path("flipped", 1);
  const auto r = run(order_path("flipped.yaml"), 1, trace);
  EXPECT_TRUE(r.success) << describe(r);
  EXPECT_EQ(r.max_score, 6);
  EXPECT_EQ(r.score, 6) << describe(r);
  ASSERT_EQ(r.shipments.size(), 1u);
  EXPECT_EQ(r.shipments[0].value("pose", 0), 2) << "both parts in pose, the pulley upside down";
  EXPECT_EQ(r.flip_tries, 1);
  bool flip = false, hand_over = false, touched = false, released = false;
  for (const auto& e : domain::testing::read_trace(trace)) {
    if (e.value("k", "") == "decision" && e.value("chosen", "") == "m_flip(2, 1)") flip = true;
    if (e.value("k", "") == "decision" && e.value("task", "") == "hand_over(2, 1)") hand_over = true;
    if (e.value("k", "") != "command_end" || e.value("status", "") != "done") continue;
    const std::string c = e.value("command", "");
    if (c.rfind("advance(1,", 0) == 0 && e["result"].at(1) == "touched") touched = true;
    if (touched && c == "suction(2, 0)") released = true;  // the giver lets go after the grip
  }
  EXPECT_TRUE(flip && hand_over) << "m_flip(2, 1) and its hand_over(2, 1) in the trace";
  EXPECT_TRUE(touched) << "arm1's cup advanced onto the part";
  EXPECT_TRUE(released) << "arm2 let go once arm1's cup touched it";

  RunOptions o;
  o.order = order_path("flipped.yaml");
  o.seed = 1;
  o.quiet = true;
  o.methods.flip_tries = 0;
  const auto upright = run_order(o);
  EXPECT_EQ(upright.score, 5) << describe(upright);
  EXPECT_TRUE(lost_mentions(upright, "placed upright (flipping not possible)")) << describe(upright);
  EXPECT_EQ(upright.lost_by_cause, (std::map<std::string, int>{{"flipping", 1}}))
      << describe(upright);
}

// ---- determinism and the trace ----

TEST(DomainDeterminismSlow, SameOrderEngineSeedSameResult) {
  const auto a = run(order_path("default.yaml"), 3);
  const auto b = run(order_path("default.yaml"), 3);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.sim_time, b.sim_time);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.retries, b.retries);
  EXPECT_EQ(a.failed_commands, b.failed_commands);
  EXPECT_EQ(a.lost, b.lost);
}

TEST(DomainTraceSlow, EveryDecisionCommandAndEventIsALine) {
  const auto dir = std::filesystem::temp_directory_path() / "raekit_domain_trace";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "trace.jsonl").string();
  const auto r = run(order_path("default.yaml"), 1, path);
  std::ifstream in(path);
  std::map<std::string, int> kinds, events;
  std::string line;
  int n = 0;
  double cost = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);  // every line is one JSON object
    ++n;
    const std::string k = j.at("k");
    ++kinds[k];
    if (k == "event") ++events[j.at("event").get<std::string>()];
    if (k == "command_end") cost += j.at("cost").get<double>();
  }
  EXPECT_GT(n, 20);
  EXPECT_GT(kinds["decision"], 0);
  EXPECT_EQ(kinds["command_start"], kinds["command_end"]);
  EXPECT_EQ(events["announcement"], 1);
  EXPECT_EQ(events["delivery"], 1);
  EXPECT_EQ(events["end"], 1);
  EXPECT_NEAR(cost, r.cost, 1e-6 * std::max(1.0, r.cost));
}
