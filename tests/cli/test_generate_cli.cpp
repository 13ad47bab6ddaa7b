// `raekit generate` through the binary: bad arguments, --describe against the files' headers,
// the seed rule, and (slow) 1000 default-profile trials that `raekit validate` accepts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/shell.hpp"

namespace {

namespace fs = std::filesystem;
using raekit::test::kBin;
using raekit::test::Outcome;
using raekit::test::q;
using raekit::test::run;

struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("raekit-generate-cli-" + std::to_string(rd()));
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

using raekit::test::slurp;

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

}  // namespace

TEST(CliGenerate, BadArgumentsExitTwoWithAMessage) {
  TempDir d;
  const std::string out = " -o " + q(d.path.string()) + " 2>&1";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--seed 1 --profile nope" + out, "unknown profile 'nope'"},
      {"--seed 1 --count 0" + out, "--count"},
      {"--seed -1" + out, "--seed"},
      {"--seed x" + out, "--seed"},
      {"--count 2" + out, "--seed is required"},
      {"--seed 1 2>&1", "-o DIR is required"},
      {"--seed 18446744073709551615 --count 2" + out, "passes 2^64 - 1"},
      {"--seed 1 --bogus" + out, "--bogus"},
      {"--seed 1 -o /dev/null/x 2>&1", "-o /dev/null/x: cannot create the directory"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = run(q(kBin) + " generate " + args);
    EXPECT_EQ(r.rc, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(d.path));  // nothing written on bad input
}

TEST(CliGenerate, DescribeMatchesEachFilesHeader) {
  TempDir d;
  const Outcome r = run(q(kBin) + " generate --seed 3 --count 4 --describe -o " +
                        q(d.path.string()) + " 2>/dev/null");
  ASSERT_EQ(r.rc, 0) << r.output;
  const auto out = lines(r.output);
  ASSERT_EQ(out.size(), 4u) << r.output;
  static const std::regex line_re(R"((gen_ariac2019-finals_(\d+)\.yaml): (.+))");
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(out[i], m, line_re)) << out[i];
    EXPECT_EQ(m[2].str(), std::to_string(3 + i));
    const std::string text = slurp(d.path / m[1].str());
    EXPECT_EQ(text.substr(0, text.find('\n')), "# raekit generate: profile ariac2019-finals seed " +
                                                   m[2].str() + "; challenges: " + m[3].str());
  }
  // --describe without -o prints the same and writes nothing.
  const Outcome only = run(q(kBin) + " generate --seed 3 --count 4 --describe");
  EXPECT_EQ(only.rc, 0);
  EXPECT_EQ(only.output, r.output);
}

TEST(CliGenerate, SeedRuleAndListProfiles) {
  TempDir a, b;
  ASSERT_EQ(run(q(kBin) + " generate --seed 0 --count 10 --profile stress -o " +
                q(a.path.string()) + " 2>&1")
                .rc,
            0);
  ASSERT_EQ(
      run(q(kBin) + " generate --seed 5 --profile stress -o " + q(b.path.string()) + " 2>&1").rc,
      0);
  EXPECT_EQ(slurp(a.path / "gen_stress_5.yaml"), slurp(b.path / "gen_stress_5.yaml"));
  EXPECT_FALSE(slurp(b.path / "gen_stress_5.yaml").empty());
  const Outcome list = run(q(kBin) + " generate --list-profiles");
  EXPECT_EQ(list.rc, 0);
  for (const char* p : {"ariac2019-finals", "easy", "stress", "faulty", "handoff", "too-few"})
    EXPECT_NE(list.output.find(p), std::string::npos) << p;
}

// 1000 trials of the default profile: `raekit validate -q` accepts every one, and the only
// warnings (without -q) are too-few's, ARIAC's own kind (sample_not_enough_products).
TEST(CliGenerateSlow, ThousandFinalsTrialsValidate) {
  TempDir d;
  const Outcome g =
      run(q(kBin) + " generate --seed 1 --count 1000 -o " + q(d.path.string()) + " 2>&1");
  ASSERT_EQ(g.rc, 0) << g.output;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(d.path)) files.push_back(e.path().string());
  ASSERT_EQ(files.size(), 1000u);
  std::string all;
  for (const auto& f : files) all += " " + q(f);
  const Outcome v = run(q(kBin) + " validate -q" + all + " 2>&1");
  EXPECT_EQ(v.rc, 0) << v.output.substr(0, 2000);
  EXPECT_TRUE(v.output.empty()) << v.output.substr(0, 2000);
  const Outcome w = run(q(kBin) + " validate" + all + " 2>&1 >/dev/null");
  int warnings = 0;
  for (const auto& l : lines(w.output)) {
    ++warnings;
    EXPECT_NE(l.find("over its shipments but the cell has"), std::string::npos) << l;
    // Only too-few trials warn so; their header says so.
    const std::string file = l.substr(9, l.find(".yaml") + 5 - 9);
    EXPECT_NE(slurp(file).find("too-few"), std::string::npos) << file;
  }
  EXPECT_LT(warnings, 150);
}
