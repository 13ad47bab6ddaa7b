// require_int_range_floats: the guard the result, summary and trace readers run before reading
// integers (nlohmann's float-to-int conversion is undefined beyond int's range).
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "raekit/common/json_numbers.hpp"

using raekit::require_int_range_floats;
using json = nlohmann::json;

TEST(JsonNumbers, FloatsInsideIntRangeAndAllIntegersPass) {
  EXPECT_NO_THROW(require_int_range_floats(json::parse(R"({"a": 1.5, "b": [-2147483647.5, 0.0],
      "c": {"d": 18446744073709551615, "e": -9223372036854775808}, "s": "1e300"})")));
}

TEST(JsonNumbers, AFloatAtOrBeyondTwoToThe31IsRefusedWhereverItIs) {
  EXPECT_THROW(require_int_range_floats(json(2147483648.0)), std::invalid_argument);
  EXPECT_THROW(require_int_range_floats(json::parse(R"({"x": [1, {"y": -7.8e110}]})")),
               std::invalid_argument);
  EXPECT_THROW(require_int_range_floats(json(std::numeric_limits<double>::quiet_NaN())),
               std::invalid_argument);
}

TEST(JsonNumbers, DeepNestingDoesNotExhaustTheStack) {
  std::string text(100000, '[');
  text += "1e40";
  text += std::string(100000, ']');
  EXPECT_THROW(require_int_range_floats(json::parse(text)), std::invalid_argument);
}
