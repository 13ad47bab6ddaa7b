// Malformed order files: each fails validation with exit 2 and `path:LINE: message`.
#include <gtest/gtest.h>

#include <sstream>

#include "raekit/common/error.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit::orders;

namespace {

struct BadCase {
  const char* file;  // under tests/data/orders/bad/
  int line;          // the exact 1-based line the message must name
  const char* says;  // a piece of the message
};

const BadCase kCases[] = {
    {"unknown_part_type", 11, "unknown part type 'widget_part'"},
    {"pose_missing_numbers", 13, "must be a list of 3 numbers, got 2"},
    {"pose_non_numeric", 14, "rpy[1]: bad number or expression 'zero'"},
    {"pose_bad_expression", 14, "rpy[2]: bad number or expression 'pi/*2'"},
    {"negative_count", 7, "shipment_count = -1 must be >= 1"},
    {"absurd_count", 22, "num_models_x = 10000 is absurd"},
    {"yaml_syntax", 11, "YAML syntax error"},
    {"bad_destination", 8, "unknown destination 'agv3'"},
    {"destinations_count", 8, "destinations has 1 entry but shipment_count is 2"},
    {"unknown_condition", 5, "unknown condition 'sometimes'"},
    {"time_not_number", 2, "time_limit must be a number, got 'soon'"},
    {"grip_slip_prob", 26, "raekit.grip_slip_prob = 1.5 is a probability"},
    {"faulty_type_absent", 26, "the trial has no pulley_part"},
    {"key_typo", 7, "unknown key 'shipment_cont' in orders.order_0"},
    {"update_unknown_order", 4, "updates order 'order_1', which is not in the file"},
    {"bad_alias", 5, "unknown part type 'sprocket_part'"},
    {"drop_min_above_max", 30, "max.xyz[0] = -0.4 must exceed min.xyz[0] = 0.4"},
    {"duplicate_key", 8, "duplicate key 'shipment_count' in orders.order_0 (first at line 7)"},
    {"blackout_negative_duration", 26, "sensor_blackout.duration = -5 s"},
    {"no_orders", 1, "no 'orders' key"},
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file << ":" << c.line; }

std::string bad_path(const std::string& name) {
  return std::string(RAEKIT_SOURCE_DIR) + "/tests/data/orders/bad/" + name + ".yaml";
}

}  // namespace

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

INSTANTIATE_TEST_SUITE_P(Fixtures, BadOrder, ::testing::ValuesIn(kCases),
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
