// json_int and its helpers: the integer reads of the result, summary and trace readers
// (nlohmann's get<int>() on a float that does not fit is undefined behaviour).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "raekit/common/json_numbers.hpp"

using raekit::json_int;
using json = nlohmann::json;

TEST(JsonNumbers, IntegersAndIntegralFloatsThatFitAreRead) {
  EXPECT_EQ(json_int<int>(json(-7)), -7);
  EXPECT_EQ(json_int<int>(json(3.0)), 3);
  EXPECT_EQ(json_int<int>(json(2147483647)), 2147483647);
  EXPECT_EQ(json_int<int>(json(-2147483648.0)), std::numeric_limits<int>::min());
  EXPECT_EQ(json_int<long>(json(3.0e16)), 30000000000000000L);
  EXPECT_EQ(json_int<std::uint64_t>(json::parse("18446744073709551615")),
            std::numeric_limits<std::uint64_t>::max());
}

TEST(JsonNumbers, WhatDoesNotFitOrIsNotIntegralIsRefused) {
  for (const char* text : {"2147483648", "2147483648.0", "-2147483649", "7.77778e+110", "2.5",
                           "\"3\"", "null", "[1]"})
    EXPECT_THROW((void)json_int<int>(json::parse(text)), std::invalid_argument) << text;
  EXPECT_THROW((void)json_int<long>(json(9.3e18)), std::invalid_argument);
  EXPECT_THROW((void)json_int<std::uint64_t>(json(-1)), std::invalid_argument);
  EXPECT_THROW((void)json_int<std::uint64_t>(json(1.9e19)), std::invalid_argument);
  EXPECT_THROW((void)json_int<int>(json(std::numeric_limits<double>::quiet_NaN())),
               std::invalid_argument);
}

TEST(JsonNumbers, KeyedReadsNameTheKeyAndMapsCheckEveryValue) {
  const json j = json::parse(R"({"n": 1e40, "m": {"a": 1, "b": 2.5}})");
  int n = 0;
  try {
    raekit::get_int(j, "n", n);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("n: 1e+40 is not an integer in [", 0), 0u) << e.what();
  }
  EXPECT_EQ(raekit::value_int(j, "absent", 5), 5);
  EXPECT_THROW((void)raekit::json_int_map(j.at("m")), std::invalid_argument);
  EXPECT_EQ(raekit::json_int_map(json::parse(R"({"a": 1})")).at("a"), 1);
}
