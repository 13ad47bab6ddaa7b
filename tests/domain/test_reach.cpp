// Reach of the cell layout (sim/layout.hpp) by the closed-form IK (domain/reach.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "raekit/domain/reach.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/sim/layout.hpp"

using namespace raekit;
using raekit::domain::can_reach;
namespace L = raekit::sim::layout;

namespace {

std::vector<std::string> order_files() {
  std::vector<std::string> v;
  for (const char* f : {"ariac2019_final_01.yaml", "ariac2019_qual_b_1.yaml",
                        "ariac2019_qual_b_2.yaml", "ariac2019_sample_not_enough_products.yaml"})
    v.push_back(std::string(RAEKIT_ARIAC_DIR) + "/" + f);
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(RAEKIT_SOURCE_DIR) + "/orders"))
    if (e.path().extension() == ".yaml") v.push_back(e.path().string());
  return v;
}

}  // namespace

// Every product target of the shared ARIAC files and of our orders is reachable on both AGVs by
// the arm on that AGV's side (arm1: agv1, arm2: agv2), also 5 cm off in any direction (the place
// moves the cup to correct a held part's offset), at the grasp and at the pre-grasp above it.
TEST(Reach, EveryAriacTargetIsReachableByTheArmOfItsAgv) {
  int checked = 0;
  for (const auto& path : order_files()) {
    SCOPED_TRACE(path);
    const orders::Trial trial = orders::load_trial(path);
    for (const auto& o : trial.orders)
      for (const auto& p : o.products)
        for (int agv : {1, 2}) {
          Eigen::Vector3d x = L::tray_origin(agv) + p.pose.xyz;
          x.z() += L::part_height(p.type);
          for (const Eigen::Vector2d d :
               {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.05, 0), Eigen::Vector2d(-0.05, 0),
                Eigen::Vector2d(0, 0.05), Eigen::Vector2d(0, -0.05)}) {
            const Eigen::Vector3d y = x + Eigen::Vector3d(d.x(), d.y(), 0);
            EXPECT_TRUE(can_reach(agv, y, 0.12))
                << o.id << " " << p.name << " agv" << agv << " at " << y.transpose();
            EXPECT_FALSE(can_reach(3 - agv, y, 0.12)) << o.id << " " << p.name << " agv" << agv;
          }
          ++checked;
        }
  }
  EXPECT_GT(checked, 40);
}

// The whole tray surface, to its rim, is in reach of its arm.
TEST(Reach, WholeTrayIsReachableByItsArm) {
  for (int agv : {1, 2})
    for (double dx = -L::kTraySizeX / 2; dx <= L::kTraySizeX / 2 + 1e-9; dx += 0.05)
      for (double dy = -L::kTraySizeY / 2; dy <= L::kTraySizeY / 2 + 1e-9; dy += 0.05)
        EXPECT_TRUE(can_reach(agv, L::tray_origin(agv) + Eigen::Vector3d(dx, dy, 0.02)))
            << "agv" << agv << " " << dx << " " << dy;
}
