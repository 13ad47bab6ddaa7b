// Target ghosts (render/ghosts.hpp) on the real cell with the bundled default order: which tray
// shows which shipment, each ghost's state by the scorer's tolerances, and that drawing them
// reads the simulation only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "raekit/orders/parse.hpp"
#include "raekit/render/ghosts.hpp"
#include "raekit/render/renderer.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"
#include "render/pixels.hpp"

using namespace raekit;
using render::GhostState;

namespace {

struct Cell {
  orders::Trial trial = orders::load_trial(std::string(RAEKIT_SOURCE_DIR) + "/orders/default.yaml");
  sim::Cell cell = sim::build_cell(trial, 1);
  sim::World world{cell.model, cell.parts, trial, sim::WorldOptions{.seed = 1}};
  Cell() { (void)world.step(); }  // order_0 (time 0) is announced in the first step
  /// A world pose on tray `agv` at `in_tray` (trays are world-aligned).
  [[nodiscard]] Pose on_tray(int agv, Pose in_tray) const {
    in_tray.xyz += world.tray_pose(agv).xyz;
    return in_tray;
  }
  [[nodiscard]] const orders::Product& product(int k) const { return trial.orders[0].products[k]; }
};

using render::test::green_pixels;

}  // namespace

TEST(Ghosts, TheAnnouncedShipmentIsOnTheFirstFreeTrayAllPending) {
  Cell c;
  const auto shipments = render::announced_shipments(c.world.announcements());
  ASSERT_EQ(shipments.size(), 1u);
  EXPECT_EQ(shipments[0].order, "order_0");
  EXPECT_EQ(shipments[0].destination, "any");
  const auto ghosts = render::target_ghosts(c.world, shipments);
  ASSERT_EQ(ghosts.size(), c.trial.orders[0].products.size());
  for (std::size_t k = 0; k < ghosts.size(); ++k) {
    const auto& g = ghosts[k];
    EXPECT_EQ(g.agv, 1);
    EXPECT_EQ(g.state, GhostState::Pending);
    EXPECT_EQ(g.type, c.product(static_cast<int>(k)).type);
    // Drawn as a body of its type, at the target pose on tray 1.
    ASSERT_GE(g.drawn.body, 0);
    const std::string body = mj_id2name(c.world.model(), mjOBJ_BODY, g.drawn.body);
    EXPECT_EQ(body.rfind(g.type, 0), 0u) << body;
    const Pose want = c.on_tray(1, c.product(static_cast<int>(k)).pose);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(g.drawn.pos[i], want.xyz[i], 1e-12);
    EXPECT_NEAR(g.drawn.mat[1], want.rotation()(0, 1), 1e-12);
    EXPECT_FLOAT_EQ(g.drawn.rgba[3], render::ghost_rgba(GhostState::Pending)[3]);
    EXPECT_LT(g.drawn.rgba[3], 1.0f) << "translucent";
  }
  // An agent that bound the shipment to tray 2 sees it there.
  auto bound = shipments;
  bound[0].agv = 2;
  for (const auto& g : render::target_ghosts(c.world, bound)) EXPECT_EQ(g.agv, 2);
  // Delivered (its AGV back): not drawn; cancelled (updated): not drawn.
  bound[0].delivered = true;
  EXPECT_TRUE(render::target_ghosts(c.world, bound).empty());
  auto cancelled = shipments;
  cancelled[0].cancelled = true;
  EXPECT_TRUE(render::target_ghosts(c.world, cancelled).empty());
}

TEST(Ghosts, StatesFollowTheScorersTolerances) {
  Cell c;
  // part_0: a gear at its target, 2 cm off (inside the 3 cm tolerance): right.
  Pose p0 = c.product(0).pose;
  p0.xyz.x() += 0.02;
  c.world.debug_place_part("gear_part_0", c.on_tray(1, p0));
  // part_1 (gear, yaw pi/2): a gear there with yaw 0 (outside the 0.1 rad yaw test): misaligned.
  Pose p1 = c.product(1).pose;
  p1.rpy.z() = 0.0;
  c.world.debug_place_part("gear_part_1", c.on_tray(1, p1));
  // part_3 (gasket): a gear on it: wrong.
  c.world.debug_place_part("gear_part_2", c.on_tray(1, c.product(3).pose));
  // part_2 (piston rod): a piston rod 5 cm off: nothing there (pending).
  Pose p2 = c.product(2).pose;
  p2.xyz.y() += 0.05;
  const std::string rod = c.cell.parts.parts[c.cell.parts.find("piston_rod_part_0")].name;
  c.world.debug_place_part(rod, c.on_tray(1, p2));
  const auto ghosts =
      render::target_ghosts(c.world, render::announced_shipments(c.world.announcements()));
  ASSERT_EQ(ghosts.size(), 4u);
  EXPECT_EQ(ghosts[0].state, GhostState::Right);
  EXPECT_EQ(ghosts[1].state, GhostState::Misaligned);
  EXPECT_EQ(ghosts[2].state, GhostState::Pending);
  EXPECT_EQ(ghosts[3].state, GhostState::Wrong);
  // The scorer's own test says the same.
  EXPECT_TRUE(metrics::pose_matches(c.product(0).pose, p0));
  EXPECT_FALSE(metrics::pose_matches(c.product(1).pose, p1));
  // Each ghost has its state's colour.
  for (const auto& g : ghosts)
    EXPECT_EQ(g.drawn.rgba, render::ghost_rgba(g.state)) << render::to_string(g.state);
}

TEST(Ghosts, DrawnInTheFrameOnlyTheStateIsUntouched) {
  Cell c;
  // A (silver) piston rod at its target: its ghost is green (gears are green themselves).
  c.world.debug_place_part("piston_rod_part_0", c.on_tray(1, c.product(2).pose));
  const auto ghosts =
      render::drawn(render::target_ghosts(c.world, render::announced_shipments(c.world.announcements())));
  ASSERT_EQ(ghosts.size(), 4u);
  render::RenderOptions ro;
  ro.width = 240;
  ro.height = 360;
  ro.shadows = false;
  ro.samples = 0;
  render::Renderer r(c.world.model(), ro);
  const mjData* d = c.world.data();
  const mjModel* m = c.world.model();
  const std::vector<double> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  const int ncon = d->ncon, ngeom = m->ngeom;
  const render::Image plain = r.render(d, "tray1_top");
  const render::Image with = r.render(d, "tray1_top", nullptr, &ghosts);
  EXPECT_EQ(std::memcmp(qpos.data(), d->qpos, qpos.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(qvel.data(), d->qvel, qvel.size() * sizeof(double)), 0);
  EXPECT_EQ(d->ncon, ncon);
  EXPECT_EQ(m->ngeom, ngeom) << "nothing added to the model";
  // The green ghost shows over the rod; the frame without ghosts has no such green.
  EXPECT_EQ(green_pixels(plain), 0u);
  EXPECT_GT(green_pixels(with), 50u);
  EXPECT_NE(plain.rgb, with.rgb);
  // The split view of both trays.
  const auto names = render::camera_names(m);
  EXPECT_NE(std::find(names.begin(), names.end(), "trays"), names.end());
  const render::Image both = r.render(d, "trays", nullptr, &ghosts);
  EXPECT_EQ(both.width, 240);
  EXPECT_GT(green_pixels(both), 10u);
}
