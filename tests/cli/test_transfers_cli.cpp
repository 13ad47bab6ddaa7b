// `raekit transfers` through the binary: a trace's transfers as a table and JSON; bad input.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/shell.hpp"

namespace {

using raekit::test::kBin;
using raekit::test::Outcome;
using raekit::test::q;
using raekit::test::run;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("raekit_transfers_cli_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d / name;
}

}  // namespace

TEST(CliTransfers, ReadsATraceAndWritesItsStatistics) {
  const fs::path trace = scratch("t.jsonl"), json = scratch("t.json");
  {
    std::ofstream f(trace);
    f << R"J({"k":"decision","stack":1,"t":0.0,"task":"transfer(o, 0, 0)","chosen":"m_direct(1)"})J" "\n"
      << R"J({"k":"decision","stack":1,"t":0.0,"task":"get_part(1, disk_part)","chosen":"m_from_belt(3)"})J" "\n"
      << R"J({"k":"command_start","stack":1,"id":1,"t":0.0,"command":"approach(1, 0.1)"})J" "\n"
      << R"J({"k":"command_end","stack":1,"id":1,"t":2.0,"command":"approach(1, 0.1)","status":"done"})J" "\n"
      << R"J({"k":"decision","stack":1,"t":2.0,"task":"place_part(1, o, 0, 0)","chosen":"m_place()"})J" "\n"
      << R"J({"k":"command_start","stack":1,"id":2,"t":2.0,"command":"descend_to(1, 0.78)"})J" "\n"
      << R"J({"k":"command_end","stack":1,"id":2,"t":5.0,"command":"descend_to(1, 0.78)","status":"done"})J" "\n"
      << R"J({"k":"command_start","stack":1,"id":3,"t":5.0,"command":"suction(1, 0)"})J" "\n"
      << R"J({"k":"command_end","stack":1,"id":3,"t":5.2,"command":"suction(1, 0)","status":"done"})J" "\n"
      << R"J({"k":"stack_done","stack":1,"t":6.0,"task":"fulfil_order(o)"})J" "\n";
  }
  const Outcome out = run(q(kBin) + " transfers " + q(trace) + " --json " + q(json) + " 2>&1");
  ASSERT_EQ(out.rc, 0) << out.output;
  EXPECT_NE(out.output.find("belt: 1 placed, median 6.00"), std::string::npos) << out.output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["belt"]["n"], 1);
  EXPECT_DOUBLE_EQ(j["belt"]["phases"]["place"]["median"].get<double>(), 3.0);
  fs::remove_all(trace.parent_path());
}

TEST(CliTransfers, AMissingOrBadTraceIsBadInput) {
  const fs::path bad = scratch("bad.jsonl");
  { std::ofstream(bad) << "{\"k\":\"decision\"}\n{oops\n"; }
  Outcome out = run(q(kBin) + " transfers " + q(bad) + " 2>&1");
  EXPECT_EQ(out.rc, 2);
  EXPECT_NE(out.output.find(bad.string() + ":2:"), std::string::npos) << out.output;
  out = run(q(kBin) + " transfers /nonexistent/trace.jsonl 2>&1");
  EXPECT_EQ(out.rc, 2);
  EXPECT_NE(out.output.find("cannot read"), std::string::npos) << out.output;
  fs::remove_all(bad.parent_path());
}
