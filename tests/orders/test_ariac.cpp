// The four real ARIAC 2019 trial files, read in place from RAEKIT_ARIAC_DIR.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit::orders;
constexpr double kPi = std::numbers::pi;

namespace {

Trial ariac(const std::string& name) {
  return load_trial(std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_" + name + ".yaml");
}

int count_bin_parts(const Trial& t, int bin) {
  int n = 0;
  for (const auto& p : plan_parts(t, 0))
    n += p.source == PartInstance::Source::Bin && p.bin == bin;
  return n;
}

const PartInstance* find_part(const std::vector<PartInstance>& parts, const std::string& name) {
  for (const auto& p : parts)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> types(const Order& o) {
  std::vector<std::string> v;
  for (const auto& p : o.products) v.push_back(p.type);
  return v;
}

}  // namespace

TEST(Ariac2019, Final01) {
  const Trial t = ariac("final_01");
  EXPECT_TRUE(t.warnings.empty());
  EXPECT_EQ(t.time_limit, 500.0);
  ASSERT_TRUE(t.random_seed.has_value());
  EXPECT_EQ(*t.random_seed, 1);
  ASSERT_EQ(t.orders.size(), 1u);
  const Order& o = t.orders[0];
  EXPECT_EQ(o.id, "order_0");
  EXPECT_EQ(o.replaces, "");
  EXPECT_EQ(o.condition, AnnouncementCondition::Time);
  EXPECT_EQ(o.condition_value, 0.0);
  EXPECT_EQ(o.shipment_count, 2);
  EXPECT_EQ(o.destinations, (std::vector<std::string>{"any", "any"}));
  EXPECT_EQ(types(o), (std::vector<std::string>{"gasket_part", "gear_part", "piston_rod_part"}));
  EXPECT_EQ(o.loc.line, 16);
  EXPECT_EQ(o.products[1].loc.line, 26);
  // Exact values: the parser must give the same doubles as the literals.
  EXPECT_EQ(o.products[1].name, "part_1");
  EXPECT_EQ(o.products[1].pose.xyz, Eigen::Vector3d(0.18255783516786045, 0.20118881049733323, 0));
  EXPECT_EQ(o.products[1].pose.rpy.z(), 2.019159425978131);
  EXPECT_EQ(o.products[0].pose.rpy.z(), -2.09224130008687);
  EXPECT_FALSE(o.products[1].flipped());
  EXPECT_TRUE(t.belt.empty());
  EXPECT_EQ(t.belt_cycles, 0);
  EXPECT_TRUE(t.insert_models_over_bins);
  EXPECT_TRUE(t.spawn_extra_models);
  ASSERT_EQ(t.bins.size(), 6u);
  for (int b = 1; b <= 6; ++b) EXPECT_EQ(count_bin_parts(t, b), 4) << "bin" << b;
  const auto parts = plan_parts(t, 0);
  EXPECT_EQ(parts.size(), 24u);
  // bin6 comes before bin4/bin5 in the file; naming follows bin number.
  const PartInstance* g4 = find_part(parts, "gasket_part_4");
  ASSERT_NE(g4, nullptr);
  EXPECT_EQ(g4->bin, 6);
  EXPECT_EQ(g4->frame, "bin6");
  const PartInstance* p7 = find_part(parts, "piston_rod_part_7");
  ASSERT_NE(p7, nullptr);
  EXPECT_EQ(p7->bin, 4);
  EXPECT_EQ(find_part(parts, "gear_part_8"), nullptr);
  for (const auto& p : parts) EXPECT_FALSE(p.faulty) << p.name;
}

TEST(Ariac2019, BinGridPosesAndStep) {
  const Trial t = ariac("final_01");
  // bin2 gear: start (0.2, 0.2), end (0.3, 0.3), 2x2: step 0.1, x outer, yaw -pi/4.
  const BinGrid& g = t.bins[1];
  EXPECT_EQ(g.bin, 2);
  EXPECT_EQ(g.type, "gear_part");
  const auto poses = g.poses();
  ASSERT_EQ(poses.size(), 4u);
  const double expect[4][2] = {{0.2, 0.2}, {0.2, 0.3}, {0.3, 0.2}, {0.3, 0.3}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(poses[i].xyz.x(), expect[i][0], 1e-12) << i;
    EXPECT_NEAR(poses[i].xyz.y(), expect[i][1], 1e-12) << i;
    EXPECT_EQ(poses[i].xyz.z(), 0.0);
    EXPECT_DOUBLE_EQ(poses[i].rpy.z(), -kPi / 4);
  }
  // qual_b_1 bin1: 3x3 from (0.1, 0.1) to (0.4, 0.47): step (0.15, 0.185).
  const Trial q = ariac("qual_b_1");
  const auto p9 = q.bins[0].poses();
  ASSERT_EQ(p9.size(), 9u);
  EXPECT_NEAR(p9[1].xyz.y() - p9[0].xyz.y(), 0.185, 1e-12);
  EXPECT_NEAR(p9[3].xyz.x() - p9[0].xyz.x(), 0.15, 1e-12);
  EXPECT_NEAR(p9[8].xyz.x(), 0.4, 1e-12);
  EXPECT_NEAR(p9[8].xyz.y(), 0.47, 1e-12);
  // qual_b_1 bin6: 1x2 pulleys: x has no step (n = 1), y steps the whole range.
  const auto p2 = q.bins[5].poses();
  ASSERT_EQ(p2.size(), 2u);
  EXPECT_NEAR(p2[0].xyz.x(), 0.1, 1e-12);
  EXPECT_NEAR(p2[1].xyz.x(), 0.1, 1e-12);
  EXPECT_NEAR(p2[1].xyz.y(), 0.4, 1e-12);
}

TEST(Ariac2019, QualB1BeltDestinationsFlip) {
  const Trial t = ariac("qual_b_1");
  EXPECT_TRUE(t.warnings.empty());
  ASSERT_EQ(t.orders.size(), 1u);
  const Order& o = t.orders[0];
  EXPECT_EQ(o.destinations, (std::vector<std::string>{"agv1", "agv2"}));
  EXPECT_EQ(types(o),
            (std::vector<std::string>{"gear_part", "pulley_part", "gear_part", "pulley_part"}));
  EXPECT_EQ(t.aliases.at("order_part4"), "pulley_part");
  EXPECT_FALSE(o.products[0].flipped());
  EXPECT_EQ(o.products[1].pose.rpy, Eigen::Vector3d(0, kPi, 0));
  EXPECT_TRUE(o.products[1].flipped());
  EXPECT_DOUBLE_EQ(o.products[2].pose.rpy.z(), 3 * kPi / 4);
  ASSERT_EQ(t.belt.size(), 1u);
  EXPECT_EQ(t.belt[0].type, "pulley_part");
  EXPECT_EQ(t.belt[0].time, 28.0);
  EXPECT_EQ(t.belt[0].pose.xyz, Eigen::Vector3d(0, 0, 0.1));
  EXPECT_DOUBLE_EQ(t.belt[0].pose.rpy.z(), kPi / 8);
  EXPECT_EQ(t.belt_cycles, 10);
  EXPECT_EQ(belt_cycle_period(t), 28.0);
  const auto parts = plan_parts(t, 7);
  std::vector<double> times;
  for (const auto& p : parts)
    if (p.source == PartInstance::Source::Belt) {
      EXPECT_EQ(p.type, "pulley_part");
      EXPECT_EQ(p.frame, "belt");
      times.push_back(p.spawn_time);
    }
  ASSERT_EQ(times.size(), 10u);
  for (int c = 0; c < 10; ++c) EXPECT_DOUBLE_EQ(times[c], 28.0 * (c + 1));
  // 9+4+4+4+4+2 in bins; the two bin pulleys come first, then the belt ones.
  EXPECT_EQ(parts.size(), 27u + 10u);
  EXPECT_EQ(find_part(parts, "pulley_part_1")->source, PartInstance::Source::Bin);
  EXPECT_EQ(find_part(parts, "pulley_part_2")->spawn_time, 28.0);
  EXPECT_EQ(find_part(parts, "pulley_part_11")->spawn_time, 280.0);
}

TEST(Ariac2019, QualB2UpdateDropsBlackout) {
  const Trial t = ariac("qual_b_2");
  EXPECT_TRUE(t.warnings.empty());
  EXPECT_EQ(t.time_limit, 500.0);
  ASSERT_EQ(t.orders.size(), 2u);
  EXPECT_EQ(t.orders[0].destinations, (std::vector<std::string>{"agv1", "agv1"}));
  EXPECT_TRUE(t.orders[1].products[1].pose.rpy.z() == kPi);
  const Order* u = find_order(t, "order_0_update_0");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->replaces, "order_0");
  EXPECT_EQ(u->condition, AnnouncementCondition::UnwantedProducts);
  EXPECT_EQ(u->condition_value, 2.0);
  EXPECT_EQ(u->shipment_count, 2);
  EXPECT_EQ(u->destinations, (std::vector<std::string>{"agv2", "agv2"}));
  EXPECT_EQ(types(*u), (std::vector<std::string>{"disk_part", "piston_rod_part", "disk_part",
                                                 "piston_rod_part"}));
  EXPECT_EQ(u->loc.line, 48);
  ASSERT_EQ(t.drops.size(), 1u);
  const DropRegion& d = t.drops[0];
  EXPECT_EQ(d.name, "above_agv_2");
  EXPECT_EQ(d.frame, "agv2::kit_tray_2");
  EXPECT_EQ(d.min, Eigen::Vector3d(-0.4, -0.4, 0.0));
  EXPECT_EQ(d.max, Eigen::Vector3d(0.4, 0.4, 0.5));
  EXPECT_EQ(d.destination.xyz, Eigen::Vector3d(1, 1, 0.15));
  EXPECT_EQ(d.destination.rpy, Eigen::Vector3d(0, 0, -0.2));
  EXPECT_EQ(d.type, "piston_rod_part");  // via alias order_part2
  ASSERT_TRUE(t.blackout.has_value());
  EXPECT_EQ(t.blackout->product_count, 2);
  EXPECT_EQ(t.blackout->duration, 50.0);
  EXPECT_EQ(count_bin_parts(t, 2), 6);
  EXPECT_EQ(count_bin_parts(t, 3), 6);
  EXPECT_EQ(count_bin_parts(t, 5), 6);
  EXPECT_EQ(count_bin_parts(t, 1), 0);
}

TEST(Ariac2019, NotEnoughProductsFaultyResolved) {
  const Trial t = ariac("sample_not_enough_products");
  EXPECT_EQ(t.time_limit, kDefaultTimeLimit);  // no time_limit key: ARIAC's 500 s
  EXPECT_FALSE(t.spawn_extra_models);
  ASSERT_EQ(t.orders.size(), 1u);
  EXPECT_EQ(t.orders[0].products.size(), 6u);
  EXPECT_EQ(t.orders[0].destinations, (std::vector<std::string>{"any", "any"}));
  EXPECT_EQ(t.faulty, (std::vector<std::string>{"disk_part_126", "disk_part_72"}));
  ASSERT_EQ(t.faulty_locs.size(), 2u);
  EXPECT_EQ(t.faulty_locs[1].line, 79);
  // random_seed 1: ARIAC's disk_part_126 is bin1's second disk, disk_part_72 bin2's first
  // (raekit's disk_part_1 and disk_part_4); both exist, so no faulty warning.
  for (const auto& w : t.warnings) EXPECT_EQ(w.find("faulty"), std::string::npos) << w;
  const FaultyResolution fr = resolve_faulty(t);
  EXPECT_EQ(fr.names, (std::vector<std::string>{"disk_part_1", "disk_part_4"}));
  const auto parts = plan_parts(t, 123);
  int disks = 0, faulty = 0;
  for (const auto& p : parts) {
    disks += p.type == "disk_part";
    faulty += p.faulty;
  }
  EXPECT_EQ(disks, 6);
  EXPECT_EQ(faulty, 2);
  EXPECT_FALSE(find_part(parts, "disk_part_0")->faulty);
  EXPECT_TRUE(find_part(parts, "disk_part_1")->faulty);
  EXPECT_EQ(find_part(parts, "disk_part_1")->bin, 1);
  EXPECT_TRUE(find_part(parts, "disk_part_4")->faulty);
  EXPECT_EQ(find_part(parts, "disk_part_4")->bin, 2);
  EXPECT_FALSE(find_part(parts, "disk_part_5")->faulty);
}

TEST(Ariac2019, AllFourValidate) {
  std::vector<std::string> paths;
  for (const char* n : {"final_01", "qual_b_1", "qual_b_2", "sample_not_enough_products"})
    paths.push_back(std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_" + n + ".yaml");
  std::ostringstream out, err;
  EXPECT_EQ(validate_files(paths, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("ariac2019_final_01.yaml: ok (1 order, 24 parts"), std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("ariac2019_qual_b_2.yaml: ok (2 orders, 18 parts"), std::string::npos)
      << out.str();
  EXPECT_NE(err.str().find("warning: "), std::string::npos);  // e.g. too few piston rods
}
