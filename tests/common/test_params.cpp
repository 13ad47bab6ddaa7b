// ParamSet: parameters bound to an algorithm's fields, set from text, refused by name.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "raekit/common/params.hpp"

using raekit::ParamSet;

namespace {

struct Options {
  std::size_t samples = 2;
  double horizon = 0.0;
  bool strict = false;
  std::string name = "x";
};

ParamSet declare(Options& o) {
  ParamSet ps;
  ps.declare("samples", "rollouts per candidate", o.samples);
  ps.declare("horizon", "seconds", o.horizon);
  ps.declare("strict", "a flag", o.strict);
  ps.declare("name", "a word", o.name);
  return ps;
}

std::string error_of(const ParamSet& ps, const std::string& assignment) {
  try {
    ps.set(assignment);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParamSet, SetsTheBoundFieldsFromText) {
  Options o;
  const ParamSet ps = declare(o);
  ps.set("samples=5");
  ps.set("horizon", "12.5");
  ps.set("strict=true");
  ps.set("name=gear_part");
  EXPECT_EQ(o.samples, 5u);
  EXPECT_DOUBLE_EQ(o.horizon, 12.5);
  EXPECT_TRUE(o.strict);
  EXPECT_EQ(o.name, "gear_part");
  ps.set("strict=0");
  EXPECT_FALSE(o.strict);
  EXPECT_EQ(ps.params().at(0).get(), "5");
  EXPECT_EQ(ps.params().at(1).get(), "12.5");
  EXPECT_EQ(ps.names(), "samples, horizon, strict, name");
}

TEST(ParamSet, RefusesUnknownNamesAndBadValuesByName) {
  Options o;
  const ParamSet ps = declare(o);
  EXPECT_EQ(error_of(ps, "sample=3"),
            "unknown parameter sample (known: samples, horizon, strict, name)");
  for (const char* bad : {"samples=-1", "samples=1.5", "samples=", "samples=two"})
    EXPECT_NE(error_of(ps, bad).find("parameter samples: '"), std::string::npos) << bad;
  EXPECT_NE(error_of(ps, "horizon=nan").find("parameter horizon"), std::string::npos);
  EXPECT_NE(error_of(ps, "horizon=1s").find("parameter horizon"), std::string::npos);
  EXPECT_NE(error_of(ps, "strict=yes").find("true or false"), std::string::npos);
  EXPECT_NE(error_of(ps, "samples").find("expected NAME=VALUE"), std::string::npos);
  EXPECT_EQ(o.samples, 2u);  // nothing refused was set
  EXPECT_DOUBLE_EQ(o.horizon, 0.0);
  EXPECT_EQ(error_of(ParamSet{}, "a=1"), "unknown parameter a: this engine has none");
  ParamSet twice;
  twice.declare("a", "", o.samples);
  EXPECT_THROW(twice.declare("a", "", o.horizon), std::logic_error);
}
