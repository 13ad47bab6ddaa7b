#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "cell_helpers.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

using namespace raekit;
using namespace raekit::sim;
using simtest::move_arm;
using simtest::solve_ik;

namespace {

PartSpec spec(const std::string& name, const std::string& type, Eigen::Vector3d xyz,
              double yaw = 0.0) {
  PartSpec p;
  p.name = name;
  p.type = type;
  p.pose.xyz = xyz;
  p.pose.rpy = {0, 0, yaw};
  return p;
}

bool in_truth(const GroundTruth& g, const std::string& name) {
  for (const auto& p : g.parts)
    if (p.name == name) return true;
  return false;
}

}  // namespace

TEST(WorldSlow, BeltCarriesPartsAtBeltSpeedAndRemovesThemPastTheEnd) {
  std::vector<PartSpec> parts;
  PartSpec g = spec("gear_part_0", "gear_part", {});
  // (Pose{xyz, {}} would leave rpy uninitialised: Eigen vectors are not zeroed by {}.)
  g.pose = frame_to_world("belt", Pose{Eigen::Vector3d(0, -1.0, 0), Eigen::Vector3d::Zero()});
  g.from_belt = true;
  g.spawn_time = 0.5;
  parts.push_back(g);
  PartSpec e = spec("disk_part_0", "disk_part", {});
  // near the belt end
  e.pose = frame_to_world("belt", Pose{Eigen::Vector3d(0.1, -7.7, 0), Eigen::Vector3d::Zero()});
  e.from_belt = true;
  e.spawn_time = 0.1;
  parts.push_back(e);
  Cell c = build_cell(parts);
  orders::Trial trial;
  World w(c.model, c.parts, trial);
  w.run_for(0.3);
  EXPECT_FALSE(in_truth(w.ground_truth(), "gear_part_0"));  // parked until its spawn time
  EXPECT_TRUE(in_truth(w.ground_truth(), "disk_part_0"));
  w.run_for(1.5);
  EXPECT_FALSE(in_truth(w.ground_truth(), "disk_part_0"));  // removed past the belt end
  const Pose p0 = w.part_pose("gear_part_0");
  EXPECT_NEAR(p0.xyz.z(), layout::kBeltTopZ, 0.003);
  const double t0 = w.time();
  w.run_for(4.0);
  const Pose p1 = w.part_pose("gear_part_0");
  const double v = (p0.xyz.y() - p1.xyz.y()) / (w.time() - t0);
  EXPECT_NEAR(v, 0.2, 0.2 * 0.05) << "belt speed measured " << v;
  EXPECT_NEAR(p1.xyz.x(), p0.xyz.x(), 0.005);  // no sideways drift
  EXPECT_NEAR(p1.xyz.z(), layout::kBeltTopZ, 0.003);
  EXPECT_TRUE(w.warnings().empty());
}

TEST(WorldSlow, Final01PartsRestInBinsFor10s) {
  const auto trial = simtest::final01_trial();
  Cell c = build_cell(trial, 1);
  World w(c.model, c.parts, trial);
  const auto start = w.ground_truth().parts;
  ASSERT_EQ(start.size(), 24u);
  ASSERT_NE(w.run_for(10.0), StepStatus::Unstable);
  const auto end = w.ground_truth().parts;
  ASSERT_EQ(end.size(), 24u);
  double worst = 0, worst_rot = 0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    worst = std::max(worst, (end[i].pose.xyz - start[i].pose.xyz).norm());
    worst_rot = std::max(worst_rot, start[i].pose.quaternion().angularDistance(
                                        end[i].pose.quaternion()));
  }
  EXPECT_LT(worst, 0.002) << "max displacement " << worst;
  EXPECT_LT(worst_rot, 0.02) << "max rotation " << worst_rot;
  EXPECT_TRUE(w.warnings().empty());
  std::printf("final_01 rest: max displacement %.3g m, max rotation %.3g rad over 10 s\n", worst,
              worst_rot);
}

TEST(WorldSlow, AgvDeliversTrayContentsAndReturnsEmpty) {
  std::vector<PartSpec> parts;
  PartSpec a = spec("gear_part_0", "gear_part", {});
  a.pose = frame_to_world("agv1::kit_tray_1",
                          Pose{Eigen::Vector3d(0.1, 0.15, 0), Eigen::Vector3d(0, 0, 0.5)});
  a.faulty = true;
  PartSpec b = spec("gasket_part_0", "gasket_part", {});
  b.pose = frame_to_world("agv1::kit_tray_1",
                          Pose{Eigen::Vector3d(-0.1, -0.1, 0), Eigen::Vector3d::Zero()});
  parts = {a, b};
  Cell c = build_cell(parts);
  orders::Trial trial;
  World w(c.model, c.parts, trial);
  w.run_for(0.5);
  ASSERT_TRUE(w.deliver(1));
  EXPECT_FALSE(w.deliver(1));  // already on its way
  EXPECT_EQ(w.agv_phase(1), AgvPhase::Departing);
  w.run_for(4.0);
  EXPECT_GT(w.tray_pose(1).xyz.y(), layout::kAgvY[0] + 1.0);  // driving off
  w.run_for(4.2);
  const auto g = w.ground_truth();
  ASSERT_EQ(g.deliveries.size(), 1u);
  const Delivery& d = g.deliveries[0];
  EXPECT_EQ(d.agv, 1);
  ASSERT_EQ(d.parts.size(), 2u);
  for (const auto& p : d.parts) {
    if (p.name == "gear_part_0") {
      EXPECT_TRUE(p.faulty);
      EXPECT_NEAR(p.pose.xyz.x(), 0.1, 0.01);
      EXPECT_NEAR(p.pose.xyz.y(), 0.15, 0.01);  // rode along by friction
      EXPECT_NEAR(p.pose.rpy.z(), 0.5, 0.05);
    } else {
      EXPECT_EQ(p.name, "gasket_part_0");
      EXPECT_FALSE(p.faulty);
      EXPECT_NEAR(p.pose.xyz.y(), -0.1, 0.01);
    }
  }
  EXPECT_FALSE(in_truth(g, "gear_part_0"));  // parked off-stage
  EXPECT_EQ(w.agv_phase(1), AgvPhase::Returning);
  w.run_for(10.2);
  EXPECT_EQ(w.agv_phase(1), AgvPhase::AtStation);
  EXPECT_NEAR(w.tray_pose(1).xyz.y(), layout::kAgvY[0], 0.01);
  EXPECT_NEAR(w.tray_pose(1).xyz.z(), layout::kTrayZ, 1e-6);
  EXPECT_TRUE(w.ground_truth().parts.empty());  // tray empty, parts parked
  EXPECT_TRUE(w.deliver(1));                     // ready again
}

namespace {

/// A cell with one gasket in bin4 and a World over it; IK configurations over the gasket.
struct GripFixture {
  Cell cell;
  std::unique_ptr<World> w;
  Eigen::Vector3d part_xyz;
  GripFixture() {
    part_xyz = layout::bin_corner(4) + Eigen::Vector3d(0.3, 0.3, 0);
    cell = build_cell({spec("gasket_part_0", "gasket_part", part_xyz)});
    w = std::make_unique<World>(cell.model, cell.parts, orders::Trial{});
  }
};

}  // namespace

TEST(WorldSlow, GripperLiftsPartAndDropsItOnRelease) {
  GripFixture f;
  World& w = *f.w;
  const Eigen::Vector3d down(0, 0, -1);
  const double top = f.part_xyz.z() + layout::kGasketHeight;
  ArmVector home = WorldOptions{}.home, pre = home, touch, lift;
  ASSERT_LT(solve_ik(w.model(), 0, f.part_xyz + Eigen::Vector3d(0, 0, layout::kGasketHeight + 0.1),
                     down, pre),
            1e-4);
  touch = pre;
  ASSERT_LT(solve_ik(w.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top - 0.002}, down, touch),
            1e-4);
  lift = touch;
  ASSERT_LT(solve_ik(w.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top + 0.2}, down, lift),
            1e-4);
  move_arm(w, 0, home, pre, 3.0);
  EXPECT_LT((w.tcp_pose(0).xyz - (f.part_xyz + Eigen::Vector3d(0, 0, 0.12))).norm(), 0.01);
  move_arm(w, 0, pre, touch, 1.0);
  w.set_suction(0, true);
  w.run_for(0.3);
  EXPECT_TRUE(w.gripping(0));
  EXPECT_EQ(w.ground_truth().held[0], "gasket_part_0");
  {
    int n = 0;
    const int cup = id_of(w.model(), mjOBJ_BODY, "arm1_cup");
    const int* bodyid = w.model()->geom_bodyid;
    for (int i = 0; i < w.data()->ncon; ++i)
      if (bodyid[w.data()->contact[i].geom1] == cup || bodyid[w.data()->contact[i].geom2] == cup)
        ++n;
    std::printf("cup contacts while gripping: %d\n", n);
  }
  const double z0 = w.part_pose("gasket_part_0").xyz.z();
  move_arm(w, 0, touch, lift, 2.0, 0.5);
  const Pose held = w.part_pose("gasket_part_0");
  EXPECT_NEAR(held.xyz.z() - z0, 0.2, 0.02) << "the part rises with the cup";
  EXPECT_TRUE(w.gripping(0));
  EXPECT_NEAR(w.tcp_pose(0).xyz.z() - held.xyz.z(), layout::kGasketHeight + layout::kCupMargin,
              0.004)
      << "held flat against the cup";
  EXPECT_LT(std::abs(held.rpy.x()) + std::abs(held.rpy.y()), 0.1) << "not tilted";
  w.set_suction(0, false);
  w.run_for(1.0);
  EXPECT_FALSE(w.gripping(0));
  EXPECT_NEAR(w.part_pose("gasket_part_0").xyz.z(), layout::kBinFloorZ, 0.01) << "it fell";
  EXPECT_TRUE(w.warnings().empty());
}

TEST(WorldSlow, TiltedApproachBeyond18DegreesDoesNotGrip) {
  GripFixture f;
  World& w = *f.w;
  const double tilt = 30.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector3d axis(0, std::sin(tilt), -std::cos(tilt));
  const double top = f.part_xyz.z() + layout::kGasketHeight;
  // The lowest point of the tilted rim is r sin(tilt) below the face centre.
  const double rim = layout::kCupRadius * std::sin(tilt);
  ArmVector home = WorldOptions{}.home, pre = home, touch, lift;
  ASSERT_LT(solve_ik(w.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top + rim + 0.1}, axis, pre),
            1e-4);
  touch = pre;
  ASSERT_LT(solve_ik(w.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top + rim - 0.002}, axis,
                     touch),
            1e-4);
  lift = touch;
  ASSERT_LT(solve_ik(w.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top + 0.2}, axis, lift), 1e-4);
  move_arm(w, 0, home, pre, 3.0);
  move_arm(w, 0, pre, touch, 1.0);
  w.set_suction(0, true);
  w.run_for(0.3);
  // The cup touches the part (a contact exists) but at 30 deg: no grip.
  bool touching = false;
  const int cup = id_of(w.model(), mjOBJ_BODY, "arm1_cup");
  const int* bodyid = w.model()->geom_bodyid;
  for (int i = 0; i < w.data()->ncon; ++i) {
    const auto& con = w.data()->contact[i];
    const int other = bodyid[con.geom1] == cup   ? con.geom2
                      : bodyid[con.geom2] == cup ? con.geom1
                                                 : -1;
    if (other >= 0 && w.model()->geom_bodyid[other] ==
                          id_of(w.model(), mjOBJ_BODY, "gasket_part_0"))
      touching = true;
  }
  EXPECT_TRUE(touching);
  EXPECT_FALSE(w.gripping(0));
  move_arm(w, 0, touch, lift, 2.0, 0.5);
  EXPECT_NEAR(w.part_pose("gasket_part_0").xyz.z(), layout::kBinFloorZ, 0.01);
  EXPECT_FALSE(w.gripping(0));
}

TEST(World, ComputedTorqueTracksAJointPathClosely) {
  GripFixture f;
  World& w = *f.w;
  ArmVector a = WorldOptions{}.home, b = a, q, qd, qdd;
  b[0] = 0.8;
  b[1] = 1.0;
  b[2] -= 0.5;
  b[3] += 0.6;
  b[5] += 0.8;
  double worst = 0;
  const double T = 2.0;
  while (w.time() < T + 0.5) {
    simtest::quintic(a, b, T, w.time(), q, qd, qdd);
    w.set_arm_reference(1, q, qd, qdd);
    w.step();
    simtest::quintic(a, b, T, w.time(), q, qd, qdd);
    const ArmState s = w.arm_state(1);
    for (int j = 0; j < 7; ++j) worst = std::max(worst, std::abs(s.q[j] - q[j]));
  }
  EXPECT_LT(worst, 0.005) << "max tracking error " << worst;
  const ArmState s = w.arm_state(1);
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(s.q[j], b[j], 1e-3) << j;
}

TEST(World, ContactBufferOverflowIsReportedAsAWarning) {
  const auto trial = simtest::final01_trial();
  SceneOptions so;
  so.nconmax = 5;
  Cell c = build_cell(trial, 1, so);
  World w(c.model, c.parts, trial);
  w.run_for(0.05);
  ASSERT_FALSE(w.warnings().empty());
  EXPECT_NE(w.warnings().front().find("contact buffer full"), std::string::npos)
      << w.warnings().front();
}

TEST(World, AnnouncesOrdersAndEnforcesTheTimeLimit) {
  auto trial = simtest::final01_trial();
  trial.time_limit = 0.1;
  trial.orders[0].condition_value = 0.05;
  Cell c = build_cell(trial, 1);
  World w(c.model, c.parts, trial);
  w.run_for(0.03);
  EXPECT_TRUE(w.announcements().empty());
  EXPECT_EQ(w.run_for(0.03), StepStatus::Ok);
  ASSERT_EQ(w.announcements().size(), 1u);
  EXPECT_EQ(w.announcements()[0].order.id, "order_0");
  EXPECT_EQ(w.run_for(0.06), StepStatus::TimeLimit);
  EXPECT_TRUE(w.time_up());
  EXPECT_FALSE(w.take_sensor_reports().empty());  // the cameras over the bins report
}

TEST(WorldSlow, DropRegionReleasesHeldPartAtDestination) {
  GripFixture f;
  World& w = *f.w;
  (void)w;
  // A drop region around the part in its bin: gripping it there triggers the drop at once.
  orders::Trial trial;
  orders::DropRegion r;
  r.name = "drop_0";
  r.frame = "world";
  r.type = "gasket_part";
  r.min = f.part_xyz + Eigen::Vector3d(-0.2, -0.2, 0.05);
  r.max = f.part_xyz + Eigen::Vector3d(0.2, 0.2, 0.3);
  r.destination.xyz = layout::tray_origin(2) + Eigen::Vector3d(0.05, 0.05, 0.0);
  trial.drops.push_back(r);
  World w2(f.cell.model, f.cell.parts, trial);
  const Eigen::Vector3d down(0, 0, -1);
  const double top = f.part_xyz.z() + layout::kGasketHeight;
  ArmVector home = WorldOptions{}.home, touch = home, lift;
  ASSERT_LT(solve_ik(w2.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top + 0.1}, down, touch),
            1e-4);
  ArmVector pre = touch;
  ASSERT_LT(solve_ik(w2.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top - 0.002}, down, touch),
            1e-4);
  lift = touch;
  ASSERT_LT(solve_ik(w2.model(), 0, {f.part_xyz.x(), f.part_xyz.y(), top + 0.2}, down, lift),
            1e-4);
  move_arm(w2, 0, home, pre, 3.0);
  move_arm(w2, 0, pre, touch, 1.0);
  w2.set_suction(0, true);
  w2.run_for(0.2);
  ASSERT_TRUE(w2.gripping(0));
  move_arm(w2, 0, touch, lift, 2.0, 1.0);
  EXPECT_FALSE(w2.gripping(0));
  const Pose p = w2.part_pose("gasket_part_0");
  EXPECT_NEAR(p.xyz.x(), r.destination.xyz.x(), 0.01);
  EXPECT_NEAR(p.xyz.y(), r.destination.xyz.y(), 0.01);
  EXPECT_NEAR(p.xyz.z(), layout::kTrayZ, 0.01);
}

// ARIAC's trial files spawn belt parts 0.1 m above the belt (example_custom_config, qual_a_2): a
// cylinder that landed across a seam between two carrier boxes was thrown off the belt (12 of 75
// before the boxes were made deep; the seams pass the spawn point every 3 s). Spawn times over one
// seam period, every 0.25 s, for each cylindrical type; then one rides past two carrier wraps.
TEST(WorldSlow, APartDroppedOntoTheBeltAnywhereLandsAndRides) {
  const auto dropped = [](const std::string& type, double t_spawn) {
    PartSpec g = spec(type + "_0", type, {});
    g.pose = frame_to_world("belt", Pose{Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0, 0, 1.5708)});
    g.from_belt = true;
    g.spawn_time = t_spawn;
    return g;
  };
  for (const std::string type : {"pulley_part", "gear_part", "disk_part"}) {
    std::string thrown;
    for (int k = 0; k < 12; ++k) {
      const double t_spawn = 1.0 + 0.25 * k;
      Cell c = build_cell(std::vector<PartSpec>{dropped(type, t_spawn)});
      World w(c.model, c.parts, orders::Trial{});
      w.run_for(t_spawn + 1.5);
      const Pose p = w.part_pose(type + "_0");
      if (std::abs(p.xyz.x() - layout::kBeltX) > 0.01 || std::abs(p.xyz.z() - layout::kBeltTopZ) > 0.003)
        thrown += fmt::format(" {:.2f} s (at {:.3f} {:.3f} {:.3f})", t_spawn, p.xyz.x(), p.xyz.y(),
                              p.xyz.z());
    }
    EXPECT_EQ(thrown, "") << type << " spawned at these times left the belt";
  }
  Cell c = build_cell(std::vector<PartSpec>{dropped("pulley_part", 2.0)});
  World w(c.model, c.parts, orders::Trial{});
  w.run_for(3.0);
  const Pose p0 = w.part_pose("pulley_part_0");
  const double t0 = w.time();
  w.run_for(13.0);  // 2 m of belt: the carrier wraps at least once
  const Pose p1 = w.part_pose("pulley_part_0");
  EXPECT_NEAR((p0.xyz.y() - p1.xyz.y()) / (w.time() - t0), layout::kBeltSpeed, 0.002);
  EXPECT_NEAR(p1.xyz.x(), p0.xyz.x(), 0.002);
  EXPECT_NEAR(p1.xyz.z(), layout::kBeltTopZ, 0.003);
}
