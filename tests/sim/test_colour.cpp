// ARIAC 2020's part colours: rendered in the scene, reported by the logical cameras (not by the
// quality-control sensors, which report no type either).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "raekit/sim/scene.hpp"
#include "raekit/sim/sensors.hpp"

using namespace raekit;
using namespace raekit::sim;

TEST(PartColour, RgbaOverridesTheTypeMaterial) {
  EXPECT_EQ(colour_rgba("red"), "0.85 0.12 0.1 1");
  EXPECT_EQ(colour_rgba("green"), "0.15 0.7 0.2 1");
  EXPECT_EQ(colour_rgba("blue"), "0.12 0.3 0.85 1");
  EXPECT_THROW((void)colour_rgba("purple"), std::invalid_argument);
  EXPECT_THROW((void)colour_rgba(""), std::invalid_argument);
  Pose p;
  const std::string plain = part_body_xml("gear_part_0", "gear_part", p);
  EXPECT_EQ(plain.find("rgba"), std::string::npos);
  EXPECT_NE(plain.find("material=\"gear\"/>"), std::string::npos);
  const std::string red = part_body_xml("gear_part_0", "gear_part", p, "red");
  EXPECT_NE(red.find("material=\"gear\" rgba=\"0.85 0.12 0.1 1\"/>"), std::string::npos) << red;
  // Every geom of a pulley (two flanges and the hub) takes the colour.
  const std::string pulley = part_body_xml("pulley_part_0", "pulley_part", p, "blue");
  std::size_t n = 0;
  for (auto at = pulley.find("rgba="); at != std::string::npos; at = pulley.find("rgba=", at + 1))
    ++n;
  EXPECT_EQ(n, 3u);
}

TEST(PartColour, SceneKeepsItInTheRegistryAndCompiles) {
  PartSpec a;
  a.name = "gear_part_0";
  a.type = "gear_part";
  a.colour = "green";
  a.pose.xyz = {-0.3, -1.9, 0.75};
  PartSpec b = a;
  b.name = "gear_part_1";
  b.colour = "";
  b.pose.xyz.x() += 0.15;
  const Cell c = build_cell(std::vector<PartSpec>{a, b});
  ASSERT_EQ(c.parts.parts.size(), 2u);
  EXPECT_EQ(c.parts.parts[0].colour, "green");
  EXPECT_EQ(c.parts.parts[1].colour, "");
  EXPECT_NE(c.xml.find("name=\"gear_part_0_g0\" class=\"part\" type=\"cylinder\""),
            std::string::npos);
  EXPECT_NE(c.xml.find("rgba=\"0.15 0.7 0.2 1\""), std::string::npos);
  // MuJoCo took the override: the coloured geom's rgba is green, the other keeps its material's.
  const int g0 = mj_name2id(c.model.get(), mjOBJ_GEOM, "gear_part_0_g0");
  const int g1 = mj_name2id(c.model.get(), mjOBJ_GEOM, "gear_part_1_g0");
  ASSERT_GE(g0, 0);
  ASSERT_GE(g1, 0);
  EXPECT_FLOAT_EQ(c.model->geom_rgba[4 * g0 + 1], 0.7f);
  EXPECT_NE(c.model->geom_rgba[4 * g1 + 1], 0.7f);
  a.colour = "mauve";
  EXPECT_THROW((void)build_scene(std::vector<PartSpec>{a}), std::invalid_argument);
}

TEST(PartColour, LogicalCameraReportsItQualitySensorDoesNot) {
  FrustumSensorSpec s;
  s.name = "cam";
  s.pose.xyz = {0, 0, 2};
  s.pose.rpy = {0, M_PI / 2, 0};
  PartState red;
  red.name = "gear_part_3";
  red.type = "gear_part";
  red.colour = "red";
  red.pose.xyz = {0.1, 0, 1};
  red.faulty = true;
  PartState plain = red;
  plain.colour = "";
  plain.pose.xyz = {-0.1, 0, 1};
  LogicalCamera cam(s, NoiseOptions{0.0, 0.0}, 1);
  const auto r = cam.tick(0.0, {red, plain});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->detections.size(), 2u);
  // Sorted by (type, colour, ...): the uncoloured gear first.
  EXPECT_EQ(r->detections[0].colour, "");
  EXPECT_EQ(r->detections[1].colour, "red");
  EXPECT_EQ(r->detections[1].type, "gear_part");
  QualityControlSensor qc(s, NoiseOptions{0.0, 0.0}, 1);
  const auto q = qc.tick(0.0, {red});
  ASSERT_TRUE(q);
  ASSERT_EQ(q->detections.size(), 1u);
  EXPECT_EQ(q->detections[0].type, "");
  EXPECT_EQ(q->detections[0].colour, "");
}
