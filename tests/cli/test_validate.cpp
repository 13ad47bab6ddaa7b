// `raekit validate` through the binary itself (RAEKIT_BINARY): exit codes and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "cli/shell.hpp"
#include "orders/bad_cases.hpp"

namespace {

using raekit::test::kBin;
using raekit::test::Outcome;
using raekit::test::q;
using raekit::test::run;
std::string ariac(const char* n) {
  return std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_" + n + ".yaml";
}

}  // namespace

TEST(CliValidate, ValidFilesExitZero) {
  const std::string files = q(ariac("final_01")) + " " + q(ariac("qual_b_1")) + " " +
                            q(ariac("qual_b_2")) + " " + q(ariac("sample_not_enough_products")) +
                            " " + q(std::string(RAEKIT_SOURCE_DIR) + "/orders/default.yaml");
  const Outcome out = run(q(kBin) + " validate " + files + " 2>/dev/null");
  EXPECT_EQ(out.rc, 0) << out.output;
  EXPECT_NE(out.output.find(ariac("final_01") + ": ok (1 order, 24 parts"), std::string::npos)
      << out.output;
  EXPECT_NE(out.output.find("default.yaml: ok (1 order, 8 parts"), std::string::npos)
      << out.output;
  // Each valid file's achievable score: ARIAC's stated 18 for final_01; sample_not_enough has
  // 4 good disks and 4 piston rods for 2 x 3 of each (one shipment complete, 1 + 1 on the other).
  EXPECT_NE(out.output.find("24 parts, 6 products wanted, 0 on the belt, 0 faulty, 0 warnings, "
                            "ARIAC 2019)\n  achievable: 18 of 18\n"),
            std::string::npos)
      << out.output;
  EXPECT_NE(out.output.find("  achievable: 22 of 36 (disk_part: 6 wanted, 4 good; "
                            "piston_rod_part: 6 wanted, 4 good)\n"),
            std::string::npos)
      << out.output;
  // Warnings go to stderr, not stdout. Both faulty names of sample_not_enough mark a part (ARIAC's
  // naming), so none is about them.
  EXPECT_EQ(out.output.find("warning: "), std::string::npos);
  const Outcome err = run(q(kBin) + " validate " + files + " 2>&1 >/dev/null");
  EXPECT_NE(err.output.find("warning: " + ariac("sample_not_enough_products") + ":"),
            std::string::npos)
      << err.output;
  EXPECT_EQ(err.output.find("faulty part"), std::string::npos) << err.output;
  const Outcome quiet = run(q(kBin) + " validate --quiet " + files + " 2>&1");
  EXPECT_EQ(quiet.rc, 0);
  EXPECT_EQ(quiet.output, "");
}

TEST(CliValidate, EachBadFixtureExitsTwoWithItsLine) {
  for (const auto& c : raekit::testdata::kBadCases) {
    const std::string path = raekit::testdata::bad_path(c.file);
    const Outcome r = run(q(kBin) + " validate " + q(path) + " 2>&1 >/dev/null");
    EXPECT_EQ(r.rc, 2) << c.file << ": " << r.output;
    const std::string prefix = path + ":" + std::to_string(c.line) + ": ";
    EXPECT_EQ(r.output.rfind(prefix, 0), 0u) << c.file << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.file << ": " << r.output;
    const Outcome out = run(q(kBin) + " validate " + q(path) + " 2>/dev/null");
    EXPECT_EQ(out.output, "") << c.file;  // nothing on stdout for a bad file
  }
}

TEST(CliValidate, MissingFileAndUsage) {
  const std::string path = std::string(RAEKIT_SOURCE_DIR) + "/tests/data/orders/nope.yaml";
  const Outcome r = run(q(kBin) + " validate " + q(path) + " 2>&1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.output.rfind(path + ": cannot open: ", 0), 0u) << r.output;
  // No ORDER at all is a usage error: bad input too.
  EXPECT_EQ(run(q(kBin) + " validate 2>&1").rc, 2);
  // A good and a bad file: exit 2, the good one still reported ok.
  const Outcome mixed = run(q(kBin) + " validate " + q(ariac("final_01")) + " " + q(path) + " 2>&1");
  EXPECT_EQ(mixed.rc, 2);
  EXPECT_NE(mixed.output.find(": ok ("), std::string::npos) << mixed.output;
}
