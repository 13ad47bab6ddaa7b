// One competition trial of each ARIAC year other than 2019 (whose final_01 and quals run in
// tests/domain/test_run_slow.cpp) run end to end through `raekit run`, read in place from
// RAEKIT_ARIAC_DIR/<year>/. Each takes about a minute of wall time or less.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cli/shell.hpp"

using namespace raekit::test;
namespace fs = std::filesystem;

namespace {

struct YearRun {
  const char* file;  // under RAEKIT_ARIAC_DIR
  bool success;      // whether seed 1 fulfils it
};

void PrintTo(const YearRun& y, std::ostream* os) { *os << y.file; }

nlohmann::json run_trial(const YearRun& y, int* rc) {
  const fs::path f(y.file);
  const fs::path dir = fs::temp_directory_path() /
                       ("raekit_years_" + f.parent_path().string() + "_" + f.stem().string());
  fs::create_directories(dir);
  const fs::path out = dir / "result.json";
  fs::remove(out);
  const auto o = run(kBin + " run " + q(std::string(RAEKIT_ARIAC_DIR) + "/" + y.file) +
                     " --seed 1 -q --out " + q(out.string()) + " 2>&1");
  *rc = o.rc;
  std::ifstream in(out);
  if (!in) {
    ADD_FAILURE() << "no result for " << y.file << ":\n" << o.output;
    return {};
  }
  return nlohmann::json::parse(in);
}

}  // namespace

class YearsRunSlow : public ::testing::TestWithParam<YearRun> {};

TEST_P(YearsRunSlow, RunsToTheEnd) {
  const YearRun& y = GetParam();
  int rc = -1;
  const nlohmann::json r = run_trial(y, &rc);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(rc, 0);  // ran to the end (2 would be a rejected file)
  EXPECT_EQ(r.at("success").get<bool>(), y.success) << r.dump(2);
  if (y.success) EXPECT_EQ(r.at("score"), r.at("max_score"));
  EXPECT_GT(r.at("sim_time").get<double>(), 0.0);
  EXPECT_LE(r.at("sim_time").get<double>(), 505.0);  // ARIAC's default 500 s, or the file's
  EXPECT_FALSE(r.at("shipments").empty());
}

INSTANTIATE_TEST_SUITE_P(
    Ariac, YearsRunSlow,
    // 2017's final01 has its bin7 and bin8 parts moved to bins 1 and 2, and is fulfilled.
    // 2018's final04 wants flipped pulleys (not supported) and puts piston rods on bin walls.
    // 2020's qual_a_1 first wants a green gear that only a shelf holds, but its update (after two
    // products) wants a green pulley and a red gear, both in bins: fulfilled, colours and all.
    ::testing::Values(YearRun{"2017/final01.yaml", true}, YearRun{"2018/final04.yaml", false},
                      YearRun{"2020/qual_a_1.yaml", true}),
    [](const auto& info) { return fs::path(info.param.file).parent_path().string() + "_" +
                                  fs::path(info.param.file).stem().string(); });
