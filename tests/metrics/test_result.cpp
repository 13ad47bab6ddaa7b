// RunResult: JSON round trip, efficiency, lost-points lines, atomic write.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "helpers.hpp"
#include "raekit/metrics/result.hpp"

using namespace raekit::metrics;
using namespace raekit::metrics::testing;

namespace {

RunResult sample() {
  RunResult r;
  r.order = "trials/sample.yaml";
  r.engine = "rae-plan";
  r.seed = 18446744073709551557ull;  // needs all 64 bits
  r.sim_time = 123.25;
  r.wall_time = 4.5;
  r.cost = 80.0;
  r.retries = 2;
  r.failed_commands = 3;
  r.planning_time = 1.75;
  r.rollouts = 4000;
  r.decisions = 17;
  r.threads = 2;
  r.warnings = {"a warning"};
  const auto o = three_part_order("order_0");
  apply_score(r, game({o}, {{perfect_delivery(o)}}, false));
  return r;
}

}  // namespace

TEST(Result, SuccessGivesInverseCostEfficiency) {
  const RunResult r = sample();
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.score, 9);
  EXPECT_EQ(r.max_score, 9);
  EXPECT_DOUBLE_EQ(r.efficiency, 1.0 / 80.0);
  EXPECT_TRUE(r.lost.empty());
  ASSERT_EQ(r.shipments.size(), 1u);
  EXPECT_EQ(r.shipments[0].at("total").get<int>(), 9);
}

TEST(Result, FailureGivesZeroEfficiency) {
  RunResult r = sample();
  auto o = three_part_order("order_0", 2, "agv1");
  Delivery d = perfect_delivery(o, 1);
  d.parts.pop_back();
  Delivery wrong = perfect_delivery(o, 2, 20.0);
  apply_score(r, game({o}, {{d, wrong}}, false));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.score, 4);
  EXPECT_EQ(r.max_score, 18);
  EXPECT_DOUBLE_EQ(r.efficiency, 0.0);
  ASSERT_EQ(r.lost.size(), 2u);
  EXPECT_NE(r.lost[0].find("missing"), std::string::npos);
  EXPECT_NE(r.lost[0].find("gasket_part"), std::string::npos);
  EXPECT_NE(r.lost[1].find("agv2"), std::string::npos);
  // A collision also fails the run, whatever the trays hold.
  const auto o0 = three_part_order("order_0");
  apply_score(r, game({o0}, {{perfect_delivery(o0)}}, true));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.score, 0);
  EXPECT_DOUBLE_EQ(r.efficiency, 0.0);
  ASSERT_FALSE(r.lost.empty());
  EXPECT_NE(r.lost[0].find("collision"), std::string::npos);
  // Success with a non-positive cost cannot give an infinite efficiency.
  RunResult z = sample();
  z.cost = 0.0;
  z.finalize();
  EXPECT_DOUBLE_EQ(z.efficiency, 0.0);
}

TEST(Result, UndeliveredIsExplained) {
  RunResult r;
  const auto o = three_part_order("order_0");
  apply_score(r, game({o}, {}, false));
  ASSERT_EQ(r.lost.size(), 1u);
  EXPECT_NE(r.lost[0].find("never delivered"), std::string::npos);
}

TEST(Result, MisplacedSaysWhichPartAndByHowMuch) {
  RunResult r;
  const auto o = three_part_order("order_0");
  Delivery d = perfect_delivery(o);
  d.parts[0].pose.rpy.z() += 0.5;
  apply_score(r, game({o}, {{d}}, false));
  ASSERT_EQ(r.lost.size(), 1u);
  const std::string& l = r.lost[0];
  EXPECT_NE(l.find("outside the pose tolerance"), std::string::npos) << l;
  EXPECT_NE(l.find(d.parts[0].type), std::string::npos) << l;
  EXPECT_NE(l.find("yaw +0.500 rad"), std::string::npos) << l;
}

TEST(Result, JsonRoundTrip) {
  RunResult r = sample();
  r.achievable_score = 6;
  r.lost_by_cause = {{"out of time", 2}, {"pose miss", 1}};
  r.planned_decisions = 5;
  r.peak_rss_mb = 212.5;
  r.arm1_busy = 0.25;
  r.arm2_busy = 0.5;
  r.recoveries = {{"physics re-seat", 2}};
  r.kits = "at-once";
  r.stock_spare = 2;
  r.flip_tries = 1;
  r.reclaim = 0;
  r.stopped = "max_wall";
  const nlohmann::json j = to_json(r);
  const RunResult b = run_result_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(b.order, r.order);
  EXPECT_EQ(b.engine, r.engine);
  EXPECT_EQ(b.seed, r.seed);
  EXPECT_EQ(b.success, r.success);
  EXPECT_EQ(b.score, r.score);
  EXPECT_EQ(b.max_score, r.max_score);
  EXPECT_EQ(b.arm_collision, r.arm_collision);
  EXPECT_DOUBLE_EQ(b.sim_time, r.sim_time);
  EXPECT_DOUBLE_EQ(b.wall_time, r.wall_time);
  EXPECT_DOUBLE_EQ(b.cost, r.cost);
  EXPECT_DOUBLE_EQ(b.efficiency, r.efficiency);
  EXPECT_EQ(b.retries, r.retries);
  EXPECT_EQ(b.failed_commands, r.failed_commands);
  EXPECT_DOUBLE_EQ(b.planning_time, r.planning_time);
  EXPECT_EQ(b.rollouts, r.rollouts);
  EXPECT_EQ(b.decisions, r.decisions);
  EXPECT_EQ(b.threads, r.threads);
  EXPECT_EQ(b.shipments, r.shipments);
  EXPECT_EQ(b.lost, r.lost);
  EXPECT_EQ(b.achievable_score, 6);
  EXPECT_EQ(b.planned_decisions, 5);
  EXPECT_EQ(b.recoveries, r.recoveries);
  EXPECT_DOUBLE_EQ(b.peak_rss_mb, 212.5);
  EXPECT_DOUBLE_EQ(b.arm1_busy, 0.25);
  EXPECT_DOUBLE_EQ(b.arm2_busy, 0.5);
  EXPECT_EQ(b.kits, "at-once");
  EXPECT_EQ(b.stock_spare, 2);
  EXPECT_EQ(b.flip_tries, 1);
  EXPECT_EQ(b.reclaim, 0);
  EXPECT_EQ(b.stopped, "max_wall");
  EXPECT_EQ(b.lost_by_cause, r.lost_by_cause);
  EXPECT_EQ(b.warnings, r.warnings);
  EXPECT_EQ(to_json(b), j);
  // Results written before achievable_score and lost_by_cause existed read as unknown / none.
  nlohmann::json old = j;
  old.erase("achievable_score");
  old.erase("lost_by_cause");
  old.erase("planned_decisions");
  old.erase("peak_rss_mb");
  old.erase("recoveries");
  old.erase("arm1_busy");
  old.erase("arm2_busy");
  old.erase("kits");
  old.erase("stock_spare");
  old.erase("flip_tries");
  old.erase("reclaim");
  old.erase("stopped");
  const RunResult o = run_result_from_json(old);
  EXPECT_EQ(o.kits, "") << "unknown";
  EXPECT_EQ(o.stock_spare, -1) << "unknown";
  EXPECT_EQ(o.flip_tries, -1) << "unknown";
  EXPECT_EQ(o.reclaim, -1) << "unknown";
  EXPECT_EQ(o.stopped, "") << "ran to its end";
  EXPECT_DOUBLE_EQ(o.arm1_busy, -1.0);
  EXPECT_DOUBLE_EQ(o.arm2_busy, -1.0);
  EXPECT_TRUE(o.recoveries.empty());
  EXPECT_EQ(o.planned_decisions, 0);
  EXPECT_DOUBLE_EQ(o.peak_rss_mb, 0.0);
  EXPECT_EQ(o.achievable_score, -1);
  EXPECT_TRUE(o.lost_by_cause.empty());
  // ADL hooks.
  const nlohmann::json j2 = r;
  EXPECT_EQ(j2.get<RunResult>().seed, r.seed);
}

TEST(Result, FromJsonRejectsBadInput) {
  nlohmann::json j = to_json(sample());
  nlohmann::json bad = j;
  bad.erase("score");
  EXPECT_THROW((void)run_result_from_json(bad), std::invalid_argument);
  bad = j;
  bad["schema"] = 99;
  EXPECT_THROW((void)run_result_from_json(bad), std::invalid_argument);
  bad = j;
  bad["engine"] = 3;
  EXPECT_THROW((void)run_result_from_json(bad), std::invalid_argument);
  EXPECT_THROW((void)run_result_from_json(nlohmann::json::array()), std::invalid_argument);
}

// Found by fuzz/fuzz_results (CI, stop 30): a floating-point number too large for the int it is read
// into was a static_cast with undefined behaviour; now such a number is refused, with its key.
TEST(Result, FromJsonRejectsAFloatNoIntegerFieldCanTake) {
  const nlohmann::json j = to_json(sample());
  for (const char* key : {"score", "retries", "threads", "schema", "seed", "rollouts"}) {
    nlohmann::json bad = j;
    bad[key] = 7.77778e+110;
    try {
      (void)run_result_from_json(bad);
      ADD_FAILURE() << key << " = 7.77778e+110 was read";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(key) + ": 7.77778e+110 is not an integer"),
                std::string::npos)
          << e.what();
    }
  }
  nlohmann::json bad = j;
  bad["lost_by_cause"] = {{"no good part", -3e10}};  // inside a map of ints
  EXPECT_THROW((void)run_result_from_json(bad), std::invalid_argument);
  bad = j;
  bad["score"] = 2.5;  // not integral either
  EXPECT_THROW((void)run_result_from_json(bad), std::invalid_argument);
  nlohmann::json fine = j;
  fine["sim_time"] = 7.77778e+110;  // a floating-point field takes any double
  fine["score"] = 4.0;              // an integral float fits an int field
  fine["rollouts"] = 3.0e16;        // and a long one beyond int's range
  const RunResult r = run_result_from_json(fine);
  EXPECT_DOUBLE_EQ(r.sim_time, 7.77778e+110);
  EXPECT_EQ(r.score, 4);
  EXPECT_EQ(r.rollouts, 30000000000000000L);
}

TEST(Result, WriteAtomicAndReadBack) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("raekit_metrics_result_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "result.json";
  const RunResult r = sample();
  write_result_atomic(path, r);
  const RunResult b = read_result(path);
  EXPECT_EQ(to_json(b), to_json(r));
  {
    std::ofstream(path) << "{ not json";
  }
  EXPECT_THROW((void)read_result(path), std::invalid_argument);
  EXPECT_THROW((void)read_result(dir / "absent.json"), std::runtime_error);
  std::filesystem::remove_all(dir);
}
