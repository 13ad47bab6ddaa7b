#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cell_helpers.hpp"
#include "raekit/common/error.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/scene.hpp"

using namespace raekit;
using namespace raekit::sim;

TEST(Scene, StaticCellCompilesAlone) {
  auto m = load_mjcf_file(RAEKIT_SOURCE_DIR "/scenes/cell.xml");
  EXPECT_EQ(m->opt.timestep, 0.002);
  for (const char* cam : {"overview", "bins", "bins_1_3", "bins_4_6", "belt", "tray1", "tray2",
                          "tray1_top", "tray2_top", "arm1", "arm2"})
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, cam), 0) << cam;
  EXPECT_EQ(m->vis.global.offwidth, 1920);
  EXPECT_EQ(m->vis.global.offheight, 1080);
}

TEST(Scene, Final01CellHasArmsPartsSensors) {
  const auto trial = simtest::final01_trial();
  Cell c = build_cell(trial, 7);
  const mjModel* m = c.model.get();
  EXPECT_EQ(c.parts.parts.size(), 24u);
  for (const auto& p : c.parts.parts) {
    EXPECT_GE(mj_name2id(m, mjOBJ_BODY, p.name.c_str()), 0) << p.name;
    EXPECT_FALSE(p.starts_parked);
  }
  for (const char* body : {"arm1_cup", "arm2_cup", "arm1_link6", "agv1", "agv2", "belt",
                           "logical_camera_bin1", "logical_camera_bin6", "logical_camera_belt",
                           "logical_camera_agv1", "quality_control_sensor_1",
                           "quality_control_sensor_2", "break_beam"})
    EXPECT_GE(mj_name2id(m, mjOBJ_BODY, body), 0) << body;
  EXPECT_GE(mj_name2id(m, mjOBJ_ACTUATOR, "arm2_suction"), 0);
  EXPECT_EQ(m->nconmax, 100 + 12 * 24);  // sized from the 24 parts
  EXPECT_EQ(m->njmax, 6 * m->nconmax);
  // Parts sit in their bins: the gasket grid of bin1 starts 0.1 from the bin corner.
  const auto& first = c.parts.parts.front();
  EXPECT_EQ(first.type, "gasket_part");
  EXPECT_NEAR(first.spawn_pose.xyz.x(), layout::bin_corner(1).x() + 0.1, 1e-9);
  EXPECT_NEAR(first.spawn_pose.xyz.z(), layout::kBinFloorZ, 1e-9);
}

TEST(Scene, BufferSizesScaleWithThePartsUnlessGiven) {
  SceneOptions o;
  const SceneOptions a = o.auto_sizes(10), b = o.auto_sizes(40);
  EXPECT_LT(a.nconmax, b.nconmax);
  EXPECT_LT(a.njmax, b.njmax);
  EXPECT_GE(a.nstack, 500000);
  // Above the measured peaks of the shared ARIAC files (qual_b_1, 37 parts: 175 contacts,
  // 1051 constraint rows, 0.3 M stack), with margin.
  const SceneOptions q = o.auto_sizes(37);
  EXPECT_GE(q.nconmax, 2 * 175);
  EXPECT_GE(q.njmax, 2 * 1051);
  EXPECT_GE(q.nstack, 2 * 300000);
  o.nconmax = 7;
  o.njmax = 70;
  o.nstack = 700;
  const SceneOptions g = o.auto_sizes(40);
  EXPECT_EQ(g.nconmax, 7);
  EXPECT_EQ(g.njmax, 70);
  EXPECT_EQ(g.nstack, 700);
  o.njmax = -1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(Scene, BeltArrivalsStartParkedOffStage) {
  std::vector<PartSpec> parts(2);
  parts[0] = {"gear_part_0", "gear_part", {}, 0.0, false, false};
  parts[0].pose.xyz = layout::bin_corner(2) + Eigen::Vector3d(0.3, 0.3, 0);
  parts[1] = {"pulley_part_0", "pulley_part", frame_to_world("belt", {}), 5.0, true, false};
  Cell c = build_cell(parts);
  ASSERT_EQ(c.parts.parts.size(), 2u);
  EXPECT_FALSE(c.parts.parts[0].starts_parked);
  EXPECT_TRUE(c.parts.parts[1].starts_parked);
  auto d = make_data(c.model.get());
  const int b = id_of(c.model.get(), mjOBJ_BODY, "pulley_part_0");
  EXPECT_LT(d->xpos[3 * b], layout::kStagingX + 0.01);  // far from the cell
  EXPECT_THROW((void)build_scene(std::vector<PartSpec>{{"x", "bolt", {}, 0, false, false}}),
               std::invalid_argument);
  EXPECT_THROW((void)frame_to_world("shelf9", {}), InputError);
}

TEST(Scene, ExportedSceneLoadsInMujocoCompile) {
  const auto trial = simtest::final01_trial();
  Scene s = build_scene(trial, 1);
  const auto dir = std::filesystem::temp_directory_path() / "raekit_test_scene";
  std::filesystem::create_directories(dir);
  const auto xml = dir / "cell.xml", mjb = dir / "cell.mjb";
  std::filesystem::remove(mjb);
  {
    std::ofstream out(xml);
    out << s.xml;
  }
  const std::string cmd = "mujoco-compile '" + xml.string() + "' '" + mjb.string() + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[256];
  while (fgets(buf, sizeof buf, p)) output += buf;
  const int rc = pclose(p);
  EXPECT_EQ(rc, 0) << output;
  EXPECT_TRUE(std::filesystem::exists(mjb)) << output;
  EXPECT_GT(std::filesystem::file_size(mjb), 10000u);
  std::filesystem::remove_all(dir);
}

TEST(Scene, BinPartsAreKeptInsideTheBin) {
  // A 2018 grid starting at the bin corner: the centre moves its footprint radius inside.
  Pose corner;
  corner.xyz = Eigen::Vector3d(0.0, 0.0, 0.05);
  const Pose gear = raekit::sim::in_bin("gear_part", corner);
  EXPECT_DOUBLE_EQ(gear.xyz.x(), raekit::sim::layout::kGearRadius);
  EXPECT_DOUBLE_EQ(gear.xyz.y(), raekit::sim::layout::kGearRadius);
  EXPECT_DOUBLE_EQ(gear.xyz.z(), 0.05);
  Pose far;
  far.xyz = Eigen::Vector3d(0.7, 0.55, 0.0);
  const Pose pulley = raekit::sim::in_bin("pulley_part", far);  // capped at 0.1 m
  EXPECT_DOUBLE_EQ(pulley.xyz.x(), 0.5);
  EXPECT_DOUBLE_EQ(pulley.xyz.y(), 0.5);
  // 2019's grids are inside already: qual_b_1's pulleys at 0.1 m do not move.
  Pose inside;
  inside.xyz = Eigen::Vector3d(0.1, 0.4, 0.0);
  EXPECT_EQ(raekit::sim::in_bin("pulley_part", inside).xyz, inside.xyz);
}
