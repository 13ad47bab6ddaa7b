// Parsing beyond the ARIAC 2019 files: 2017 keys, 2020 warnings, our raekit: key, default.yaml.
#include <gtest/gtest.h>

#include <numbers>

#include "raekit/common/error.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit::orders;

namespace {
std::string data(const std::string& rel) {
  return std::string(RAEKIT_SOURCE_DIR) + "/" + rel;
}
}  // namespace

TEST(Parse, Ariac2017Keys) {
  const Trial t = load_trial(data("tests/data/orders/ariac2017_style.yaml"));
  ASSERT_EQ(t.orders.size(), 2u);
  EXPECT_EQ(t.orders[0].shipment_count, 1);            // kit_count
  EXPECT_EQ(t.orders[0].products[0].type, "gear_part");  // parts + alias
  EXPECT_EQ(t.orders[1].condition, AnnouncementCondition::WantedProducts);  // wanted_parts
  EXPECT_EQ(t.orders[1].condition_value, 1.0);
  EXPECT_EQ(t.orders[1].shipment_count, 1);  // default
  EXPECT_TRUE(t.orders[1].products[0].flipped());  // roll = pi
  ASSERT_EQ(t.belt.size(), 2u);  // belt_parts, sorted by time
  EXPECT_EQ(t.belt[0].type, "gear_part");
  EXPECT_EQ(t.belt[0].time, 2.5);
  EXPECT_EQ(t.belt[1].time, 5.0);
  EXPECT_EQ(t.belt_cycles, 2);
  ASSERT_EQ(t.spawns.size(), 1u);
  EXPECT_EQ(t.spawns[0].frame, "world");
  EXPECT_EQ(t.spawns[0].name, "spare_gear");
  EXPECT_EQ(t.spawns[0].pose.xyz, Eigen::Vector3d(1.0, 2.0, 0.9));
  ASSERT_EQ(t.drops.size(), 1u);
  EXPECT_EQ(t.drops[0].frame, "world");          // default
  EXPECT_EQ(t.drops[0].type, "gear_part");       // part_type_to_drop via alias
  EXPECT_EQ(t.raekit.faulty_fraction, 0.25);
  EXPECT_EQ(t.raekit.belt_jitter, 0.5);
  EXPECT_EQ(t.raekit.default_engine, "rae-plan");
  EXPECT_EQ(t.raekit.belt_speed, 0.2);  // untouched default
  EXPECT_EQ(t.time_limit, 300.0);

  // Naming: 3 bin gears, the spawned gear, then belt by time over 2 cycles (period 5 s).
  const auto parts = nominal_parts(t);
  std::vector<std::string> names;
  for (const auto& p : parts) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gear_part_0", "gear_part_1", "gear_part_2",
                                             "gear_part_3", "gear_part_4", "pulley_part_0",
                                             "gear_part_5", "pulley_part_1"}));
  EXPECT_EQ(parts[3].source, PartInstance::Source::Spawn);
  EXPECT_EQ(parts[6].spawn_time, 7.5);
  // faulty_parts [gear_part_2, gear_part_2, gear_part_9]: ARIAC's gear_part_2 is the first bin
  // gear (its spawned gear comes first in Python 2.7's dict order, as gear_part_1); the duplicate
  // is warned, and no gear is ARIAC's gear_part_9.
  const FaultyResolution fr = resolve_faulty(t);
  EXPECT_EQ(fr.names, (std::vector<std::string>{"gear_part_0"}));
  EXPECT_EQ(parts[0].ariac_name, "gear_part_2");
  EXPECT_EQ(parts[3].ariac_name, "gear_part_1");
  EXPECT_EQ(parts[4].ariac_name, "gear_part_clone_0");  // a 2017 file: belt parts are clones
  ASSERT_EQ(fr.warnings.size(), 2u);
  EXPECT_NE(fr.warnings[1].find("ariac2017_style.yaml:57: faulty part 'gear_part_9' marks no "
                                "part"),
            std::string::npos)
      << fr.warnings[1];
  EXPECT_NE(fr.warnings[0].find("ariac2017_style.yaml:56: faulty part 'gear_part_2' is listed "
                                "twice"),
            std::string::npos)
      << fr.warnings[0];
}

TEST(Parse, UnmodelledKeysWarn) {
  const std::string path = data("tests/data/orders/warn_2020_keys.yaml");
  const Trial t = load_trial(path);
  EXPECT_EQ(t.warnings,
            (std::vector<std::string>{
                path + ":7: key 'shelf_layout' in the top level is not modelled by raekit (2019 "
                       "kitting cell); ignored",
                path + ":5: option 'insert_models_over_shelves' is not modelled by raekit (2019 "
                       "kitting cell); ignored",
                path + ":29: models_over_bins.bin9: the cell has bin1..bin6 (ARIAC 2017 had 8, "
                       "2020 16); its parts are put in bin1, which the file leaves empty"}));
  EXPECT_EQ(t.time_limit, -1.0);
  EXPECT_EQ(t.year, 2020);
  EXPECT_EQ(t.year_reason, "options.insert_models_over_shelves (line 5)");
  ASSERT_EQ(t.bins.size(), 2u);  // bin9 moved to bin1, the lowest bin the file leaves empty
  EXPECT_EQ(t.bins[1].bin, 1);
  EXPECT_EQ(t.bins[1].key, "bin9");
  EXPECT_EQ(t.bins[0].rpy, Eigen::Vector3d::Zero());  // rpy defaults
  EXPECT_EQ(t.orders[0].condition, AnnouncementCondition::WantedProducts);
  EXPECT_EQ(t.orders[0].products[0].pose.rpy.x(), 0.0);
  EXPECT_DOUBLE_EQ(t.orders[0].products[0].pose.rpy.z(), std::numbers::pi / 2);
  std::ostringstream out, err;
  EXPECT_EQ(validate_files({path}, out, err), 0);
  EXPECT_NE(err.str().find("warning: " + path + ":7: key 'shelf_layout'"), std::string::npos);
  EXPECT_EQ(out.str(), path + ": ok (1 order, 7 parts, 1 product wanted, 0 on the belt, 0 faulty, "
                              "3 warnings, ARIAC 2020)\n");
  std::ostringstream qout, qerr;
  EXPECT_EQ(validate_files({path}, qout, qerr, ValidateOptions{.quiet = true}), 0);
  EXPECT_EQ(qout.str(), "");
  EXPECT_EQ(qerr.str(), "");
}

TEST(Parse, DefaultOrder) {
  const Trial t = load_trial(data("orders/default.yaml"));
  EXPECT_TRUE(t.warnings.empty());
  ASSERT_EQ(t.orders.size(), 1u);
  EXPECT_EQ(t.orders[0].shipment_count, 1);
  EXPECT_EQ(t.orders[0].destinations, (std::vector<std::string>{"any"}));
  EXPECT_EQ(t.orders[0].products.size(), 4u);
  EXPECT_EQ(t.time_limit, 500.0);
  const auto parts = plan_parts(t, 1);
  std::map<std::string, int> have, want;
  for (const auto& p : parts) ++have[p.type];
  for (const auto& p : t.orders[0].products) ++want[p.type];
  EXPECT_EQ(want.size(), 3u);
  for (const auto& [type, n] : want) EXPECT_GE(have[type], n) << type;  // feasible from the bins
  for (const auto& p : parts) {
    EXPECT_EQ(p.source, PartInstance::Source::Bin);
    EXPECT_FALSE(p.faulty);
    // Inside the 0.6 m bin.
    EXPECT_GE(p.pose.xyz.x(), 0.0);
    EXPECT_LE(p.pose.xyz.x(), 0.6);
    EXPECT_GE(p.pose.xyz.y(), 0.0);
    EXPECT_LE(p.pose.xyz.y(), 0.6);
  }
  const ExperimentSettings defaults;
  EXPECT_EQ(t.raekit.sensor_pos_noise, defaults.sensor_pos_noise);
  EXPECT_EQ(t.raekit.belt_speed, defaults.belt_speed);
}

TEST(Parse, SettingsValidate) {
  ExperimentSettings s;
  EXPECT_NO_THROW(s.validate());
  s.grip_slip_prob = 1.0;
  EXPECT_NO_THROW(s.validate());
  s.grip_slip_prob = 1.01;
  EXPECT_THROW(s.validate(), raekit::InputError);
  s = {};
  s.belt_speed = -0.1;
  EXPECT_THROW(s.validate(), raekit::InputError);
  s = {};
  s.faulty_fraction = -0.5;
  EXPECT_THROW(s.validate(), raekit::InputError);
  EXPECT_EQ(check_setting("sensor_rot_noise", 0.02), "");
  EXPECT_NE(check_setting("sensor_rot_noise", -0.02), "");
  EXPECT_NE(check_setting("nope", 1), "");
}

TEST(Parse, FlippedThreshold) {
  Product p;
  EXPECT_FALSE(p.flipped());
  p.pose.rpy = {0, std::numbers::pi - 0.05, 0};
  EXPECT_TRUE(p.flipped());
  p.pose.rpy = {-std::numbers::pi + 0.05, 0, 0};
  EXPECT_TRUE(p.flipped());
  p.pose.rpy = {0, std::numbers::pi - 0.15, 0};
  EXPECT_FALSE(p.flipped());
  p.pose.rpy = {0, 0, std::numbers::pi};  // yaw only: not flipped
  EXPECT_FALSE(p.flipped());
  EXPECT_TRUE(is_part_type("pulley_part"));
  EXPECT_FALSE(is_part_type("order_part1"));
}
