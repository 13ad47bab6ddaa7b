// Bounded resources and bins by year (issue 23): an order file cannot make the loader allocate
// without bound; each limit is an InputError at the line that crosses it, naming the limit.
#include <gtest/gtest.h>

#include <string>

#include "raekit/common/error.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit::orders;

namespace {

struct Failure {
  int line = -1;  // -1: no error
  std::string what;
};

Failure fail_of(const std::string& yaml) {
  try {
    (void)parse_trial(yaml, "limits.yaml");
  } catch (const raekit::InputError& e) {
    return {e.line(), e.what()};
  }
  return {};
}

const std::string kOrder =
    "orders:\n"                              // 1
    "  order_0:\n"                           // 2
    "    announcement_condition: time\n"     // 3
    "    announcement_condition_value: 0\n"  // 4
    "    products:\n"                        // 5
    "      p: {type: gear_part, pose: {}}\n";  // 6

std::string grid(const std::string& bin) {
  return "  " + bin + ":\n    models:\n      gear_part: {xyz_start: [0.1, 0.1, 0], xyz_end: "
                      "[0.2, 0.2, 0], num_models_x: 1, num_models_y: 1}\n";
}

}  // namespace

TEST(OrderLimits, TheBaseIsValid) { EXPECT_EQ(fail_of(kOrder).line, -1); }

TEST(OrderLimits, OrdersAliasesFaultyDestinationsDrops) {
  std::string many_orders = "orders:\n";
  for (int i = 0; i < 51; ++i)
    many_orders += "  o" + std::to_string(i) +
                   ": {announcement_condition: time, announcement_condition_value: 0, products: "
                   "{p: {type: gear_part, pose: {}}}}\n";
  Failure f = fail_of(many_orders);
  EXPECT_EQ(f.line, 52);  // the 51st order
  EXPECT_NE(f.what.find("more than 50 orders (limit 50)"), std::string::npos) << f.what;

  std::string aliases = kOrder + "options:\n  model_type_aliases:\n";  // line 8
  for (int i = 0; i < 101; ++i) aliases += "    a" + std::to_string(i) + ": gear_part\n";
  f = fail_of(aliases);
  EXPECT_EQ(f.line, 9 + 100);
  EXPECT_NE(f.what.find("more than 100 aliases (limit 100)"), std::string::npos) << f.what;

  std::string faulty = kOrder + "faulty_products: [";
  for (int i = 0; i < 1001; ++i) faulty += (i ? ", gear_part_" : "gear_part_") + std::to_string(i);
  f = fail_of(faulty + "]\n");
  EXPECT_EQ(f.line, 7);
  EXPECT_NE(f.what.find("lists 1001 names: too many (limit 1000)"), std::string::npos) << f.what;

  std::string dest = kOrder + "    destinations: [";  // inside order_0 (line 7)
  for (int i = 0; i < 21; ++i) dest += i ? ", any" : "any";
  f = fail_of(dest + "]\n");
  EXPECT_EQ(f.line, 7);
  EXPECT_NE(f.what.find("destinations has 21 entries: too many (limit 20)"), std::string::npos)
      << f.what;

  std::string drops = kOrder + "drops:\n  drop_regions:\n";  // regions from line 9
  for (int i = 0; i < 101; ++i)
    drops += "    r" + std::to_string(i) +
             ": {min: {xyz: [0, 0, 0]}, max: {xyz: [1, 1, 1]}, destination: {}, "
             "product_type_to_drop: gear_part}\n";
  f = fail_of(drops);
  EXPECT_EQ(f.line, 9 + 100);
  EXPECT_NE(f.what.find("more than 100 drop regions (limit 100)"), std::string::npos) << f.what;
}

TEST(OrderLimits, GridsAndPartsOverAllSources) {
  // 101 grids in one bin: 100 aliases and a real type (each key of a bin's models is a grid).
  std::string s = kOrder + "options:\n  model_type_aliases:\n";  // aliases from line 9
  for (int i = 0; i < 100; ++i) s += "    a" + std::to_string(i) + ": gear_part\n";
  s += "models_over_bins:\n  bin1:\n    models:\n";  // grids from line 9 + 100 + 3
  for (int i = 0; i <= 100; ++i)
    s += "      " + (i < 100 ? "a" + std::to_string(i) : std::string("gear_part")) +
         ": {xyz_start: [0, 0, 0], xyz_end: [0, 0, 0], num_models_x: 1, num_models_y: 1}\n";
  Failure f = fail_of(s);
  EXPECT_EQ(f.line, 9 + 100 + 3 + 100);
  EXPECT_NE(f.what.find("more than 100 bin grids in the file (limit 100)"), std::string::npos)
      << f.what;

  // 6 bins x 4 grids of 10 x 10 = 2400 parts: over the 2000-part bound, at the grid that
  // crosses it (the 21st: bin6's first).
  std::string bins = kOrder + "options:\n  model_type_aliases: {a1: gear_part, a2: gear_part, "
                              "a3: gear_part}\nmodels_over_bins:\n";  // line 9
  int line = 10;
  int crossing = 0, n = 0;
  for (int b = 1; b <= 6; ++b) {
    bins += "  bin" + std::to_string(b) + ":\n    models:\n";
    line += 2;
    for (const char* t : {"gear_part", "a1", "a2", "a3"}) {
      bins += std::string("      ") + t +
              ": {xyz_start: [0, 0, 0], xyz_end: [0.5, 0.5, 0], num_models_x: 10, "
              "num_models_y: 10}\n";
      if (++n == 21) crossing = line;
      ++line;
    }
  }
  f = fail_of(bins);
  EXPECT_EQ(f.line, crossing);
  EXPECT_NE(f.what.find("too many (limit 2000)"), std::string::npos) << f.what;
}

TEST(OrderLimits, FileSizeIsBoundedBeforeParsing) {
  const std::string big = kOrder + "# " + std::string(1u << 20, 'x') + "\n";
  const Failure f = fail_of(big);
  EXPECT_EQ(f.line, 0);
  EXPECT_NE(f.what.find("too large for an order file (limit 1048576)"), std::string::npos)
      << f.what;
  // A file that never ends is read only up to the bound.
  try {
    (void)load_trial("/dev/zero");
    ADD_FAILURE() << "no error for /dev/zero";
  } catch (const raekit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("limit 1048576"), std::string::npos) << e.what();
  }
}

TEST(OrderLimits, HugeShelfCountsDoNotOverflow) {
  // 2020's shelves are only counted; a count near LONG_MAX used to overflow (UBSan: signed
  // overflow) when multiplied. Now it is clamped and the file is valid, with the warnings.
  const std::string s = kOrder +
                        "models_over_shelves:\n  shelf1:\n    models:\n      gear_part: "
                        "{num_models_x: 9223372036854775807, num_models_y: 3}\n";
  EXPECT_EQ(fail_of(s).line, -1) << fail_of(s).what;
}

TEST(BinsByYear, ABinAboveSixNeedsAYearWhoseCellHadIt) {
  // 2019 (no other year's key): bin7 is an error at its line.
  Failure f = fail_of(kOrder + "models_over_bins:\n" + grid("bin7"));
  EXPECT_EQ(f.line, 8);
  EXPECT_NE(f.what.find("bin7 is not a bin of ARIAC 2019's cell (bin1..bin6"), std::string::npos)
      << f.what;
  // 2017 (kit_count is 2017's spelling): bin7 and bin8 are read into free bins, bin9 is not.
  const std::string o2017 =
      "orders:\n  order_0:\n    announcement_condition: time\n    announcement_condition_value: "
      "0\n    kit_count: 1\n    parts:\n      p: {type: gear_part, pose: {}}\n";  // 7 lines
  EXPECT_EQ(fail_of(o2017 + "models_over_bins:\n" + grid("bin7") + grid("bin8")).line, -1);
  f = fail_of(o2017 + "models_over_bins:\n" + grid("bin9"));
  EXPECT_EQ(f.line, 9);
  EXPECT_NE(f.what.find("ARIAC 2017's cell (bin1..bin8"), std::string::npos) << f.what;
  // 2020 (a coloured type): up to bin16.
  const std::string o2020 = kOrder + "options:\n  model_type_aliases: {x: gear_part_red}\n";
  const Trial t = parse_trial(o2020 + "models_over_bins:\n" + grid("bin16"), "t.yaml");
  EXPECT_EQ(t.year, 2020);
  ASSERT_EQ(t.bins.size(), 1u);
  EXPECT_EQ(t.bins[0].bin, 1);  // the lowest free bin of the cell
  f = fail_of(o2020 + "models_over_bins:\n" + grid("bin17"));
  EXPECT_NE(f.what.find("no ARIAC year had 'bin17'"), std::string::npos) << f.what;
  // No year wrote a leading zero: bin07 is not a bin name (it was read as bin7).
  f = fail_of(o2020 + "models_over_bins:\n" + grid("bin07"));
  EXPECT_NE(f.what.find("'bin07' is not a bin name"), std::string::npos) << f.what;
}
