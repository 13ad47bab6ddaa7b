#include <gtest/gtest.h>

#include "raekit/common/error.hpp"
#include "raekit/sim/events.hpp"
#include "raekit/sim/layout.hpp"

using namespace raekit;
using namespace raekit::sim;
using AC = orders::AnnouncementCondition;

namespace {

orders::Order order(std::string id, AC cond, double value, std::vector<std::string> types,
                    int shipments = 1, std::string replaces = "") {
  orders::Order o;
  o.id = std::move(id);
  o.replaces = std::move(replaces);
  o.condition = cond;
  o.condition_value = value;
  o.shipment_count = shipments;
  for (size_t i = 0; i < types.size(); ++i) {
    orders::Product p;
    p.name = "part_" + std::to_string(i);
    p.type = types[i];
    o.products.push_back(p);
  }
  return o;
}

TrayContents tray(std::vector<std::string> types, std::vector<bool> faulty = {}) {
  TrayContents t;
  for (size_t i = 0; i < types.size(); ++i)
    t.push_back({types[i], i < faulty.size() && faulty[i]});
  return t;
}

/// qual_b_2's orders: order_0 (gaskets + piston rods, 2 shipments) then its update
/// (disks + piston rods) on unwanted_products 2.
std::vector<orders::Order> qual_b_2_orders() {
  return {order("order_0", AC::Time, 0.0,
                {"gasket_part", "piston_rod_part", "gasket_part", "piston_rod_part"}, 2),
          order("order_0_update_0", AC::UnwantedProducts, 2,
                {"disk_part", "piston_rod_part", "disk_part", "piston_rod_part"}, 2, "order_0")};
}

}  // namespace

TEST(OrderAnnouncer, TimeConditionsInFileOrderEachOnce) {
  OrderAnnouncer a({order("order_0", AC::Time, 0.0, {"gear_part"}),
                    order("order_1", AC::Time, 10.0, {"disk_part"})});
  auto r = a.tick(0.0, {});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].order.id, "order_0");
  EXPECT_FALSE(r[0].is_update());
  EXPECT_TRUE(a.tick(5.0, {}).empty());
  EXPECT_TRUE(a.tick(9.999, {}).empty());
  r = a.tick(10.0, {});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].order.id, "order_1");
  EXPECT_DOUBLE_EQ(r[0].time, 10.0);
  EXPECT_TRUE(a.tick(20.0, {}).empty());
  EXPECT_EQ(a.pending(), 0u);
  EXPECT_EQ(a.announced().size(), 2u);
  EXPECT_EQ(a.in_progress().size(), 2u);
}

TEST(OrderAnnouncer, LaterOrdersWaitForTheNextOne) {
  // order_1 is due by time only after order_0 (time 5) is announced.
  OrderAnnouncer a({order("order_0", AC::Time, 5.0, {"gear_part"}),
                    order("order_1", AC::Time, 1.0, {"disk_part"})});
  EXPECT_TRUE(a.tick(2.0, {}).empty());
  auto r = a.tick(5.0, {});
  ASSERT_EQ(r.size(), 2u);  // both at once, in file order
  EXPECT_EQ(r[0].order.id, "order_0");
  EXPECT_EQ(r[1].order.id, "order_1");
}

TEST(OrderAnnouncer, WantedProductsCountsMatchesAgainstTheNextOrder) {
  OrderAnnouncer a({order("order_0", AC::Time, 0.0, {"gear_part", "gear_part", "disk_part"}),
                    order("order_1", AC::WantedProducts, 2, {"gear_part", "pulley_part"})});
  ASSERT_EQ(a.tick(0.0, {}).size(), 1u);
  // Two gears on tray 1, but order_1 wants only one gear: 1 wanted.
  EXPECT_TRUE(a.tick(1.0, {tray({"gear_part", "gear_part"}), tray({})}).empty());
  // A faulty pulley does not count.
  EXPECT_TRUE(a.tick(2.0, {tray({"gear_part", "pulley_part"}, {false, true})}).empty());
  // Wanted products split over two trays do not add up (ARIAC: per tray).
  EXPECT_TRUE(a.tick(3.0, {tray({"gear_part"}), tray({"pulley_part"})}).empty());
  auto r = a.tick(4.0, {tray({"disk_part"}), tray({"pulley_part", "gear_part"})});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].order.id, "order_1");
  EXPECT_DOUBLE_EQ(r[0].time, 4.0);
}

TEST(OrderAnnouncer, UnwantedProductsAndUpdateReplacesItsOrder) {
  OrderAnnouncer a(qual_b_2_orders());
  ASSERT_EQ(a.tick(0.0, {}).size(), 1u);
  // Piston rods are wanted by the update too; one gasket is unwanted.
  EXPECT_TRUE(a.tick(1.0, {tray({"piston_rod_part", "gasket_part", "piston_rod_part"})}).empty());
  // A faulty gasket does not count.
  EXPECT_TRUE(a.tick(2.0, {tray({"gasket_part", "gasket_part"}, {false, true})}).empty());
  // 3 piston rods: the update wants 4 (2 per shipment x 2), so still none unwanted + 1 gasket.
  EXPECT_TRUE(a.tick(3.0, {tray({"piston_rod_part", "piston_rod_part", "piston_rod_part",
                                 "gasket_part"})})
                  .empty());
  auto r = a.tick(4.0, {tray({}), tray({"gasket_part", "piston_rod_part", "gasket_part"})});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].order.id, "order_0_update_0");
  EXPECT_TRUE(r[0].is_update());
  EXPECT_EQ(r[0].order.replaces, "order_0");
  ASSERT_EQ(a.in_progress().size(), 1u);
  EXPECT_EQ(a.in_progress()[0].id, "order_0_update_0");
  EXPECT_EQ(a.in_progress()[0].products[0].type, "disk_part");
  EXPECT_EQ(a.pending(), 0u);
  // Completing by the base id ends it.
  EXPECT_TRUE(a.mark_completed("order_0"));
  EXPECT_TRUE(a.in_progress().empty());
  EXPECT_FALSE(a.mark_completed("order_0"));
}

TEST(OrderAnnouncer, UpdateIdWithoutReplacesStillResolvesAndInterruptsIdleCell) {
  auto orders = qual_b_2_orders();
  orders[1].replaces.clear();
  EXPECT_EQ(base_order_id(orders[1]), "order_0");
  EXPECT_EQ(base_order_id(orders[0]), "order_0");
  OrderAnnouncer a(orders);
  ASSERT_EQ(a.tick(0.0, {}).size(), 1u);
  EXPECT_TRUE(a.tick(1.0, {}).empty());
  // With no order in progress, a product-conditioned order comes at once (ARIAC).
  ASSERT_TRUE(a.mark_completed("order_0"));
  auto r = a.tick(2.0, {});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].order.replaces, "order_0");
}

TEST(OrderAnnouncer, CountWantedRule) {
  const auto next = order("n", AC::WantedProducts, 1, {"gear_part", "disk_part"}, 2);
  const auto c = count_wanted(next, {tray({"gear_part", "gear_part", "gear_part", "pulley_part"}),
                                     tray({"disk_part", "pulley_part", "pulley_part"})});
  EXPECT_EQ(c.wanted, 2);    // tray 1: 2 gears matched (2 shipments x 1 gear)
  EXPECT_EQ(c.unwanted, 2);  // tray 1: 1 gear + 1 pulley; tray 2: 2 pulleys
  EXPECT_EQ(count_wanted(next, {}).wanted, 0);
}

TEST(Frames, ResolveKnownFramesAndRejectUnknown) {
  auto w = try_resolve_frame("world");
  ASSERT_TRUE(w);
  EXPECT_TRUE(w->xyz.isZero());
  auto t2 = try_resolve_frame("agv2::kit_tray_2");
  ASSERT_TRUE(t2);
  EXPECT_TRUE(t2->xyz.isApprox(layout::tray_origin(2)));
  auto t1 = try_resolve_frame("kit_tray_1");
  ASSERT_TRUE(t1);
  EXPECT_TRUE(t1->xyz.isApprox(layout::tray_origin(1)));
  auto b4 = try_resolve_frame("bin4");
  ASSERT_TRUE(b4);
  EXPECT_TRUE(b4->xyz.isApprox(layout::bin_corner(4)));
  for (const char* bad : {"agv1::kit_tray_2", "agv3::kit_tray_3", "kit_tray_0", "bin7", "bin0",
                          "shelf1", "", "World"}) {
    EXPECT_FALSE(try_resolve_frame(bad)) << bad;
  }
  try {
    (void)resolve_frame("agv9::kit_tray_9", "t.yaml", 12);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_NE(std::string(e.what()).find("t.yaml:12: unknown frame 'agv9::kit_tray_9'"),
              std::string::npos);
  }
  EXPECT_TRUE(resolve_frame("agv1::kit_tray_1").xyz.isApprox(layout::tray_origin(1)));
}

TEST(DropRegion, QualB2RegionAboveAgv2) {
  orders::DropRegion r;
  r.name = "above_agv_2";
  r.frame = "agv2::kit_tray_2";
  r.min = {-0.4, -0.4, 0.0};
  r.max = {0.4, 0.4, 0.5};
  r.destination.xyz = {1, 1, 0.15};
  r.destination.rpy = {0, 0, -0.2};
  r.type = "piston_rod_part";
  const Pose f = resolve_frame(r.frame);
  const Eigen::Vector3d c = layout::tray_origin(2);
  EXPECT_TRUE(in_drop_region(r, f, c + Eigen::Vector3d(0, 0, 0.2)));
  EXPECT_TRUE(in_drop_region(r, f, c + Eigen::Vector3d(0.39, -0.39, 0.49)));
  EXPECT_TRUE(in_drop_region(r, f, c + Eigen::Vector3d(0.4, 0.4, 0.0)));  // boundary inside
  EXPECT_FALSE(in_drop_region(r, f, c + Eigen::Vector3d(0.41, 0, 0.2)));
  EXPECT_FALSE(in_drop_region(r, f, c + Eigen::Vector3d(0, -0.41, 0.2)));
  EXPECT_FALSE(in_drop_region(r, f, c + Eigen::Vector3d(0, 0, 0.51)));
  EXPECT_FALSE(in_drop_region(r, f, c + Eigen::Vector3d(0, 0, -0.01)));
  EXPECT_FALSE(in_drop_region(r, f, layout::tray_origin(1) + Eigen::Vector3d(0, 0, 0.2)));
  const Pose d = drop_destination_world(r, f);
  EXPECT_TRUE(d.xyz.isApprox(c + Eigen::Vector3d(1, 1, 0.15)));
  EXPECT_NEAR(d.rpy.z(), -0.2, 1e-12);
}

TEST(DropRegion, RotatedFrame) {
  orders::DropRegion r;
  r.min = {0.0, -0.1, 0.0};
  r.max = {1.0, 0.1, 0.1};
  r.destination.xyz = {0.5, 0, 0};
  Pose f;
  f.xyz = {1, 2, 0};
  f.rpy = {0, 0, M_PI / 2};  // the frame's x is the world's y
  EXPECT_TRUE(in_drop_region(r, f, {1.0, 2.5, 0.05}));
  EXPECT_FALSE(in_drop_region(r, f, {1.5, 2.0, 0.05}));
  EXPECT_TRUE(drop_destination_world(r, f).xyz.isApprox(Eigen::Vector3d(1, 2.5, 0)));
}

TEST(BlackoutTimer, StartsOnceAtProductCountAndLastsDuration) {
  BlackoutTimer none;
  EXPECT_FALSE(none.update(0.0, 100));
  EXPECT_FALSE(none.triggered());

  BlackoutTimer t(orders::SensorBlackout{2, 50.0, {}});
  EXPECT_FALSE(t.update(1.0, 0));
  EXPECT_FALSE(t.update(2.0, 1));
  EXPECT_TRUE(t.update(3.0, 2));
  EXPECT_TRUE(t.triggered());
  ASSERT_TRUE(t.start_time());
  EXPECT_DOUBLE_EQ(*t.start_time(), 3.0);
  EXPECT_TRUE(t.update(20.0, 0));  // removing products does not end it
  EXPECT_TRUE(t.update(53.0, 2));  // elapsed == duration: still on
  EXPECT_FALSE(t.update(53.01, 2));
  EXPECT_FALSE(t.active());
  EXPECT_FALSE(t.update(60.0, 4));  // only once
  EXPECT_DOUBLE_EQ(*t.start_time(), 3.0);

  BlackoutTimer zero(orders::SensorBlackout{0, 50.0, {}});  // product_count 0: never (ARIAC)
  EXPECT_FALSE(zero.update(1.0, 5));
}

TEST(TimeLimit, ExpiresAfterTheLimitAndNeverWhenNegative) {
  TimeLimit none;
  EXPECT_FALSE(none.expired(1e9));
  TimeLimit minus(-1.0);
  EXPECT_FALSE(minus.expired(1e9));
  TimeLimit l(500.0);
  EXPECT_FALSE(l.expired(0.0));
  EXPECT_FALSE(l.expired(500.0));
  EXPECT_TRUE(l.expired(500.001));
  EXPECT_DOUBLE_EQ(l.limit(), 500.0);
}
