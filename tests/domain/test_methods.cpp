// The operational models: applicability and parameters on hand-built beliefs, and whole
// refinements on a fake platform (no simulation).
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include <fmt/format.h>

#include "domain/fake_platform.hpp"
#include "domain/helpers.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/preconditions.hpp"
#include "raekit/domain/reach.hpp"
#include "raekit/domain/recoveries.hpp"
#include "raekit/domain/run.hpp"
#include "raekit/domain/trace.hpp"
#include "raekit/sim/footprint.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::at;
using raekit::domain::testing::FakeCellPlatform;
using raekit::domain::testing::in_bin;
using raekit::domain::testing::report;
namespace L = raekit::sim::layout;

namespace {

orders::Product product(const std::string& name, const std::string& type, double x, double y,
                        double yaw = 0.0, double roll = 0.0) {
  orders::Product p;
  p.name = name;
  p.type = type;
  p.pose.xyz = Eigen::Vector3d(x, y, 0);
  p.pose.rpy = Eigen::Vector3d(roll, 0, yaw);
  return p;
}

orders::Order order(const std::string& id, std::vector<orders::Product> products,
                    std::vector<std::string> dest = {"any"}) {
  orders::Order o;
  o.id = id;
  o.shipment_count = static_cast<int>(dest.size());
  o.destinations = std::move(dest);
  o.products = std::move(products);
  return o;
}

std::vector<std::string> names(const std::vector<acting::MethodInstance>& v) {
  std::vector<std::string> out;
  for (const auto& m : v) out.push_back(m.to_string());
  return out;
}

class Methods : public ::testing::Test {
 protected:
  acting::MethodLibrary lib = make_library();
  Belief b;
  std::vector<std::string> inst(const std::string& task, acting::Values args) {
    return names(lib.instances(acting::Task{task, std::move(args)}, b));
  }
};

}  // namespace

TEST(Reach, ArmsReachTheirSideOfTheCell) {
  const double top = L::kBinFloorZ + 0.02;
  EXPECT_TRUE(can_reach(2, {L::kBinX, L::kBinY[0], top}));
  EXPECT_FALSE(can_reach(1, {L::kBinX, L::kBinY[0], top}));
  EXPECT_TRUE(can_reach(1, {L::kBinX, L::kBinY[5], top}));
  EXPECT_FALSE(can_reach(2, {L::kBinX, L::kBinY[5], top}));
  for (int bin : {3, 4}) {
    EXPECT_TRUE(can_reach(1, {L::kBinX, L::kBinY[bin - 1], top})) << bin;
    EXPECT_TRUE(can_reach(2, {L::kBinX, L::kBinY[bin - 1], top})) << bin;
  }
  EXPECT_TRUE(can_reach(1, L::tray_origin(1) + Eigen::Vector3d(0, 0, 0.02)));
  EXPECT_FALSE(can_reach(2, L::tray_origin(1) + Eigen::Vector3d(0, 0, 0.02)));
  EXPECT_TRUE(can_reach(2, L::tray_origin(2) + Eigen::Vector3d(0, 0, 0.02)));
  EXPECT_FALSE(can_reach(1, L::tray_origin(2) + Eigen::Vector3d(0, 0, 0.02)));
  const BeltReach r1 = belt_reach(1), r2 = belt_reach(2);
  EXPECT_LT(r1.lo, r1.hi);
  EXPECT_LT(r2.lo, r2.hi);
  EXPECT_GT(r1.hi, r2.hi);
  // Within the rail span plus the lean of 0.35 m: not where the IK just reaches (arm2's IK
  // reaches y 1.15 on the belt, where its forearm touched the parts riding by).
  EXPECT_NEAR(r2.hi, L::kArmBaseY[1] + L::kRailTravel + 0.35, 0.051);
  EXPECT_NEAR(r1.lo, L::kArmBaseY[0] - L::kRailTravel - 0.35, 0.051);
  EXPECT_LE(r1.lo, L::kArmBaseY[0] - L::kRailTravel);  // the whole rail span, at least
  EXPECT_GE(r2.hi, L::kArmBaseY[1] + L::kRailTravel);
}

TEST_F(Methods, DirectWithTheArmThatReachesTheTray) {
  b.announce(order("o", {product("p0", "gear_part", 0, 0)}));
  b.kits[0].agv = 1;
  b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_EQ(inst("transfer", {"o", 0, 0}), std::vector<std::string>{"m_direct(1)"});
  b.kits[0].agv = 2;  // arm2's tray: arm2 reaches bin 5 too (the IK says so)
  EXPECT_EQ(inst("transfer", {"o", 0, 0}), std::vector<std::string>{"m_direct(2)"});
  b.remove_part(b.parts()[0].id);
  b.add_part("gear_part", in_bin(6), Where::Bin, 6);  // bin 6: arm1 only, so relay
  EXPECT_EQ(inst("transfer", {"o", 0, 0}), std::vector<std::string>{"m_relay(1, 2)"});
}

// Letting go right there is for bins and the floor: over a tray the part would lie in the slot
// whose place just failed and block it, so only m_clear (move away, then let go) and m_back_out
// (up first, then as m_clear) are left.
TEST_F(Methods, ReleaseHereNeverOverATray) {
  b.set_arm(1, true, {}, L::tray_origin(1) + Eigen::Vector3d(0.1, 0.1, 0.1));
  EXPECT_EQ(inst("clear_hands", {}), (std::vector<std::string>{"m_clear()", "m_back_out()"}));
  b.set_arm(1, true, {}, in_bin(5).xyz + Eigen::Vector3d(0, 0, 0.2));
  EXPECT_EQ(inst("clear_hands", {}),
            (std::vector<std::string>{"m_release_here()", "m_clear()", "m_back_out()"}));
  // Both arms gripping, one over a tray: not here either.
  b.set_arm(2, true, {}, L::tray_origin(2) + Eigen::Vector3d(-0.2, 0.3, 0.1));
  EXPECT_EQ(inst("clear_hands", {}), (std::vector<std::string>{"m_clear()", "m_back_out()"}));
  // Nothing held: m_clear alone (it does nothing).
  b.set_arm(1, false, {}, in_bin(5).xyz);
  b.set_arm(2, false, {}, in_bin(2).xyz);
  EXPECT_EQ(inst("clear_hands", {}), std::vector<std::string>{"m_clear()"});
}

// A belt grasp that no camera saw is off-centre by up to the cup radius, so the part lands that
// far off the hand-off spot (ARIAC-like uncertain_belt: 6 cm, and the relay failed with "hand-off
// part not found" when the search radius was 3 cm).
TEST_F(Methods, TheHandOffPartIsFoundOffTheSpot) {
  Eigen::Vector3d spot;
  ASSERT_TRUE(handoff_spot(b, "gear_part", &spot));
  const Pose far = in_bin(4, 0.2, 0.2);  // another gear in the bin, 0.28 m from the spot
  b.add_part("gear_part", far, Where::Bin, 4);
  EXPECT_EQ(handoff_part(b, spot, "gear_part"), 0);
  Pose landed;
  landed.xyz = spot + Eigen::Vector3d(0.045, -0.04, 0.0);
  b.add_part("disk_part", landed, Where::Bin, 4);
  EXPECT_EQ(handoff_part(b, spot, "gear_part"), 0) << "another type is not the hand-off part";
  landed.xyz = spot + Eigen::Vector3d(-0.04, 0.045, 0.0);
  const int id = b.add_part("gear_part", landed, Where::Bin, 4);
  EXPECT_EQ(handoff_part(b, spot, "gear_part"), id);
}

// The hand-off spot is the one with the widest gap to the believed parts. ARIAC qual_b_1's bins 3
// and 4 hold 2x2 grids of piston rods turned by -pi/4, centred 2.5 cm off the bin's centre:
// there a gear's spot is 0.141 m from the nearest rod's centre, "not free" to the earlier fixed
// 0.14 m radius once a believed pose was a millimetre off, and the gear's relay had no spot.
TEST_F(Methods, TheHandOffSpotHasTheWidestGap) {
  Eigen::Vector3d spot;
  ASSERT_TRUE(handoff_spot(b, "gear_part", &spot));
  EXPECT_NEAR((spot - in_bin(4).xyz).norm(), 0.0, 1e-9) << "empty bins: bin 4's centre";
  std::vector<sim::Placed> rods;
  for (int bin : {3, 4})
    for (double dx : {-0.15, 0.1})
      for (double dy : {-0.15, 0.1}) {
        const Pose p = in_bin(bin, dx - 0.003, dy + 0.002, -std::numbers::pi / 4);
        b.add_part("piston_rod_part", p, Where::Bin, bin);
        if (bin == 4)
          rods.push_back({sim::footprint("piston_rod_part"), p.xyz.x(), p.xyz.y(), p.rpy.z()});
      }
  auto gap = [&](const std::string& type, const Eigen::Vector3d& at) {
    double g = 1.0;
    for (const sim::Placed& r : rods)
      g = std::min(g, sim::clearance({sim::footprint(type), at.x(), at.y(), 0}, r));
    return g;
  };
  ASSERT_TRUE(handoff_spot(b, "gear_part", &spot));
  EXPECT_GE(gap("gear_part", spot), 0.05) << "a gear has room for 5 cm in bin 4";
  EXPECT_LT((spot - in_bin(4).xyz).head<2>().norm(), 0.1);
  // A pulley (0.1125 m in radius) overlaps two rods' ends near the grid's centre: the best spot
  // is the least overlap, within the 2.5 cm that is still picked.
  ASSERT_TRUE(handoff_spot(b, "pulley_part", &spot));
  const Eigen::Vector3d grid_centre = in_bin(4, -0.028, -0.023).xyz;
  EXPECT_LT((spot - grid_centre).head<2>().norm(), 0.06);
  EXPECT_GT(gap("pulley_part", spot), -0.025);
  for (double dx : {-0.02, 0.0, 0.02})
    for (double dy : {-0.02, 0.0, 0.02})
      EXPECT_LE(gap("pulley_part", grid_centre + Eigen::Vector3d(dx, dy, 0)),
                gap("pulley_part", spot) + 1e-9);
  // A gasket, turned any way, covers a disc of its half diagonal (0.106 m), and a grid of disks
  // every 10 cm leaves no room for anything.
  for (int bin : {3, 4})
    for (double dx : {-0.2, -0.1, 0.0, 0.1, 0.2})
      for (double dy : {-0.2, -0.1, 0.0, 0.1, 0.2})
        b.add_part("disk_part", in_bin(bin, dx, dy), Where::Bin, bin);
  EXPECT_FALSE(handoff_spot(b, "gear_part", nullptr));
}

TEST_F(Methods, RelayOnlyWhenTheTrayArmCannotFetchThePart) {
  b.announce(order("o", {product("p0", "gear_part", 0, 0)}));
  b.kits[0].agv = 1;
  b.add_part("gear_part", in_bin(1), Where::Bin, 1);  // arm2 only
  EXPECT_EQ(inst("transfer", {"o", 0, 0}), std::vector<std::string>{"m_relay(2, 1)"});
  b.add_part("gear_part", in_bin(4, 0.1), Where::Bin, 4);  // both arms: direct is possible too
  const auto v = inst("transfer", {"o", 0, 0});
  EXPECT_EQ(v, (std::vector<std::string>{"m_direct(1)", "m_relay(2, 1)"}));
  // No free hand-off spot in bins 3 and 4: no relay.
  for (int bin : {3, 4})
    for (double dx : {-0.2, -0.1, 0.0, 0.1, 0.2})
      for (double dy : {-0.2, -0.1, 0.0, 0.1, 0.2})
        b.add_part("disk_part", in_bin(bin, dx, dy), Where::Bin, bin);
  EXPECT_EQ(inst("transfer", {"o", 0, 0}), std::vector<std::string>{"m_direct(1)"});
}

// A stray lying upright on a tray (dropped there, or placed off its target) is the one part
// get_part takes while it is there; an upside-down one, or one whose pick was tried, is an
// ordinary candidate.
TEST_F(Methods, AStrayOnATrayIsTakenFirst) {
  const int bin = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  const int belt = b.add_part("gear_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  const Eigen::Vector3d t = L::tray_origin(1);
  const int stray = b.add_part("gear_part", at(t.x() + 0.1, t.y(), L::kTrayZ), Where::Tray, 1);
  EXPECT_TRUE(stray_to_take_first(b, 1, "gear_part", {}));
  EXPECT_EQ(inst("get_part", {1, "gear_part"}),
            std::vector<std::string>{fmt::format("m_from_tray({})", stray)});
  EXPECT_FALSE(stray_to_take_first(b, 1, "disk_part", {})) << "another type";
  b.find(stray)->pick_tries = 1;
  EXPECT_FALSE(stray_to_take_first(b, 1, "gear_part", {})) << "its pick was tried: maybe not pickable";
  b.find(stray)->pick_tries = 0;
  b.find(stray)->pose.rpy = Eigen::Vector3d(std::numbers::pi, 0, 0);
  EXPECT_FALSE(stray_to_take_first(b, 1, "gear_part", {}));
  EXPECT_EQ(inst("get_part", {1, "gear_part"}),
            (std::vector<std::string>{fmt::format("m_from_tray({})", stray),
                                      fmt::format("m_from_bin({})", bin),
                                      fmt::format("m_from_belt({})", belt)}));
}

TEST_F(Methods, OneGetPartInstancePerCandidate) {
  const int a = b.add_part("gear_part", in_bin(5, -0.1), Where::Bin, 5);
  const int c = b.add_part("gear_part", in_bin(6, 0.1), Where::Bin, 6);
  const int d = b.add_part("gear_part", in_bin(1), Where::Bin, 1);
  b.add_part("disk_part", in_bin(5, 0.1), Where::Bin, 5);
  const int f = b.add_part("gear_part", in_bin(5, 0.1, 0.1), Where::Bin, 5);
  b.find(f)->faulty = true;  // known faulty: never a candidate
  const int belt = b.add_part("gear_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  EXPECT_EQ(inst("get_part", {1, "gear_part"}),
            (std::vector<std::string>{fmt::format("m_from_bin({})", a),
                                      fmt::format("m_from_bin({})", c),
                                      fmt::format("m_from_belt({})", belt)}));
  const auto arm2 = inst("get_part", {2, "gear_part"});
  auto has = [&](const std::string& m) { return std::find(arm2.begin(), arm2.end(), m) != arm2.end(); };
  EXPECT_TRUE(has(fmt::format("m_from_bin({})", d))) << "bin 1";
  EXPECT_FALSE(has(fmt::format("m_from_bin({})", c))) << "bin 6 is out of arm2's reach";
  // Reserved parts are not candidates.
  b.find(a)->reserved = true;
  EXPECT_EQ(inst("get_part", {1, "gear_part"}).size(), 2u);
}

// No method turns a part over: a flipped target is filled like any other (upright).
TEST_F(Methods, FlippedTargetsAreFilledLikeAnyOther) {
  b.announce(order("o", {product("p0", "gear_part", 0, 0, 0, 3.14159)}));
  b.kits[0].agv = 1;
  b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_EQ(inst("fill_slot", {"o", 0, 0}), std::vector<std::string>{"m_fill()"});
}

TEST_F(Methods, NoPartWaitsThenGivesUp) {
  b.announce(order("o", {product("p0", "pulley_part", 0, 0)}));
  b.kits[0].agv = 1;
  EXPECT_EQ(inst("fill_slot", {"o", 0, 0}), std::vector<std::string>{"m_fill_wait()"});
  b.kits[0].slots[0].waited = true;
  EXPECT_EQ(inst("fill_slot", {"o", 0, 0}), std::vector<std::string>{"m_give_up()"});
  b.add_part("pulley_part", in_bin(5), Where::Bin, 5);
  EXPECT_EQ(inst("fill_slot", {"o", 0, 0}), std::vector<std::string>{"m_fill()"});
  // Four rejected (faulty) parts in a row: a good one may still come, so it keeps trying up to
  // the cap.
  const int cap = MethodOptions{}.max_attempts;
  ASSERT_GT(cap, 4);
  b.kits[0].slots[0].attempts = 4;
  b.kits[0].slots[0].transfers = 4;
  EXPECT_EQ(inst("fill_slot", {"o", 0, 0}), std::vector<std::string>{"m_fill()"});
  b.kits[0].slots[0].attempts = cap;
  b.kits[0].slots[0].transfers = cap;
  EXPECT_EQ(inst("fill_slot", {"o", 0, 0}), std::vector<std::string>{"m_give_up()"});
}

TEST_F(Methods, BuildKitFollowsTheDestinationRule) {
  b.announce(order("o", {product("p0", "gear_part", 0, 0)}, {"agv2", "any", "agv1"}));
  EXPECT_EQ(inst("build_kit", {"o", 0}), std::vector<std::string>{"m_on_agv(2)"});
  EXPECT_EQ(inst("build_kit", {"o", 1}), (std::vector<std::string>{"m_on_agv(1)", "m_on_agv(2)"}));
  EXPECT_EQ(inst("build_kit", {"o", 2}), std::vector<std::string>{"m_on_agv(1)"});
  b.kits[0].agv = 2;  // shipment 0 is being built on agv2
  EXPECT_EQ(inst("build_kit", {"o", 1}), std::vector<std::string>{"m_on_agv(1)"});
}

TEST_F(Methods, QualityCheckIsDeferredDuringBlackout) {
  b.announce(order("o", {product("p0", "gear_part", 0, 0)}));
  b.kits[0].agv = 1;
  EXPECT_EQ(inst("check_part", {"o", 0, 0}), std::vector<std::string>{"m_qc_sense()"});
  b.set_blackout(true);
  EXPECT_EQ(inst("check_part", {"o", 0, 0}), std::vector<std::string>{"m_qc_deferred()"});
}

namespace {

/// Runs fulfil_order(id) on the fake platform until idle.
struct FakeRun {
  acting::MethodLibrary lib = make_library();
  Belief b;
  FakeCellPlatform platform{b};
  acting::FirstSelector first;
  acting::TraceRecorder trace;
  JsonlTrace jsonl{"", [] { return 0.0; }};  // disabled: the counter's events go nowhere
  RecoveryCounter recoveries{jsonl};
  void run(const std::string& id, std::size_t max_steps = 5000) {
    acting::Engine engine(lib, platform, first, b);
    engine.add_listener(trace);
    engine.add_listener(recoveries);
    const acting::StackId root = engine.post_task(acting::Task{"fulfil_order", {id}});
    for (std::size_t i = 0; i < max_steps && engine.step(); ++i) b.set_time(b.time() + 0.1);
    ASSERT_TRUE(engine.idle()) << "did not finish";
    // Kits on both AGVs are built in stacks of their own (concurrent build_kit): their outcomes
    // come first, the order's last.
    ASSERT_TRUE(engine.outcome(root));
    success = engine.outcome(root)->success;
    reason = engine.outcome(root)->reason;
    stacks = engine.outcomes().size();
  }
  std::size_t stacks = 0;
  /// Runs `task` alone (not an order) until idle; its one outcome lands in success/reason.
  void run_task(const acting::Task& task, std::size_t max_steps = 500) {
    acting::Engine engine(lib, platform, first, b);
    engine.add_listener(trace);
    engine.add_listener(recoveries);
    engine.post_task(task);
    for (std::size_t i = 0; i < max_steps && engine.step(); ++i) b.set_time(b.time() + 0.1);
    ASSERT_TRUE(engine.idle()) << "did not finish";
    ASSERT_EQ(engine.outcomes().size(), 1u);
    success = engine.outcomes()[0].success;
    reason = engine.outcomes()[0].reason;
  }
  bool success = false;
  std::string reason;
};

const acting::Task kGetGear1{"get_part", {1, std::string("gear_part")}};

}  // namespace

TEST(MethodsOnFakePlatform, FulfilsAnOrderFromTheBins) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.1, 0.5),
                           product("p1", "piston_rod_part", -0.1, -0.1)}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.b.add_part("piston_rod_part", in_bin(4), Where::Bin, 4);
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  const Kit& k = r.b.kits[0];
  EXPECT_TRUE(k.delivered);
  EXPECT_EQ(k.agv, 1) << "FirstSelector takes agv1 for 'any'";
  for (const auto& s : k.slots) EXPECT_EQ(s.state, SlotState::Placed);
  EXPECT_EQ(r.platform.deliveries, 1);
  ASSERT_EQ(r.b.deliveries.size(), 1u);
  EXPECT_EQ(r.b.deliveries[0].agv, 1);
  EXPECT_EQ(r.b.completed, std::vector<std::string>{"o"});
  // The gear was placed at its target with the target's yaw.
  const Eigen::Vector3d t = L::tray_origin(1) + Eigen::Vector3d(0.1, 0.1, 0);
  const std::string place =
      fmt::format("move_above(1, {}, {}, ", t.x(), t.y());
  EXPECT_TRUE(std::any_of(r.platform.started.begin(), r.platform.started.end(),
                          [&](const std::string& s) { return s.rfind(place, 0) == 0; }));
}

TEST(MethodsOnFakePlatform, FaultyPartIsThrownAwayAndReplaced) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.0, 0.0)}));
  r.b.add_part("gear_part", in_bin(5, -0.1), Where::Bin, 5);
  r.b.add_part("gear_part", in_bin(5, 0.1), Where::Bin, 5);
  bool flagged = false;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "sense" && !flagged) {
      flagged = true;
      r.b.observe({report("quality_control_sensor_1", r.b.time(),
                          {{"", at(L::kAgvX, L::kAgvY[0], L::kTrayZ)}})});
    }
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(flagged);
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Placed);
  EXPECT_EQ(r.b.kits[0].slots[0].attempts, 2);
  EXPECT_FALSE(r.trace.grep("decision discard").empty());
  EXPECT_FALSE(r.trace.grep("part thrown away").empty());
}

// The tray's quality sensor sees a faulty part in the cup above the tray: it is thrown away from
// there, not placed, checked, picked up again and thrown.
TEST(MethodsOnFakePlatform, AFaultyPartSeenUnderTheCupIsThrownAwayBeforeItIsPlaced) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.0, 0.0)}));
  const int first = r.b.add_part("gear_part", in_bin(5, -0.1), Where::Bin, 5);
  r.b.add_part("gear_part", in_bin(5, 0.1), Where::Bin, 5);
  bool flagged = false;
  int thrown = 0;
  r.platform.on_done = [&](const acting::Command& c) {
    const ArmBelief& a = r.b.arm(1);
    const bool over_tray = std::abs(a.tcp.x() - L::kAgvX) < 0.4 &&
                           std::abs(a.tcp.y() - L::kAgvY[0]) < 0.4;
    if (c.name == "move_above" && a.gripping && a.held == first && over_tray && !flagged) {
      flagged = true;
      r.b.observe({report("quality_control_sensor_1", r.b.time(),
                          {{"", at(a.tcp.x(), a.tcp.y(), a.tcp.z() - 0.05)}})});
      thrown = a.held;
    }
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  ASSERT_TRUE(flagged);
  EXPECT_EQ(r.b.find(thrown), nullptr) << "the faulty gear is forgotten (thrown away)";
  const Slot& sl = r.b.kits[0].slots[0];
  EXPECT_EQ(sl.state, SlotState::Placed);
  EXPECT_NE(sl.part, thrown);
  EXPECT_EQ(sl.attempts, 2) << "the thrown part counts as an attempt, as a part rejected by QC";
  EXPECT_EQ(sl.failures, 0) << "not as a failed transfer";
  EXPECT_FALSE(r.trace.grep("faulty part thrown away").empty());
  EXPECT_TRUE(r.trace.grep("decision discard").empty()) << "nothing to pick from the tray";
}

// Placed during a blackout, the parts wait for their checks; when the sensors come back, a check
// that finds a faulty part is followed by its replacement and the other checks, all before the
// delivery (the kit was delivered after that one check, its slot empty: generated trial 1).
TEST(MethodsOnFakePlatform, FaultyPartFoundAfterABlackoutIsReplacedBeforeTheDelivery) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0),
                           product("p1", "gear_part", -0.1, 0.0)}));
  for (double dy : {-0.1, 0.0, 0.1}) r.b.add_part("gear_part", in_bin(5, dy), Where::Bin, 5);
  r.b.set_blackout(true);
  bool flagged = false;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "wait" && r.b.blackout()) r.b.set_blackout(false);  // the sensors are back
    if (c.name == "sense" && !flagged) {
      flagged = true;  // slot 0's part is faulty
      r.b.observe({report("quality_control_sensor_1", r.b.time(),
                          {{"", at(L::kAgvX + 0.1, L::kAgvY[0], L::kTrayZ)}})});
    }
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(flagged);
  const Kit& k = r.b.kits[0];
  EXPECT_TRUE(k.delivered);
  EXPECT_EQ(r.platform.deliveries, 1);
  for (const auto& sl : k.slots) {
    EXPECT_EQ(sl.state, SlotState::Placed);
    EXPECT_TRUE(sl.checked);
  }
  EXPECT_EQ(k.slots[0].attempts, 2) << "the faulty part was replaced";
  EXPECT_FALSE(r.trace.grep("decision discard").empty());
  for (const auto& n : r.b.notes) EXPECT_EQ(n.find("not quality-checked"), std::string::npos) << n;
}

// A wait that ends because a part came is spent: the slot may wait again later (a belt part
// missed, a transfer failed) instead of being given up while parts still come.
TEST(MethodsOnFakePlatform, AWaitThatEndsWithAPartDoesNotForbidTheNext) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.0, 0.0)}));
  bool added = false;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "wait" && !added) {
      added = true;  // the part the slot waited for shows up
      r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
    }
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(added);
  const Slot& sl = r.b.kits[0].slots[0];
  EXPECT_EQ(sl.state, SlotState::Placed);
  EXPECT_FALSE(sl.waited) << "the wait produced its part";
  EXPECT_FALSE(r.trace.grep("slot.waited := false (a part came)").empty());
}

TEST(MethodsOnFakePlatform, DroppedPartIsRecoveredWithAnotherPart) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.0, 0.0)}));
  r.b.add_part("gear_part", in_bin(5, -0.1), Where::Bin, 5);
  r.b.add_part("gear_part", in_bin(5, 0.1), Where::Bin, 5);
  r.platform.drop_next_move();  // the first transit towards the tray loses the part
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.b.arm(1).drops, 1);
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Placed);
  EXPECT_FALSE(r.trace.grep("dropped in transit").empty());
  // The recoveries by kind (the result JSON's): place_part's drop recovery, chosen in Retry
  // (recover_part's m_fetch_another then is a first choice: the dropped part is not seen).
  EXPECT_EQ(r.recoveries.counts(), (std::map<std::string, int>{{"retry m_recover", 1}}));
}

// Issue 18: a part lost in transit lies where it fell (here on the tray) and is the only one of
// its type; the recovery re-picks it. The vacuum grips again only after suction was switched off,
// so the failed place must switch it off (it did not: every re-pick touched the part and got
// "no grip", and the slot was lost).
TEST(MethodsOnFakePlatform, APartDroppedInTransitIsRepickedWhereItFell) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.0, 0.0)}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.platform.drop_next_move();
  int fallen = 0;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "wait" && !fallen) {  // m_recover lets it land; the cameras see it
      const Eigen::Vector3d at_drop = r.b.arm(1).drop_at;
      fallen = r.b.add_part("gear_part", at(at_drop.x(), at_drop.y() + 0.04, L::kTrayZ),
                            Where::Tray, 1);
    }
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  ASSERT_NE(fallen, 0) << "the recovery waited for the part to land";
  EXPECT_EQ(r.b.arm(1).drops, 1);
  EXPECT_TRUE(r.trace.grep("no grip").empty()) << "the re-pick gripped at once";
  ASSERT_FALSE(r.trace.grep("m_repick_dropped(" + std::to_string(fallen) + ")").empty());
  const Slot& sl = r.b.kits[0].slots[0];
  EXPECT_EQ(sl.state, SlotState::Placed);
  EXPECT_EQ(sl.part, fallen);
}

TEST(MethodsOnFakePlatform, NotEnoughPartsDeliversWhatItHas) {
  FakeRun r;
  MethodOptions o;
  o.wait_for_part = 2.0;
  r.lib = make_library(o);
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0),
                           product("p1", "gear_part", -0.1, 0.0)}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(r.b.kits[0].delivered);
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Placed);
  EXPECT_EQ(r.b.kits[0].slots[1].state, SlotState::Lost);
  ASSERT_EQ(r.b.notes.size(), 1u);
  EXPECT_NE(r.b.notes[0].find("no good part"), std::string::npos) << r.b.notes[0];
}

// A flip whose first hand-over is refused (the advance stopped) is made in another turn: the
// receiver starts its first hand-over from home, and in Retry lets go and withdraws from the
// part before the giver presents it again (it is still at the hand-over: the giver's pose would
// be in collision with it), not home (a transit past the giver).
TEST(MethodsOnFakePlatform, ARefusedHandOverIsMadeInAnotherTurn) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "pulley_part", 0.1, 0.0, 0, 3.14159)}));
  r.b.add_part("pulley_part", in_bin(4), Where::Bin, 4);
  r.platform.fail_next("advance", 1, "advance: unexpected contact: arm2_link4 touches pulley");
  r.run("o");
  // The fake platform has no joints, so where the part sits under the receiver's cup after the
  // hand-over is not modelled here (ExecHandOverSlow and DomainChallengesSlow.Flipped check it
  // in the physics): this test follows the commands.
  EXPECT_TRUE(r.success) << r.reason;
  const auto& cmds = r.platform.started;
  auto first = [&](const std::string& prefix, std::size_t from = 0) {
    for (std::size_t i = from; i < cmds.size(); ++i)
      if (cmds[i].rfind(prefix, 0) == 0) return i;
    return cmds.size();
  };
  const std::size_t adv = first("advance(");
  ASSERT_LT(adv, cmds.size());
  const std::string receiver = cmds[adv].substr(8, 1);
  const std::size_t stand_off = first("move_tool(" + receiver);
  const std::size_t home = first("move_home(" + receiver);
  EXPECT_LT(home, stand_off) << "from home to its first stand-off";
  const std::size_t withdraw = first("withdraw(" + receiver, adv);
  const std::size_t again = first("advance(", adv + 1);
  ASSERT_LT(again, cmds.size()) << "a second hand-over";
  EXPECT_LT(withdraw, again);
  EXPECT_EQ(cmds[withdraw], "withdraw(" + receiver + ", 0.3)");
  EXPECT_EQ(first("move_home(" + receiver, adv), first("move_home(" + receiver, again))
      << "not home between the two";
  const std::string giver = receiver == "1" ? "2" : "1";
  EXPECT_LT(first("withdraw(" + giver + ", 0.3)", again), cmds.size())
      << "the second hand-over went through: the giver let go and withdrew";
  const auto turns = r.trace.grep("m_hand_over(");
  ASSERT_FALSE(turns.empty());
  EXPECT_NE(turns.front().find("m_hand_over(0)"), std::string::npos) << "unturned first";
}

// A flipped target keeps its presence point and the bonus when its part lies upright (ARIAC's
// scorer loses only the pose point): a gear, too thin for the two cups of a hand-over, is placed
// so, and the kit's end says why.
TEST(MethodsOnFakePlatform, FlippedProductIsPlacedUprightAndNoted) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0, 0, 3.14159),
                           product("p1", "gear_part", -0.1, 0.0)}));
  r.b.add_part("gear_part", in_bin(5, 0.1), Where::Bin, 5);
  r.b.add_part("gear_part", in_bin(5, -0.1), Where::Bin, 5);
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(r.b.kits[0].delivered);
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Placed);
  EXPECT_EQ(r.b.kits[0].slots[1].state, SlotState::Placed);
  ASSERT_EQ(r.b.notes.size(), 1u);
  EXPECT_EQ(r.b.notes[0], "o shipment 0 p0 (gear_part): placed upright (flipping not possible)");
}

// A failed place can leave the held part touching the tray; then every plan from there is
// refused ("start in collision"). clear_hands backs out straight up (a Cartesian line) and then
// throws the part away as usual, instead of failing (and with it the whole order).
TEST(MethodsOnFakePlatform, ClearHandsBacksOutWhenThePlanIsRefused) {
  FakeRun r;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.run_task(kGetGear1);
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_TRUE(r.b.arm(1).gripping);
  r.b.set_arm(1, true, {}, L::tray_origin(1) + Eigen::Vector3d(0.1, 0.0, 0.05));
  r.platform.fail_next("move_above");
  const std::size_t before = r.platform.started.size();
  r.run_task(acting::Task{"clear_hands", {}});
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_FALSE(r.trace.grep("m_back_out()").empty());
  const std::vector<std::string> tail(r.platform.started.begin() + before, r.platform.started.end());
  ASSERT_EQ(tail.size(), 4u);
  EXPECT_EQ(tail[0].rfind("move_above(1, ", 0), 0u) << "m_clear's plan, refused";
  EXPECT_EQ(tail[1], fmt::format("retreat(1, {})", MethodOptions{}.tray_lift)) << "up at the tray";
  EXPECT_EQ(tail[2].rfind("move_above(1, ", 0), 0u) << "then over the discard area";
  EXPECT_EQ(tail[3], "suction(1, 0)");
  EXPECT_FALSE(r.b.arm(1).gripping);
}

// ARIAC 2019 restarts an updated order's clock: a shipment submitted before the update counts
// for nothing, so the update's kit is built again. Under 2017/2018 rules it stays delivered.
TEST(MethodsOnFakePlatform, AnUpdateAfterADeliveryBuildsTheKitAgain) {
  for (const bool restart : {true, false}) {
    BeliefOptions bo;
    bo.updates_restart_orders = restart;
    Belief b(bo);
    b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0)}));
    b.kits[0].agv = 1;
    b.deliveries.push_back(DeliveryRecord{"o", "o", 0, 1, 20.0});
    b.kits[0].delivered = b.kits[0].finished = true;
    orders::Order u = order("o_update_0", {product("p0", "gear_part", -0.1, 0.0)});
    u.replaces = "o";
    b.announce(u);
    const Kit* k = b.kit("o_update_0", 0);
    ASSERT_NE(k, nullptr);
    EXPECT_EQ(k->delivered, !restart) << "restart " << restart;
    EXPECT_EQ(k->finished, !restart) << "restart " << restart;
  }
}

TEST(MethodsOnFakePlatform, UpdateReworksTheTray) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0),
                           product("p1", "gear_part", -0.1, 0.0)}));
  // The original was half built on agv1: one gear at p0's target, one at p1's.
  r.b.kits[0].agv = 1;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d t = slot_target(r.b.kits[0], k);
    const int id = r.b.add_part("gear_part", at(t.x(), t.y(), t.z()), Where::Tray, 1);
    r.b.kits[0].slots[k].state = SlotState::Placed;
    r.b.kits[0].slots[k].part = id;
  }
  r.b.add_part("piston_rod_part", in_bin(5), Where::Bin, 5);
  // The update keeps p0 and wants a piston rod instead of the second gear.
  orders::Order u = order("o_update_0", {product("p0", "gear_part", 0.1, 0.0),
                                         product("p2", "piston_rod_part", -0.1, 0.1)});
  u.replaces = "o";
  r.b.announce(u);
  r.run("o_update_0");
  EXPECT_TRUE(r.success) << r.reason;
  const Kit* k = r.b.kit("o", 0);
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->order, "o_update_0");
  EXPECT_TRUE(k->delivered);
  EXPECT_EQ(k->slots[0].attempts, 0) << "the gear already in place is kept";
  EXPECT_EQ(k->slots[1].state, SlotState::Placed);
  EXPECT_EQ(r.trace.grep("decision discard").size(), 1u) << "the unwanted gear is removed";
}

TEST(MethodOptions, Validate) {
  MethodOptions o;
  o.max_attempts = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_THROW(make_library(o), std::invalid_argument);
}

// A belt part already past the intercept when the cup gets there: suction off and up before
// failing. The cup hovers 1.5 cm above the belt, and the retry's first motion (arm1 from the
// belt towards bin 3, downstream) ran into the part just missed (uncertain_belt.yaml, rollouts
// of seed 3: "unexpected contact: arm1_link6 touches gear_part_4").
TEST(MethodsOnFakePlatform, AMissedBeltPartIsLeftFromAbove) {
  FakeRun r;
  const int belt = r.b.add_part("gear_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  // The move to the intercept takes 30 s: the part is far past it when the cup arrives.
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "move_above") r.b.set_time(r.b.time() + 30.0);
  };
  r.run_task(kGetGear1);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("belt part missed"), std::string::npos) << r.reason;
  ASSERT_FALSE(r.trace.grep(fmt::format("m_from_belt({})", belt)).empty());
  // After the move to the intercept and suction on: suction off, then up, and nothing else.
  const auto& s = r.platform.started;
  ASSERT_GE(s.size(), 4u);
  EXPECT_EQ(s[s.size() - 2], "suction(1, 0)");
  EXPECT_EQ(s.back().rfind("retreat(1, ", 0), 0u) << s.back();
  EXPECT_EQ(s[s.size() - 3], "suction(1, 1)");
}

namespace {
/// Two gears seen on the belt (arrivals at 7 and 19 s, so the prior expects one at 31 s, sd 3 s),
/// both since gone from the belief; the belief's time `now`.
void two_belt_gears_seen(Belief& b, double now) {
  for (double t : {10.0, 22.0}) {
    b.set_time(t);
    b.observe({raekit::domain::testing::report(
        "logical_camera_belt", t, {{"gear_part", at(L::kBeltX, 3.4, L::kBeltTopZ)}})});
  }
  std::vector<int> gone;
  for (const BeliefPart& p : b.parts())
    if (p.where == Where::Belt) gone.push_back(p.id);
  for (int id : gone) b.remove_part(id);
  b.set_time(now);
}
}  // namespace

TEST_F(Methods, AwaitBeltWhenThePriorExpectsOneAndNoneIsInReach) {
  const int bin = b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  EXPECT_EQ(inst("get_part", {1, "gear_part"}),
            std::vector<std::string>{fmt::format("m_from_bin({})", bin)})
      << "nothing seen on the belt: no prior";
  two_belt_gears_seen(b, 27.0);
  ASSERT_EQ(b.belt_sightings().size(), 2u);
  EXPECT_EQ(inst("get_part", {1, "gear_part"}),
            (std::vector<std::string>{"m_await_belt()", fmt::format("m_from_bin({})", bin)}));
  EXPECT_TRUE(inst("get_part", {1, "disk_part"}).empty()) << "no disks on the belt";
  // One on the belt in reach: m_from_belt, not waiting.
  const int belt = b.add_part("gear_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  EXPECT_EQ(inst("get_part", {1, "gear_part"}),
            (std::vector<std::string>{fmt::format("m_from_bin({})", bin),
                                      fmt::format("m_from_belt({})", belt)}));
  b.remove_part(belt);
  // Expected later than await_belt_within: not worth waiting for.
  MethodOptions o;
  o.await_belt_within = 2.0;
  const acting::MethodLibrary impatient = make_library(o);
  EXPECT_EQ(names(impatient.instances(acting::Task{"get_part", {1, "gear_part"}}, b)),
            std::vector<std::string>{fmt::format("m_from_bin({})", bin)});
}

// It waits until the belt camera shows a gear coming, then catches that one.
TEST(MethodsOnFakePlatform, AwaitBeltWaitsThenCatchesTheNextGear) {
  FakeRun r;
  two_belt_gears_seen(r.b, 27.0);
  int waits = 0, belt = 0;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.to_string() == "wait(0.5)" && ++waits == 3)
      belt = r.b.add_part("gear_part", at(L::kBeltX, 3.3, L::kBeltTopZ), Where::Belt);
  };
  r.run_task(kGetGear1);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(waits, 3);
  ASSERT_NE(belt, 0);
  EXPECT_EQ(r.b.arm(1).held, belt);
  EXPECT_FALSE(r.trace.grep("m_await_belt()").empty());
  EXPECT_FALSE(r.trace.grep("m_pick_belt()").empty());
}

// No gear comes within await_belt_max: it fails (and RAE retries another method).
TEST(MethodsOnFakePlatform, AwaitBeltGivesUpWhenNothingComes) {
  FakeRun r;
  two_belt_gears_seen(r.b, 27.0);
  int waits = 0;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "wait") r.b.set_time(r.b.time() + 0.5), ++waits;
  };
  r.run_task(kGetGear1, 5000);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("no belt part came"), std::string::npos) << r.reason;
  EXPECT_GT(waits, 10);
}

// A World delivery belongs to the latest record on its AGV at or before it: a record whose
// deliver command failed at its start (nothing was delivered) shifts no credit to later orders.
TEST(MatchDeliveries, AFailedDeliverySupersededByTheNextRecord) {
  const std::vector<DeliveryRecord> records = {
      {"o", "o", 0, 1, 10.0},    // failed at its start: agv1 was away
      {"o", "o", 1, 2, 12.0},    // delivered on agv2 at 12
      {"o", "o", 0, 1, 30.0},    // the retry: delivered on agv1 at 30
      {"p", "p", 0, 1, 80.0},    // delivered on agv1 at 80
      {"p", "p", 1, 2, 90.0}};   // failed; nothing after it
  const auto m = match_deliveries(records, {{2, 12.0}, {1, 30.0}, {1, 80.0}, {1, 95.0}});
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], &records[1]);
  EXPECT_EQ(m[1], &records[2]) << "not the failed record of 10 s";
  EXPECT_EQ(m[2], &records[3]);
  EXPECT_EQ(m[3], nullptr) << "a delivery with no record of its own matches none";
}

// An unwanted part on the tray that gives no grip: every arm that reaches it tries to throw it
// away, then it is left there (noted) and the kit goes on and is delivered. Before, the failed
// discard failed build_kit and with it the whole order (a generated trial lost 18 of 18 so).
TEST(MethodsOnFakePlatform, APartThatCannotBeDiscardedIsLeftAndTheKitDelivered) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0)}));
  r.b.kits[0].agv = 1;
  const Eigen::Vector3d t = L::tray_origin(1) + Eigen::Vector3d(-0.1, 0.1, 0.0);
  const int stray = r.b.add_part("disk_part", at(t.x(), t.y(), t.z()), Where::Tray, 1);
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.platform.no_grip_next(1);
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(r.b.kits[0].delivered);
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Placed);
  EXPECT_FALSE(r.trace.grep("m_leave_on_tray()").empty());
  bool noted = false;
  for (const auto& n : r.b.notes)
    noted |= n == fmt::format("agv1: could not remove disk_part (part {}) from the tray; left there",
                              stray);
  EXPECT_TRUE(noted);
}

namespace {

/// Order o (a gear, its kit on agv1, a gear in bin 5) with a disk on agv1's tray that it does
/// not want, and order p (a disk, for agv2) that does; the disk's belief id.
int unwanted_disk_on_agv1(FakeRun& r) {
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0)}));
  r.b.announce(order("p", {product("p0", "disk_part", 0.1, 0.0)}, {"agv2"}));
  r.b.kits[0].agv = 1;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  const Eigen::Vector3d t = L::tray_origin(1) + Eigen::Vector3d(-0.1, 0.1, 0.0);
  return r.b.add_part("disk_part", at(t.x(), t.y(), t.z()), Where::Tray, 1);
}

}  // namespace

// A part to discard from a tray that another kit wants, when the bins have none of its type,
// goes into a bin instead of away (m_put_back): the kit that wants it takes it from there.
TEST(MethodsOnFakePlatform, AnUnwantedPartAnotherKitWantsIsPutIntoABin) {
  FakeRun r;
  const int disk = unwanted_disk_on_agv1(r);
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_FALSE(r.trace.grep("m_put_back(1)").empty());
  EXPECT_TRUE(r.trace.grep("m_throw_away").empty()) << "not applicable while put back is";
  const BeliefPart* p = r.b.find(disk);
  ASSERT_NE(p, nullptr) << "the disk is still believed";
  EXPECT_EQ(p->where, Where::Bin);
  EXPECT_GE(p->bin, 3) << "a bin on arm1's side";
  EXPECT_TRUE(r.b.kits[0].delivered);
}

// A bin spot the arm cannot reach above with the part (the platform's IK finds every solution in
// collision) is remembered and another chosen: the part still goes into a bin, not away
// (gen_ariac2019-finals_23: a disk the priority order needed was thrown away so).
TEST(MethodsOnFakePlatform, AnUnreachableBinSpotIsSkippedAndThePartPutBackElsewhere) {
  FakeRun r;
  const int disk = unwanted_disk_on_agv1(r);
  std::optional<Eigen::Vector2d> refused;
  r.platform.refuse = [&](const acting::Command& c) -> std::string {
    if (c.name != "move_above" || r.b.arm(1).held != disk || refused) return "";
    const Eigen::Vector2d xy(c.args[1].as_double(), c.args[2].as_double());
    if (std::abs(xy.x() - L::kBinX) > L::kBinSize / 2 || c.args[3].as_double() > 1.0)
      return "";  // not above a bin spot
    refused = xy;
    return "unreachable: all 52 IK solutions in collision";
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  ASSERT_TRUE(refused.has_value()) << "the put-back aimed at a bin spot first";
  EXPECT_FALSE(r.trace.grep("another target (the last unreachable)").empty());
  EXPECT_TRUE(r.trace.grep("m_throw_away").empty());
  const BeliefPart* p = r.b.find(disk);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->where, Where::Bin);
  EXPECT_GE((p->pose.xyz.head<2>() - *refused).norm(), 0.06) << "not at or by the refused spot";
  ASSERT_EQ(r.b.arm(1).unreachable_spots.size(), 1u);
  EXPECT_LT((r.b.arm(1).unreachable_spots[0].head<2>() - *refused).norm(), 1e-9);
}

// Every spot refused: the put-back fails after kRetargets more tries (and the part goes away).
TEST(MethodsOnFakePlatform, APutBackTriesAFewSpotsOnly) {
  FakeRun r;
  const int disk = unwanted_disk_on_agv1(r);
  int refusals = 0;
  r.platform.refuse = [&](const acting::Command& c) -> std::string {
    if (c.name != "move_above" || r.b.arm(1).held != disk) return "";
    // Above a bin spot (the discard area's transit passes higher).
    if (std::abs(c.args[1].as_double() - L::kBinX) > L::kBinSize / 2 || c.args[3].as_double() > 1.0)
      return "";
    ++refusals;
    return "unreachable: all 52 IK solutions in collision";
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(refusals, 1 + 3) << "the first spot and kRetargets (3) others";
  EXPECT_FALSE(r.trace.grep("m_throw_away(1)").empty());
  EXPECT_EQ(r.b.find(disk), nullptr) << "thrown away";
}

// The same part with a disk in a bin already: thrown away (the quicker), as before.
TEST(MethodsOnFakePlatform, AnUnwantedPartIsThrownAwayWhenTheBinsHoldEnoughOfItsType) {
  FakeRun r;
  unwanted_disk_on_agv1(r);
  r.b.add_part("disk_part", in_bin(2), Where::Bin, 2);
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(r.trace.grep("m_put_back").empty());
  EXPECT_FALSE(r.trace.grep("m_throw_away(1)").empty());
}

// A paused kit that leaves (nothing left to do) first puts the part the priority order needs and
// cannot get otherwise into a bin; its slot is lost, noted, and the kit delivered without it.
TEST(MethodsOnFakePlatform, ALeavingPausedKitPutsThePartThePriorityOrderNeedsIntoABin) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0), product("p1", "disk_part", -0.1, 0.0)},
                     {"agv1"}));
  r.b.announce(order("p", {product("p0", "gear_part", 0.1, 0.0)}, {"agv2"}));
  r.b.kits[0].agv = 1;
  const Eigen::Vector3d t = L::tray_origin(1) + Eigen::Vector3d(0.1, 0.0, 0.0);
  const int gear = r.b.add_part("gear_part", at(t.x(), t.y(), t.z()), Where::Tray, 1);
  r.b.find(gear)->ours = true;
  Slot& sl = r.b.kits[0].slots[0];
  sl.state = SlotState::Placed;
  sl.part = gear;
  sl.checked = true;
  r.b.add_part("disk_part", in_bin(5), Where::Bin, 5);
  // p is announced while o's disk is on its way: o pauses after that slot, with nothing left.
  r.platform.on_done = [&](const acting::Command&) { r.b.paused = {"o"}; };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_FALSE(r.trace.grep("m_put_back(1)").empty());
  const BeliefPart* p = r.b.find(gear);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->where, Where::Bin);
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Lost);
  EXPECT_NE(r.b.kits[0].slots[0].reason.find("put into a bin for p shipment 0"),
            std::string::npos)
      << r.b.kits[0].slots[0].reason;
  EXPECT_EQ(r.b.kits[0].slots[1].state, SlotState::Placed) << "the disk stays";
  EXPECT_TRUE(r.b.kits[0].delivered) << "then it leaves with the disk";
  EXPECT_EQ(r.b.kits[1].slots[0].state, SlotState::Pending) << "p's own build comes later";
}

// A priority order's first kit may go only on the AGV a paused kit holds; its second kit's AGV
// is free: that one is built meanwhile (before: fulfil_order waited for the first kit's AGV).
TEST(MethodsOnFakePlatform, AKitWhoseAgvIsFreeIsBuiltWhileTheOrdersFirstWaits) {
  FakeRun r;
  r.b.announce(order("paused", {product("p0", "gear_part", 0.1, 0.0)}, {"agv2"}));
  r.b.kits[0].agv = 2;
  r.b.paused = {"paused"};
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.0)}, {"agv2", "agv1"}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);  // for agv1, by arm1
  r.b.add_part("gear_part", in_bin(2), Where::Bin, 2);  // for agv2, by arm2
  r.platform.on_done = [&](const acting::Command& c) {
    // The paused kit leaves once o's second kit is delivered: agv2 is free again.
    if (c.name == "wait" && r.b.kits[2].delivered) r.b.kits[0].delivered = true;
  };
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(r.b.kits[2].delivered) << "o's shipment 1 on agv1";
  EXPECT_TRUE(r.b.kits[1].delivered) << "o's shipment 0 on agv2, once free";
}

// Issue 19: the kits of an order on both AGVs are built at once, each by the arm on its side,
// and every arm claim is released at the end.
TEST(MethodsOnFakePlatform, KitsOnBothAgvsAreBuiltAtOnceByTheirArms) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.1)}, {"agv1", "agv2"}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);  // arm1's side
  r.b.add_part("gear_part", in_bin(2), Where::Bin, 2);  // arm2's side
  r.run("o");
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.stacks, 3u) << "fulfil_order and a stack per kit";
  EXPECT_EQ(r.trace.grep("spawn").size(), 2u);
  EXPECT_TRUE(r.b.kits[0].delivered);
  EXPECT_TRUE(r.b.kits[1].delivered);
  EXPECT_EQ(r.platform.deliveries, 2);
  // Interleaved: arm2's first motion starts before arm1's part is released on agv1.
  const auto& st = r.platform.started;
  auto first = [&](const std::string& prefix) {
    for (std::size_t i = 0; i < st.size(); ++i)
      if (st[i].rfind(prefix, 0) == 0) return static_cast<long>(i);
    return -1L;
  };
  ASSERT_GE(first("move_above(2, "), 0);
  ASSERT_GE(first("suction(1, 0)"), 0);
  EXPECT_LT(first("move_above(2, "), first("suction(1, 0)"));
  EXPECT_TRUE(r.b.arm(1).owner.empty());
  EXPECT_TRUE(r.b.arm(2).owner.empty());
}

TEST(MethodsOnFakePlatform, AFailedTransferReleasesItsArm) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.1)}, {"agv1"}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.b.kits[0].agv = 1;
  r.platform.fail_next("approach", 50);
  r.run_task(acting::Task{"transfer", {std::string("o"), 0, 0}});
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.trace.grep("claim arms").empty());
  EXPECT_TRUE(r.b.arm(1).owner.empty()) << "released by m_direct's finally";
  EXPECT_TRUE(r.b.arm(2).owner.empty());
}

TEST(MethodsOnFakePlatform, ATransferWaitsForItsArmHeldByTheOtherKit) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.1)}, {"agv1"}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.b.kits[0].agv = 1;
  r.b.arm(1).owner = arm_owner(2);
  int waits = 0;  // the other kit lets go of arm1 after three waits
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "wait" && ++waits == 3) r.b.arm(1).owner.clear();
  };
  r.run_task(acting::Task{"fill_slot", {std::string("o"), 0, 0}});
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Placed);
  EXPECT_EQ(r.b.kits[0].slots[0].attempts, 1) << "waiting is no attempt";
  EXPECT_EQ(r.b.kits[0].slots[0].failures, 0);
  const auto& st = r.platform.started;
  const auto move = std::find_if(st.begin(), st.end(), [](const std::string& c) {
    return c.rfind("move_above(1", 0) == 0;
  });
  ASSERT_NE(move, st.end());
  EXPECT_EQ(std::count(st.begin(), move, std::string("wait(0.5)")), 3);
  EXPECT_TRUE(r.b.arm(1).owner.empty());
}

// With both arms at work the platform refuses a motion that would pass the other arm's committed
// one ("arm conflict") or stops it when the arms come close ("arm proximity"): the motion waits
// and goes again instead of failing the pick; other failures still fail it.
TEST(MethodsOnFakePlatform, AMotionRefusedForTheOtherArmWaitsAndGoesAgain) {
  FakeRun r;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.platform.fail_next("move_above", 2, "move_above(1, ...): arm conflict: the motion passes");
  r.platform.fail_next("approach", 1, "approach(1, ...): arm proximity: clearance 0.05 m");
  r.run_task(kGetGear1);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_TRUE(r.trace.grep("retry").empty());
  const auto& st = r.platform.started;
  EXPECT_EQ(std::count(st.begin(), st.end(), std::string("wait(0.5)")), 3);
  EXPECT_EQ(r.b.arm(1).conflict_waits, 0) << "reset for the next motion";
  FakeRun f;
  f.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  f.platform.fail_next("move_above", 1, "move_above(1, ...): no plan: timeout");
  f.run_task(kGetGear1);
  EXPECT_FALSE(f.success);
  EXPECT_NE(f.reason.find("motion failed: move_above(1, ...): no plan"), std::string::npos)
      << f.reason;
}

// Issue 19: an arm waits for the other arm to leave a spot next to the one it goes to, and is
// done with its spot after the place's retreat.
TEST(MethodsOnFakePlatform, APickNextToTheOtherArmsSpotWaitsUntilItLeaves) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.1)}, {"agv1"}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.b.kits[0].agv = 1;
  r.b.arm(2).work_y = L::kBinY[4] - 0.3;  // arm2 works 0.3 m from the gear
  int waits = 0;  // arm2 leaves after three waits
  std::optional<double> spot_at_place;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "wait" && ++waits == 3) r.b.arm(2).work_y.reset();
    if (c.name == "suction" && c.args[1].as_int() == 0) spot_at_place = r.b.arm(1).work_y;
  };
  r.run_task(acting::Task{"fill_slot", {std::string("o"), 0, 0}});
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.b.kits[0].slots[0].state, SlotState::Placed);
  const auto& st = r.platform.started;
  const auto move = std::find_if(st.begin(), st.end(), [](const std::string& c) {
    return c.rfind("move_above(1", 0) == 0;
  });
  ASSERT_NE(move, st.end());
  EXPECT_EQ(std::count(st.begin(), move, std::string("wait(0.5)")), 3);
  ASSERT_TRUE(spot_at_place.has_value()) << "the tray is arm1's spot while it places";
  EXPECT_NEAR(*spot_at_place, L::tray_origin(1).y() + 0.1, 1e-9);
  EXPECT_FALSE(r.b.arm(1).work_y.has_value()) << "done there after the retreat";
}

// Issue 18: an arm that waits for a spot holds none of its own meanwhile. Two arms each waiting
// for the spot the other had claimed before waited until the time limit (ARIAC qual_a_3 seed 5:
// arm1's claim from a failed approach, arm2 placing a stocked part next to it: 400 s).
TEST(MethodsOnFakePlatform, AnArmWaitingForASpotGivesUpTheSpotItHad) {
  FakeRun r;
  r.b.announce(order("o", {product("p0", "gear_part", 0.1, 0.1)}, {"agv1"}));
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.b.kits[0].agv = 1;
  r.b.arm(1).work_y = L::kBinY[5];        // left over from a pick that failed
  r.b.arm(2).work_y = L::kBinY[4] - 0.3;  // arm2 works 0.3 m from the gear
  std::vector<bool> arm1_had_spot;
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name != "wait") return;
    arm1_had_spot.push_back(r.b.arm(1).work_y.has_value());
    if (arm1_had_spot.size() == 3) r.b.arm(2).work_y.reset();
  };
  r.run_task(acting::Task{"fill_slot", {std::string("o"), 0, 0}});
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(arm1_had_spot, std::vector<bool>(3, false));
}

// Issue 18: waits have deadlines. A spot the other arm never leaves fails the pick after
// spot_wait_max s of waiting, not at the time limit.
TEST(MethodsOnFakePlatform, AWaitForASpotEndsAtItsDeadline) {
  MethodOptions o;
  o.spot_wait_max = 5.0;
  FakeRun r;
  r.lib = make_library(o);
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.b.arm(2).work_y = L::kBinY[4] - 0.3;
  r.run_task(kGetGear1);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("the other arm works there"), std::string::npos) << r.reason;
  // 0.5 s waits while the engine's clock (0.1 s a step here) passes 5 s.
  const auto waits = std::count(r.platform.started.begin(), r.platform.started.end(),
                                std::string("wait(0.5)"));
  EXPECT_GE(waits, 5);
  EXPECT_LE(waits, 60);
  EXPECT_LT(r.b.time(), 20.0);
}

// A pick that fails leaves the part's spot: the claim would keep the other arm away while this
// arm tries something else. A pick that grips keeps it (the arm is still there).
TEST(MethodsOnFakePlatform, AFailedPickLeavesItsSpot) {
  FakeRun r;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.platform.fail_next("approach", 50);
  r.run_task(kGetGear1);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.trace.grep("work spot").empty());
  EXPECT_FALSE(r.b.arm(1).work_y.has_value());

  FakeRun ok;
  ok.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  ok.run_task(kGetGear1);
  ASSERT_TRUE(ok.success) << ok.reason;
  EXPECT_TRUE(ok.b.arm(1).work_y.has_value());
}

// Issue 19: clear_hands of one kit claims a free arm it clears, so that the other kit cannot
// send it elsewhere meanwhile (its commands failed "arm 1 is busy" and cost it slots).
TEST(MethodsOnFakePlatform, ClearingAFreeArmClaimsItForTheClearing) {
  FakeRun r;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.run_task(kGetGear1);
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_TRUE(r.b.arm(1).gripping);
  ASSERT_TRUE(r.b.arm(1).owner.empty());
  std::string owner_at_release;  // (m_release_here: the arm is not over a tray)
  r.platform.on_done = [&](const acting::Command& c) {
    if (c.name == "suction" && c.args[0].as_int() == 1 && c.args[1].as_int() == 0)
      owner_at_release = r.b.arm(1).owner;
  };
  r.run_task(acting::Task{"clear_hands", {arm_owner(2)}});
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_FALSE(r.b.arm(1).gripping);
  EXPECT_EQ(owner_at_release, arm_owner(2) + "#clear");
  EXPECT_TRUE(r.b.arm(1).owner.empty()) << "free again after the clearing";
}

TEST(MethodsOnFakePlatform, AnArmClaimedForClearingIsNotClearedByTheOtherKit) {
  FakeRun r;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.run_task(kGetGear1);
  ASSERT_TRUE(r.b.arm(1).gripping);
  r.b.arm(1).owner = arm_owner(2) + "#clear";
  const std::size_t before = r.platform.started.size();
  r.run_task(acting::Task{"clear_hands", {arm_owner(1)}});
  EXPECT_TRUE(r.b.arm(1).gripping);
  for (std::size_t i = before; i < r.platform.started.size(); ++i) {
    EXPECT_NE(r.platform.started[i].rfind("move_above(1", 0), 0u) << r.platform.started[i];
    EXPECT_NE(r.platform.started[i].rfind("suction(1", 0), 0u) << r.platform.started[i];
  }
}

// A part of the wanted type on our tray but not where the slot's check looks (placed off its
// target, or dropped there) is re-picked before a bin part: the nearest, and in the way.
TEST(MethodsOnFakePlatform, APartLyingOnOurTrayIsTakenBeforeABinPart) {
  FakeRun r;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  const int stray = r.b.add_part(
      "gear_part", at(L::tray_origin(1).x(), L::tray_origin(1).y() + 0.05, L::kTrayZ), Where::Tray,
      1);
  r.run_task(kGetGear1);
  EXPECT_TRUE(r.success) << r.reason;
  ASSERT_FALSE(r.trace.grep("m_from_tray(" + std::to_string(stray) + ")").empty())
      << "chose the tray part";
  EXPECT_EQ(r.b.arm(1).held, stray);
}

// Issue 18: an arm stopped with a link on a bin wall cannot plan from there ("start in
// collision"); the motion backs out straight up and plans again instead of failing.
TEST(MethodsOnFakePlatform, AMotionThatCannotStartInCollisionBacksOutAndGoesAgain) {
  FakeRun r;
  r.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  r.platform.fail_next("move_above", 1,
                       "move_above(1, ...): no plan: invalid start: start in collision: "
                       "bin4/geom#30 x arm1_link3/geom#114");
  r.run_task(kGetGear1);
  EXPECT_TRUE(r.success) << r.reason;
  const auto& st = r.platform.started;
  ASSERT_GE(st.size(), 3u);
  EXPECT_EQ(st[0].rfind("move_above(1", 0), 0u) << st[0];
  EXPECT_EQ(st[1], "retreat(1, 0.12)");
  EXPECT_EQ(st[2].rfind("move_above(1", 0), 0u) << st[2];
  EXPECT_EQ(r.recoveries.counts(),
            (std::map<std::string, int>{{"back out of a start in collision", 1}}));
  // Any other refusal still fails the pick.
  FakeRun other;
  other.b.add_part("gear_part", in_bin(5), Where::Bin, 5);
  other.platform.fail_next("move_above", 1, "move_above(1, ...): unreachable: IK no solution");
  other.run_task(kGetGear1);
  EXPECT_EQ(std::count(other.platform.started.begin(), other.platform.started.end(),
                       std::string("retreat(1, 0.12)")),
            0);
}

// Issue 19, the conveyor as a source: m_stock catches the belt part and puts it down in a bin on
// the arm's side, where the bins' methods find it; the arm is free again afterwards.
TEST(MethodsOnFakePlatform, AStoredBeltPartEndsInABinAndTheArmIsFreeAgain) {
  FakeRun r;
  const int pulley =
      r.b.add_part("pulley_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  r.run_task(acting::Task{"stock_part", {1, pulley}});
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_TRUE(r.success) << r.reason;
  const BeliefPart* p = r.b.find(pulley);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->where, Where::Bin);
  EXPECT_TRUE(p->bin >= 3 && p->bin <= 6) << "arm1's side: bin " << p->bin;
  EXPECT_FALSE(p->reserved);
  EXPECT_TRUE(r.b.arm(1).owner.empty()) << r.b.arm(1).owner;
  EXPECT_EQ(r.b.arm(1).held, 0);
  // An arm a kit holds is not taken.
  FakeRun busy;
  const int other =
      busy.b.add_part("pulley_part", at(L::kBeltX, 3.0, L::kBeltTopZ), Where::Belt);
  busy.b.arm(1).owner = arm_owner(1);
  busy.run_task(acting::Task{"stock_part", {1, other}});
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_FALSE(busy.success);
  EXPECT_NE(busy.reason.find("arm taken"), std::string::npos) << busy.reason;
  EXPECT_EQ(busy.b.arm(1).owner, arm_owner(1)) << "the kit's claim stays";
  EXPECT_TRUE(busy.platform.started.empty());
}

// The time limit ends a kit whose delivery is still under way before its own end notes its
// pending slots: note_unfinished_kits writes them (qual_b_3 seed 1 had 33 points unexplained).
TEST_F(Methods, AtTheTimeLimitPendingSlotsOfUnfinishedKitsAreOutOfTime) {
  b.announce(order("o", {product("p0", "gear_part", 0, 0), product("p1", "disk_part", 0.1, 0)}));
  ASSERT_EQ(b.kits.size(), 1u);
  b.kits[0].slots[0].state = SlotState::Placed;
  note_unfinished_kits(b);
  ASSERT_EQ(b.notes.size(), 1u);
  EXPECT_EQ(b.notes[0], "o shipment 0 p1 (disk_part): out of time");
  b.notes.clear();
  b.kits[0].finished = true;  // its own end noted it already
  note_unfinished_kits(b);
  EXPECT_TRUE(b.notes.empty());
}
