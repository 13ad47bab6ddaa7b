// Malformed order files: each fails validation with exit 2 and `path:LINE: message`.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "orders/bad_cases.hpp"
#include "raekit/common/error.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit::orders;

namespace {

using raekit::testdata::bad_path;
using raekit::testdata::BadCase;
using raekit::testdata::kBadCases;

}  // namespace

namespace raekit::testdata {
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file << ":" << c.line; }
}  // namespace raekit::testdata

class BadOrder : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadOrder, ValidateReportsExactLine) {
  const BadCase& c = GetParam();
  const std::string path = bad_path(c.file);
  std::ostringstream out, err;
  EXPECT_EQ(validate_files({path}, out, err), raekit::kExitBadInput);
  EXPECT_EQ(out.str(), "");  // no `ok` line, nothing half-done
  const std::string prefix = path + ":" + std::to_string(c.line) + ": ";
  EXPECT_EQ(err.str().rfind(prefix, 0), 0u) << err.str();
  EXPECT_NE(err.str().find(c.says), std::string::npos) << err.str();
  // load_trial throws the same, with the line as a field.
  try {
    (void)load_trial(path);
    ADD_FAILURE() << "no error for " << c.file;
  } catch (const raekit::InputError& e) {
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.file(), path);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BadOrder, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return std::string(info.param.file); });

TEST(BadOrderFiles, MissingFile) {
  const std::string path = bad_path("does_not_exist");
  std::ostringstream out, err;
  EXPECT_EQ(validate_files({path}, out, err), 2);
  EXPECT_EQ(err.str().rfind(path + ": cannot open: ", 0), 0u) << err.str();
  EXPECT_THROW((void)load_trial(path), raekit::InputError);
}

TEST(BadOrderFiles, OneBadFileFailsTheRunButAllAreChecked) {
  const std::string good = std::string(RAEKIT_SOURCE_DIR) + "/orders/default.yaml";
  std::ostringstream out, err;
  EXPECT_EQ(validate_files({bad_path("key_typo"), good, bad_path("absurd_count")}, out, err), 2);
  EXPECT_NE(out.str().find("default.yaml: ok ("), std::string::npos);
  EXPECT_NE(err.str().find("key_typo.yaml:7: "), std::string::npos);
  EXPECT_NE(err.str().find("absurd_count.yaml:22: "), std::string::npos);
}

// Inline cases: what each message points at.
namespace {
int error_line(const std::string& yaml) {
  try {
    (void)parse_trial(yaml, "inline.yaml");
  } catch (const raekit::InputError& e) {
    return e.line();
  }
  return -1;
}
const char* kOrder =
    "orders:\n"                                   // 1
    "  order_0:\n"                                // 2
    "    announcement_condition: time\n"          // 3
    "    announcement_condition_value: 0\n"       // 4
    "    products:\n"                             // 5
    "      p:\n"                                  // 6
    "        type: gear_part\n"                   // 7
    "        pose: {xyz: [0, 0, 0]}\n";           // 8
}  // namespace

TEST(BadOrderInline, Lines) {
  EXPECT_EQ(error_line(kOrder), -1);  // the base is valid
  EXPECT_EQ(error_line(std::string(kOrder) + "time_limit: -3\n"), 9);
  EXPECT_EQ(error_line(std::string(kOrder) + "time_limit: 0\n"), 9);
  EXPECT_EQ(error_line(std::string(kOrder) + "random_seed: 1.5\n"), 9);
  EXPECT_EQ(error_line(std::string(kOrder) + "bogus_key: 1\n"), 9);
  EXPECT_EQ(error_line(std::string(kOrder) + "models_over_bins:\n  bin0:\n    models: {}\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "models_over_bins:\n  box1:\n    models: {}\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "belt_models:\n  gear_part:\n    soon:\n"
                                             "      pose: {}\n"),
            11);
  EXPECT_EQ(error_line(std::string(kOrder) + "faulty_products: [gear_part]\n"), 9);
  EXPECT_EQ(error_line(std::string(kOrder) + "options:\n  belt_population_cycles: 1000\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "options:\n  insert_models_over_bins: maybe\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "raekit:\n  belt_speed: 0\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "raekit:\n  belt_jitter: -1\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "raekit:\n  speed: 1\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "raekit:\n  default_engine: 'rm -rf'\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "sensor_blackout:\n  duration: 5\n"), 9);
  EXPECT_EQ(error_line(std::string(kOrder) + "belt_models: {}\nbelt_parts: {}\n"), 10);
  EXPECT_EQ(error_line(std::string(kOrder) + "orders: {}\n"), 9);  // duplicate top-level key
  EXPECT_EQ(error_line("# nothing\n"), 1);
  EXPECT_EQ(error_line("[1, 2]\n"), 1);
  EXPECT_EQ(error_line("orders: {}\n"), 1);
  EXPECT_EQ(error_line("orders:\n  o:\n    announcement_condition: time\n"), 2);  // no value
  EXPECT_EQ(error_line("a: [1, 2\n"), 2);  // unterminated flow list: reported at the end
}

// Every truncation of a real file either parses or fails with a located InputError: no crash,
// no other exception type, and the line is inside the text.
TEST(BadOrderInline, TruncationsFailCleanly) {
  std::ifstream in(std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_qual_b_2.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  ASSERT_GT(text.size(), 1000u);
  const long total_lines = std::count(text.begin(), text.end(), '\n') + 1;
  int ok = 0, failed = 0;
  for (std::size_t n = 0; n < text.size(); n += 5) {
    try {
      (void)parse_trial(text.substr(0, n), "cut.yaml");
      ++ok;
    } catch (const raekit::InputError& e) {
      ++failed;
      EXPECT_EQ(e.file(), "cut.yaml");
      EXPECT_GE(e.line(), 1) << n << ": " << e.what();
      EXPECT_LE(e.line(), total_lines) << n << ": " << e.what();
    }
  }
  EXPECT_GT(failed, 0);
  EXPECT_GT(ok, 0);  // e.g. cut right after a complete drop region
}
