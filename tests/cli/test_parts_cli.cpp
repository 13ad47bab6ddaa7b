// `raekit parts` through the binary: ARIAC's names beside raekit's ids, JSON lines, bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/shell.hpp"

namespace {

using raekit::test::kBin;
using raekit::test::Outcome;
using raekit::test::q;
using raekit::test::run;

std::vector<nlohmann::json> json_lines(const std::string& s) {
  std::vector<nlohmann::json> v;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) v.push_back(nlohmann::json::parse(line));
  return v;
}

}  // namespace

TEST(CliParts, JsonListsEveryPartWithAriacsName) {
  const std::string file = std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_sample_not_enough_products.yaml";
  const Outcome out = run(q(kBin) + " parts --json " + q(file) + " 2>/dev/null");
  ASSERT_EQ(out.rc, 0) << out.output;
  const auto parts = json_lines(out.output);
  ASSERT_EQ(parts.size(), 10u);  // 6 disks, 4 piston rods
  // random_seed 1: ARIAC deals disk ids 20, 126, 113, 37, 72, 65 in bin order.
  EXPECT_EQ(parts[1]["name"], "disk_part_126");
  EXPECT_EQ(parts[1]["id"], "disk_part_1");
  EXPECT_EQ(parts[1]["where"], "bin1");
  EXPECT_EQ(parts[1]["grid"], (nlohmann::json{0, 1}));
  EXPECT_EQ(parts[1]["faulty"], true);
  EXPECT_EQ(parts[4]["name"], "disk_part_72");
  EXPECT_EQ(parts[4]["where"], "bin2");
  EXPECT_EQ(parts[4]["faulty"], true);
  int faulty = 0;
  for (const auto& p : parts) faulty += p["faulty"].get<bool>();
  EXPECT_EQ(faulty, 2);
}

TEST(CliParts, BeltAndSpawnParts) {
  const std::string file = std::string(RAEKIT_SOURCE_DIR) + "/tests/data/orders/ariac2017_style.yaml";
  const Outcome out = run(q(kBin) + " parts --json " + q(file) + " 2>/dev/null");
  ASSERT_EQ(out.rc, 0) << out.output;
  const auto parts = json_lines(out.output);
  ASSERT_EQ(parts.size(), 8u);
  EXPECT_EQ(parts[3]["where"], "world");
  EXPECT_EQ(parts[3]["spawn"], "spare_gear");
  EXPECT_EQ(parts[3]["name"], "gear_part_1");
  EXPECT_EQ(parts[4]["where"], "belt");
  EXPECT_EQ(parts[4]["belt_index"], 0);
  EXPECT_EQ(parts[4]["name"], "gear_part_clone_0");  // 2017 keys: belt parts are clones
  EXPECT_TRUE(parts[4].contains("spawn_time"));
}

TEST(CliParts, TableAndBadInput) {
  const std::string file = std::string(RAEKIT_SOURCE_DIR) + "/orders/faulty.yaml";
  const Outcome table = run(q(kBin) + " parts " + q(file) + " 2>&1");
  EXPECT_EQ(table.rc, 0);
  EXPECT_NE(table.output.find("gear_part_15"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("faulty"), std::string::npos);
  const Outcome bad = run(q(kBin) + " parts /nonexistent.yaml 2>&1");
  EXPECT_EQ(bad.rc, 2);
  EXPECT_NE(bad.output.find("/nonexistent.yaml: cannot open"), std::string::npos) << bad.output;
}
