// The delivery path: the tray is read (MuJoCo contacts with the tray geoms, plus locked parts)
// and time-stamped when deliver() is called, as ARIAC's tray plugin and task manager do.
#include <gtest/gtest.h>

#include <algorithm>

#include "raekit/sim/layout.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

using namespace raekit;
using namespace raekit::sim;

namespace {

PartSpec on_tray1(const std::string& name, const std::string& type, double x, double y,
                  double z = 0.0) {
  PartSpec p;
  p.name = name;
  p.type = type;
  p.pose = frame_to_world("agv1::kit_tray_1",
                          Pose{Eigen::Vector3d(x, y, z), Eigen::Vector3d::Zero()});
  return p;
}

std::vector<std::string> names(const Delivery& d) {
  std::vector<std::string> n;
  for (const auto& p : d.parts) n.push_back(p.name);
  return n;
}

}  // namespace

TEST(TrayContactsSlow, OnlyPartsTouchingTheTrayAreDeliveredAtTheCall) {
  // A gear resting on a disk does not touch the tray: ARIAC's tray plugin does not see it.
  const std::vector<PartSpec> parts = {
      on_tray1("disk_part_0", "disk_part", 0.1, 0.1),
      on_tray1("gear_part_0", "gear_part", 0.1, 0.1, layout::kDiskHeight),
      on_tray1("gasket_part_0", "gasket_part", -0.1, -0.15)};
  const Cell c = build_cell(parts);
  orders::Trial trial;
  World w(c.model, c.parts, trial);
  w.run_for(0.5);
  EXPECT_NEAR(w.part_pose("gear_part_0").xyz.z(), layout::kTrayZ + layout::kDiskHeight, 0.002)
      << "the gear stays on the disk";
  const std::vector<std::string> touching = {"disk_part_0", "gasket_part_0"};
  EXPECT_EQ(names(w.read_tray(1)), touching);
  EXPECT_TRUE(w.read_tray(2).parts.empty());

  const double t_call = w.time();
  ASSERT_TRUE(w.deliver(1));
  ASSERT_EQ(w.delivery_count(), 1u);  // recorded at the call, not at drive-off
  const Delivery d = w.ground_truth().deliveries.at(0);
  EXPECT_EQ(d.agv, 1);
  EXPECT_EQ(d.time, t_call);
  EXPECT_EQ(names(d), touching);
  EXPECT_NEAR(d.parts[0].pose.xyz.x(), 0.1, 0.002);
  EXPECT_NEAR(d.parts[1].pose.xyz.y(), -0.15, 0.002);

  // Under way the delivered parts are locked to the tray: a reading still has them.
  w.run_for(3.0);
  EXPECT_EQ(w.agv_phase(1), AgvPhase::Departing);
  EXPECT_EQ(names(w.read_tray(1)), touching);
  EXPECT_EQ(w.delivery_count(), 1u);
  // Off-stage the tray is cleared: the delivered parts and the gear that rode on the disk.
  w.run_for(5.2);
  EXPECT_EQ(w.agv_phase(1), AgvPhase::Returning);
  EXPECT_TRUE(w.ground_truth().parts.empty());
  EXPECT_TRUE(w.read_tray(1).parts.empty());
  EXPECT_EQ(w.delivery_count(), 1u);
}
