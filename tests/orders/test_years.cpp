// ARIAC's trial files of 2017-2020 (read in place from RAEKIT_ARIAC_DIR/<year>/), and what each
// year's format needs from the parser: coloured types, bins the cell lacks, drop corners in
// either order, free-form options, repeated keys, the default time limit and Trial::year.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "raekit/common/error.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit::orders;

namespace {

const std::string kDir = RAEKIT_ARIAC_DIR;

/// Every *.yaml of a year's folder, sorted (and, for 2019, the four ariac2019_*.yaml files of the
/// top folder, which are 2019's final_01, qual_b_1, qual_b_2 and sample_not_enough_products).
std::vector<std::string> year_files(int year) {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::directory_iterator(kDir + "/" + std::to_string(year)))
    if (e.path().extension() == ".yaml") v.push_back(e.path().string());
  if (year == 2019)
    for (const char* n : {"final_01", "qual_b_1", "qual_b_2", "sample_not_enough_products"})
      v.push_back(kDir + "/ariac2019_" + n + ".yaml");
  std::sort(v.begin(), v.end());
  return v;
}

std::string base(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// The genuinely malformed files, and the exact `line: message` start each one gets. Why each is
// malformed: README.md, "ARIAC years".
const std::string kNoOrders = "1: no 'orders' key: an order file needs at least one order";
const std::string kPart4 = "names unknown part type 'part4'";
const std::map<int, std::map<std::string, std::string>> kRejected = {
    {2017,
     {{"comp_conf1.yaml", "60: alias 'belt_model_type2' " + kPart4},
      {"drop_test.yaml", "35: alias 'order_part1' " + kPart4},
      {"sample.yaml", "13: belt_parts.part4: unknown part type 'part4'"},
      {"sample_scenario1.yaml", "9: alias 'order_part1' names unknown part type 'part3'"},
      {"sample_scenario2.yaml", "10: alias 'order_part1' names unknown part type 'part3'"},
      {"sample_scenario3.yaml", "10: alias 'order_part1' names unknown part type 'part3'"},
      {"test_fill_demo_tray.yaml", kNoOrders},
      {"test_minimal_sample_unthrottled.yaml", "15: belt_parts.part4: unknown part type 'part4'"}}},
    {2018,
     {{"test_fill_demo_shipment.yaml", kNoOrders},
      {"test_product_drop_over_bins.yaml", kNoOrders},
      {"test_product_drop_over_box.yaml", kNoOrders},
      {"test_sensor_blackout.yaml", kNoOrders}}},
    {2019,
     {{"test_product_drop_over_bins.yaml", kNoOrders},
      {"test_product_drop_over_box.yaml", kNoOrders}}},
    {2020,
     {{"test_product_drop_over_bins.yaml", kNoOrders},
      {"test_product_drop_over_box.yaml", kNoOrders}}},
};

void check_year(int year, std::size_t files, std::size_t accepted) {
  const auto paths = year_files(year);
  ASSERT_EQ(paths.size(), files) << "the shared " << year << " folder changed";
  const auto& rejected = kRejected.at(year);
  std::size_t ok = 0;
  for (const auto& p : paths) {
    std::ostringstream out, err;
    const int rc = validate_files({p}, out, err, ValidateOptions{.quiet = true});
    const auto it = rejected.find(base(p));
    if (it == rejected.end()) {
      EXPECT_EQ(rc, 0) << err.str();
      EXPECT_EQ(err.str(), "");
      if (rc != 0) continue;
      ++ok;
      // Each accepted file is recognised as its own year's format.
      const Trial t = load_trial(p);
      EXPECT_EQ(t.year, year) << p << ": " << t.year_reason;
      EXPECT_GT(t.time_limit == -1.0 ? 1.0 : t.time_limit, 0.0) << p;
    } else {
      EXPECT_EQ(rc, raekit::kExitBadInput) << p;
      EXPECT_EQ(err.str().rfind(p + ":" + it->second, 0), 0u) << err.str();
    }
  }
  EXPECT_EQ(ok, accepted);
  EXPECT_EQ(ok + rejected.size(), files);
}

/// A small valid 2019-style file with `extra` appended (top-level keys).
std::string order_with(const std::string& extra) {
  return "orders:\n"
         "  order_0:\n"
         "    announcement_condition: time\n"
         "    announcement_condition_value: 0\n"
         "    products:\n"
         "      part_0:\n"
         "        type: gear_part\n"
         "        pose: {xyz: [0.1, 0.1, 0]}\n" +
         extra;
}
const char* kGearBin1 =
    "models_over_bins:\n"
    "  bin1:\n"
    "    models:\n"
    "      gear_part: {xyz_start: [0.1, 0.1, 0], xyz_end: [0.2, 0.2, 0], num_models_x: 1, "
    "num_models_y: 1}\n";

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_trial(yaml, "inline.yaml");
  } catch (const raekit::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(AriacYears, Validate2017) { check_year(2017, 34, 26); }
TEST(AriacYears, Validate2018) { check_year(2018, 33, 29); }
TEST(AriacYears, Validate2019) { check_year(2019, 19, 17); }
TEST(AriacYears, Validate2020) { check_year(2020, 23, 21); }

TEST(AriacYears, Final2017BinsSevenAndEightMove) {
  // final01 fills bins 5..8: 7 and 8 go to bins 1 and 2, which it leaves empty.
  const std::string p = kDir + "/2017/final01.yaml";
  const Trial t = load_trial(p);
  EXPECT_EQ(t.year, 2017);
  EXPECT_EQ(t.year_reason, "options.fill_demo_tray (line 9)");
  EXPECT_EQ(t.time_limit, 500.0);
  ASSERT_EQ(t.bins.size(), 4u);
  std::vector<std::pair<std::string, int>> where;
  for (const auto& g : t.bins) where.emplace_back(g.key, g.bin);
  EXPECT_EQ(where, (std::vector<std::pair<std::string, int>>{
                       {"bin5", 5}, {"bin6", 6}, {"bin7", 1}, {"bin8", 2}}));
  EXPECT_EQ(t.bins[2].type, "disk_part");
  EXPECT_EQ(t.warnings[1], p + ":53: models_over_bins.bin7: the cell has bin1..bin6 (ARIAC 2017 "
                               "had 8, 2020 16); its parts are put in bin1, which the file "
                               "leaves empty");
  // The wanted gear and piston rod are in the cell, and so are the disks and pulleys.
  std::map<std::string, int> have;
  for (const auto& part : plan_parts(t, 0)) ++have[part.type];
  EXPECT_EQ(have, (std::map<std::string, int>{
                      {"disk_part", 4}, {"gear_part", 16}, {"piston_rod_part", 4},
                      {"pulley_part", 4}}));
}

TEST(AriacYears, Qual2020Colours) {
  const std::string p = kDir + "/2020/qual_a_1.yaml";
  const Trial t = load_trial(p);
  EXPECT_EQ(t.year, 2020);
  EXPECT_EQ(t.year_reason, "options.insert_models_over_shelves (line 16)");
  EXPECT_EQ(t.time_limit, -1.0);
  EXPECT_EQ(t.aliases.at("order_part1"), "pulley_part_green");
  const Order& o = t.orders[0];
  ASSERT_EQ(o.products.size(), 3u);
  EXPECT_EQ(o.products[0].type, "pulley_part");
  EXPECT_EQ(o.products[0].colour, "green");
  EXPECT_EQ(o.products[2].type, "gear_part");
  EXPECT_EQ(o.products[2].colour, "red");
  ASSERT_EQ(t.bins.size(), 2u);
  EXPECT_EQ(t.bins[1].type, "gear_part");
  EXPECT_EQ(t.bins[1].colour, "red");
  // The green gear is only on a shelf, which is not modelled: said, not silently lost.
  EXPECT_NE(std::find(t.warnings.begin(), t.warnings.end(),
                      p + ":29: orders.order_0 wants 1 gear_part_green over its shipments but "
                          "the cell has 0 (models_over_shelves has 10 more, not modelled)"),
            t.warnings.end());
}

TEST(AriacYears, Qual2020RepeatedBeltKeyAndNestedBlackout) {
  const std::string p = kDir + "/2020/qual_a_2.yaml";
  const Trial t = load_trial(p);
  // belt_models lists piston_rod_part_red twice: PyYAML keeps the later (4.0 s), as we do.
  ASSERT_EQ(t.belt.size(), 1u);
  EXPECT_EQ(t.belt[0].time, 4.0);
  EXPECT_EQ(t.belt[0].colour, "red");
  EXPECT_EQ(t.belt_cycles, 3);
  EXPECT_FALSE(t.blackout.has_value());  // drops.sensor_blackout: gear.py ignores it
  ASSERT_EQ(t.drops.size(), 2u);
  EXPECT_EQ(t.drops[0].type, "gasket_part");
  EXPECT_EQ(t.drops[0].colour, "red");
  auto has = [&](const std::string& w) {
    return std::find(t.warnings.begin(), t.warnings.end(), w) != t.warnings.end();
  };
  EXPECT_TRUE(has(p + ":103: duplicate key 'piston_rod_part_red' in belt_models (first at line "
                      "98): the later value is used, as ARIAC's YAML reader does"));
  EXPECT_TRUE(has(p + ":137: drops.sensor_blackout is ignored, as ARIAC's gear.py ignores it (it "
                      "reads only drops.drop_regions; a blackout belongs at the top level)"));
}

TEST(AriacYears, Final2018RpyWithTwoNumbers) {
  const std::string p = kDir + "/2018/final14.yaml";
  const Trial t = load_trial(p);
  EXPECT_EQ(t.year, 2018);
  EXPECT_EQ(t.year_reason, "options.fill_demo_shipment (line 3)");
  const Product& pr = t.orders[1].products[3];
  EXPECT_EQ(pr.loc.line, 65);
  EXPECT_EQ(pr.pose.rpy, Eigen::Vector3d::Zero());
  EXPECT_EQ(pr.pose.xyz, Eigen::Vector3d(-0.15, 0.15, 0));
  EXPECT_EQ(t.warnings.back(), p + ":69: orders.order_1.products.part_3.pose.rpy has 2 numbers: "
                                   "read as [roll, pitch] with yaw 0");
}

// ---- the rules, on small files ----

TEST(Years, DetectionRuleAndPrecedence) {
  auto year = [](const std::string& yaml) { return parse_trial(yaml, "y.yaml").year; };
  auto reason = [](const std::string& yaml) { return parse_trial(yaml, "y.yaml").year_reason; };
  const std::string plain = order_with(kGearBin1);
  EXPECT_EQ(year(plain), 2019);  // nothing older or newer: 2019's format
  EXPECT_EQ(reason(plain), "");
  // 2017: its spellings, fill_demo_tray, the arm key.
  std::string k17 = plain;
  k17.replace(k17.find("products:"), 9, "parts:");
  EXPECT_EQ(year(k17), 2017);
  EXPECT_EQ(reason(k17), "orders.order_0.parts (line 5)");
  EXPECT_EQ(year(plain + "arm: {type: ur10}\n"), 2017);
  EXPECT_EQ(year(plain + "faulty_parts: [gear_part_1]\n"), 2017);
  // 2018: its shipping-box options.
  EXPECT_EQ(year(plain + "options: {fill_demo_shipment: false}\n"), 2018);
  EXPECT_EQ(year(plain + "options: {insert_shipping_boxes: true}\n"), 2018);
  // start_box_at_belt_center alone is not 2018's: 2019's sample_sensor_blackout kept it.
  EXPECT_EQ(year(plain + "options: {start_box_at_belt_center: false}\n"), 2019);
  // 2020: colours, shelves; before every other year's marks.
  std::string coloured = plain;
  coloured.replace(coloured.find("type: gear_part"), 15, "type: gear_part_blue");
  EXPECT_EQ(year(coloured), 2020);
  EXPECT_EQ(reason(coloured), "a coloured part type (line 7)");
  EXPECT_EQ(year(coloured + "options: {fill_demo_shipment: false}\n"), 2020);
  EXPECT_EQ(year(k17 + "shelf_layout: {row_1: [0]}\n"), 2020);
  EXPECT_EQ(year(k17 + "options: {fill_demo_shipment: false}\n"), 2017);
}

TEST(Years, ColourSplitAndEveryPlace) {
  EXPECT_EQ(split_part_type("gear_part")->colour, "");
  EXPECT_EQ(split_part_type("pulley_part_red")->type, "pulley_part");
  EXPECT_EQ(split_part_type("pulley_part_red")->colour, "red");
  EXPECT_FALSE(split_part_type("pulley_part_purple"));
  EXPECT_FALSE(split_part_type("red"));
  EXPECT_FALSE(split_part_type("_red"));
  EXPECT_EQ(ariac_type("disk_part", "blue"), "disk_part_blue");
  EXPECT_EQ(ariac_type("disk_part", ""), "disk_part");
  const Trial t = parse_trial(
      "options: {model_type_aliases: {p1: disk_part_green}}\n"
      "orders:\n"
      "  order_0:\n"
      "    announcement_condition: time\n"
      "    announcement_condition_value: 0\n"
      "    products:\n"
      "      part_0: {type: p1, pose: {xyz: [0, 0, 0]}}\n"
      "      part_1: {type: gear_part, pose: {xyz: [0.1, 0, 0]}}\n"
      "models_over_bins:\n"
      "  bin2:\n"
      "    models:\n"
      "      p1: {xyz_start: [0.1, 0.1, 0], xyz_end: [0.2, 0.2, 0], num_models_x: 1, "
      "num_models_y: 1}\n"
      "      gear_part_red: {xyz_start: [0.3, 0.3, 0], xyz_end: [0.3, 0.3, 0], num_models_x: 1, "
      "num_models_y: 1}\n"
      "belt_models:\n"
      "  pulley_part_blue:\n"
      "    2.0: {pose: {xyz: [0, 0, 0]}}\n"
      "models_to_spawn:\n"
      "  world:\n"
      "    models:\n"
      "      extra: {type: gasket_part_green, pose: {xyz: [1, 2, 1]}}\n"
      "drops:\n"
      "  drop_regions:\n"
      "    d: {min: {xyz: [0, 0, 0]}, max: {xyz: [1, 1, 1]}, destination: {xyz: [0, 0, 0]}, "
      "product_type_to_drop: p1}\n",
      "c.yaml");
  const auto& pr = t.orders[0].products;
  EXPECT_EQ(pr[0].type + "/" + pr[0].colour, "disk_part/green");
  EXPECT_EQ(pr[1].type + "/" + pr[1].colour, "gear_part/");
  EXPECT_EQ(t.bins[0].type + "/" + t.bins[0].colour, "disk_part/green");
  EXPECT_EQ(t.bins[1].type + "/" + t.bins[1].colour, "gear_part/red");
  EXPECT_EQ(t.belt[0].type + "/" + t.belt[0].colour, "pulley_part/blue");
  EXPECT_EQ(t.spawns[0].type + "/" + t.spawns[0].colour, "gasket_part/green");
  EXPECT_EQ(t.drops[0].type + "/" + t.drops[0].colour, "disk_part/green");
  EXPECT_EQ(t.year, 2020);
  // A wanted colourless gear takes a gear of any colour: no missing-part warning.
  EXPECT_TRUE(t.warnings.empty()) << t.warnings[0];
  EXPECT_NE(error_of(order_with("").replace(order_with("").find("gear_part"), 9,
                                            "gear_part_pink")),
            "");
  EXPECT_NE(error_of(order_with("").replace(order_with("").find("gear_part"), 9,
                                            "gear_part_pink"))
                .find("inline.yaml:7: orders.order_0.products.part_0.type: unknown part type "
                      "'gear_part_pink'"),
            std::string::npos);
}

TEST(Years, BinsAboveSixTakeFreeBinsInNumberOrder) {
  auto grid = [](const char* bin) {
    return std::string("  ") + bin +
           ":\n    models:\n      gear_part: {xyz_start: [0.1, 0.1, 0], xyz_end: [0.2, 0.2, 0], "
           "num_models_x: 2, num_models_y: 1}\n";
  };
  // Bins 7 and 8 need a year whose cell had them: 2020 here (a coloured alias target; the key
  // comes last, so the lines above stay). As a 2019 file, bin8 is an error at its line.
  const std::string bins =
      "models_over_bins:\n" + grid("bin8") + grid("bin1") + grid("bin7") + grid("bin2");
  EXPECT_EQ(error_of(order_with(bins)).rfind("inline.yaml:10: models_over_bins: bin8 is not a bin "
                                             "of ARIAC 2019's cell (bin1..bin6",
                                             0),
            0u)
      << error_of(order_with(bins));
  const Trial t =
      parse_trial(order_with(bins + "options:\n  model_type_aliases: {x: gear_part_red}\n"),
                  "b.yaml");
  EXPECT_EQ(t.year, 2020);
  std::vector<std::pair<std::string, int>> where;
  for (const auto& g : t.bins) where.emplace_back(g.key, g.bin);
  EXPECT_EQ(where, (std::vector<std::pair<std::string, int>>{
                       {"bin8", 4}, {"bin1", 1}, {"bin7", 3}, {"bin2", 2}}));
  EXPECT_EQ(t.bin_keys, (std::vector<std::string>{"bin8", "bin1", "bin7", "bin2"}));
  EXPECT_EQ(t.warnings, (std::vector<std::string>{
                            "b.yaml:10: models_over_bins.bin8: the cell has bin1..bin6 (ARIAC "
                            "2017 had 8, 2020 16); its parts are put in bin4, which the file "
                            "leaves empty",
                            "b.yaml:16: models_over_bins.bin7: the cell has bin1..bin6 (ARIAC "
                            "2017 had 8, 2020 16); its parts are put in bin3, which the file "
                            "leaves empty"}));
  EXPECT_EQ(plan_parts(t, 0).size(), 8u);
  // Seven filled bins cannot fit in six: an error at the first bin left over.
  std::string seven = "models_over_bins:\n";
  for (const char* b : {"bin1", "bin2", "bin3", "bin4", "bin5", "bin6", "bin12"}) seven += grid(b);
  EXPECT_EQ(error_of(order_with(seven)),
            "inline.yaml:28: models_over_bins.bin12: the cell has six bins and the file already "
            "fills all six; no bin is left for it");
  EXPECT_NE(error_of(order_with("models_over_bins:\n" + grid("bin17")))
                .find("no ARIAC year had 'bin17'"),
            std::string::npos);
}

TEST(Years, DropCornersInEitherOrder) {
  const std::string p = std::string(RAEKIT_SOURCE_DIR) + "/tests/data/orders/drop_corners_swapped.yaml";
  const Trial t = load_trial(p);
  ASSERT_EQ(t.drops.size(), 1u);
  EXPECT_EQ(t.drops[0].min, Eigen::Vector3d(-0.4, -0.4, 0.0));
  EXPECT_EQ(t.drops[0].max, Eigen::Vector3d(0.4, 0.4, 0.5));
  EXPECT_TRUE(t.warnings.empty());
  const Trial flat = parse_trial(
      order_with(std::string(kGearBin1) +
                 "drops:\n  drop_regions:\n    d: {min: {xyz: [0, 0, 0.3]}, max: {xyz: [1, 1, "
                 "0.3]}, destination: {xyz: [0, 0, 0]}, product_type_to_drop: gear_part}\n"),
      "f.yaml");
  EXPECT_EQ(flat.warnings, (std::vector<std::string>{
                               "f.yaml:15: drops.drop_regions.d: min.xyz[2] = max.xyz[2] = 0.3: "
                               "the region has no volume and never drops a part"}));
}

TEST(Years, OptionsAreFreeForm) {
  const Trial t = parse_trial(
      order_with(std::string(kGearBin1) +
                 "options:\n  fill_demo_tray: false\n  no_such_option: 3\n  disable_shadows: "
                 "true\n"),
      "o.yaml");
  EXPECT_EQ(t.warnings, (std::vector<std::string>{
                            "o.yaml:14: option 'fill_demo_tray' is not modelled by raekit (2019 "
                            "kitting cell); ignored",
                            "o.yaml:15: option 'no_such_option' is not modelled by raekit (2019 "
                            "kitting cell); ignored"}));
  // A known option's value is still checked.
  EXPECT_EQ(error_of(order_with("options: {insert_models_over_bins: maybe}\n")),
            "inline.yaml:9: options.insert_models_over_bins must be true or false, got 'maybe'");
}

TEST(Years, RepeatedKeyLaterWins) {
  const Trial t = parse_trial(order_with(std::string(kGearBin1) + "time_limit: 100\n"
                                                                  "time_limit: 200\n"),
                              "d.yaml");
  EXPECT_EQ(t.time_limit, 200.0);
  EXPECT_EQ(t.top_keys, (std::vector<std::string>{"orders", "models_over_bins", "time_limit"}));
  EXPECT_EQ(t.warnings, (std::vector<std::string>{
                            "d.yaml:14: duplicate key 'time_limit' in the top level (first at "
                            "line 13): the later value is used, as ARIAC's YAML reader does"}));
}

TEST(Years, TimeLimitDefaultIsAriacs) {
  EXPECT_EQ(parse_trial(order_with(kGearBin1), "t.yaml").time_limit, kDefaultTimeLimit);
  EXPECT_EQ(kDefaultTimeLimit, 500.0);
  EXPECT_EQ(parse_trial(order_with(std::string(kGearBin1) + "time_limit: -1\n"), "t.yaml")
                .time_limit,
            -1.0);  // -1 still means none
  EXPECT_EQ(parse_trial(order_with(std::string(kGearBin1) + "time_limit: 42\n"), "t.yaml")
                .time_limit,
            42.0);
}

TEST(Years, MissingWantedPartsWarn) {
  const Trial t = parse_trial(order_with(""), "m.yaml");
  EXPECT_EQ(t.warnings, (std::vector<std::string>{
                            "m.yaml:2: orders.order_0 wants 1 gear_part over its shipments but "
                            "the cell has 0"}));
}

TEST(AriacYears, Final2018ShippingBoxesAreTheTrays) {
  const std::string p = kDir + "/2018/final08.yaml";
  const Trial t = load_trial(p);
  ASSERT_EQ(t.drops.size(), 13u);
  EXPECT_EQ(t.drops[0].frame, "world");  // bin4_reachable: 2018's world frame, kept
  EXPECT_EQ(t.drops[1].name, "shipping_box_0_external_left");
  EXPECT_EQ(t.drops[1].frame, "agv1::kit_tray_1");
  EXPECT_EQ(t.drops[3].frame, "agv2::kit_tray_2");   // box 1
  EXPECT_EQ(t.drops[12].frame, "agv2::kit_tray_2");  // box 5
  std::size_t box_warnings = 0;
  for (const auto& w : t.warnings) box_warnings += w.find("(ARIAC 2018's shipping box)") != w.npos;
  EXPECT_EQ(box_warnings, 6u);  // once per box
  EXPECT_NE(std::find(t.warnings.begin(), t.warnings.end(),
                      p + ":75: drops.drop_regions.shipping_box_0_external_left.frame "
                          "shipping_box_0::box_base (ARIAC 2018's shipping box) is read as "
                          "agv1::kit_tray_1, the cell's trays taking the boxes in turn"),
            t.warnings.end());
}

TEST(Years, AriacModelFramesOfSpawns) {
  const Trial t = parse_trial(
      order_with(std::string(kGearBin1) +
                 "models_to_spawn:\n"
                 "  bin2::link:\n"
                 "    models:\n"
                 "      a: {type: gear_part, pose: {xyz: [0.2, 0.1, 0.75]}}\n"
                 "      b: {type: gear_part, pose: {xyz: [0.1, 0.1, 0.25]}}\n"
                 "  agv2::kit_tray::tray:\n"
                 "    models:\n"
                 "      c: {type: gear_part, pose: {xyz: [0.1, -0.15, 0]}}\n"),
      "s.yaml");
  ASSERT_EQ(t.spawns.size(), 3u);
  EXPECT_EQ(t.spawns[0].frame, "bin2::link");  // as written: ARIAC's names depend on it
  EXPECT_EQ(t.spawns[0].pose.xyz, Eigen::Vector3d(0.2, 0.1, 0.75));
  EXPECT_EQ(t.spawns[0].cell_frame, "bin2");
  EXPECT_TRUE(t.spawns[0].cell_pose.xyz.isApprox(Eigen::Vector3d(0.5, 0.4, 0.03), 1e-12));
  EXPECT_EQ(t.spawns[1].cell_pose.xyz.z(), 0.0);  // below the bin floor: put on it
  EXPECT_EQ(t.spawns[2].cell_frame, "agv2::kit_tray_2");
  EXPECT_EQ(t.spawns[2].cell_pose.xyz, Eigen::Vector3d(0.1, -0.15, 0));
  // Frames of the cell are kept as they are.
  const Trial w = parse_trial(order_with(std::string(kGearBin1) +
                                         "models_to_spawn:\n  agv1::kit_tray_1:\n    models:\n"
                                         "      a: {type: gear_part, pose: {xyz: [0.1, 0, 0]}}\n"),
                              "w.yaml");
  EXPECT_EQ(w.spawns[0].cell_frame, "agv1::kit_tray_1");
  EXPECT_EQ(w.spawns[0].cell_pose.xyz, Eigen::Vector3d(0.1, 0, 0));
  EXPECT_TRUE(w.warnings.empty());
  EXPECT_EQ(t.warnings, (std::vector<std::string>{
                            "s.yaml:14: models_to_spawn.bin2::link (an ARIAC model's frame) is "
                            "read as bin2",
                            "s.yaml:18: models_to_spawn.agv2::kit_tray::tray (an ARIAC model's "
                            "frame) is read as agv2::kit_tray_2"}));
}
