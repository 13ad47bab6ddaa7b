// ARIAC 2019's own scorer unit tests (osrf_gear/test/test_ariac_scorer.cpp), transcribed as data
// in ../shared/ariac/scoring/2019/unit_cases.yaml and read in place: one test per case.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <regex>
#include <string>
#include <vector>

#include "raekit/metrics/scorer.hpp"

using namespace raekit;
using namespace raekit::metrics;

namespace {

const std::string kFile = std::string(RAEKIT_ARIAC_DIR) + "/scoring/2019/unit_cases.yaml";

/// [x, y, z, roll, pitch, yaw] (make_pose), or position + quat [w, x, y, z].
Pose pose_of(const YAML::Node& n) {
  if (n["pose"]) {
    const auto v = n["pose"].as<std::vector<double>>();
    Pose p;
    p.xyz = {v.at(0), v.at(1), v.at(2)};
    p.rpy = {v.at(3), v.at(4), v.at(5)};
    return p;
  }
  const auto x = n["position"].as<std::vector<double>>();
  const auto q = n["quat"].as<std::vector<double>>();
  return Pose::from_quaternion({x.at(0), x.at(1), x.at(2)},
                               Eigen::Quaterniond(q.at(0), q.at(1), q.at(2), q.at(3)));
}

orders::Product product_of(const YAML::Node& n) {
  orders::Product p;
  p.type = n["type"].as<std::string>();
  p.pose = pose_of(n);
  return p;
}

ScoredOrder order_of(const YAML::Node& n) {
  ScoredOrder o;
  o.id = n["id"].as<std::string>();
  for (const auto& s : n["shipments"]) {
    WantedShipment w;
    w.type = s["type"].as<std::string>();
    w.destination = s["agv"].as<std::string>("");
    for (const auto& p : s["products"]) w.products.push_back(product_of(p));
    o.shipments.push_back(std::move(w));
  }
  return o;
}

/// The detected destination: ARIAC's tray link names; "" (not given) is neither AGV's tray.
int agv_of(const std::string& dest) {
  if (dest == "agv1::kit_tray_1::kit_tray_1::tray") return 1;
  if (dest == "agv2::kit_tray_2::kit_tray_2::tray") return 2;
  return 0;
}

Delivery submission_of(const YAML::Node& n) {
  Delivery d;
  d.time = n["t"].as<double>();
  d.shipment_type = n["shipment_type"].as<std::string>();
  d.agv = agv_of(n["dest"].as<std::string>(""));
  for (const auto& p : n["products"])
    d.parts.push_back({p["type"].as<std::string>(), pose_of(p), p["faulty"].as<bool>(false), ""});
  return d;
}

/// The test's random shifts of x, y and z in [-0.02, 0.02] (time-seeded upstream): here the
/// corners of that box, each product a different one, so the worst xy error (0.0283 m) is in.
Delivery shifted_copy(const WantedShipment& w, double t) {
  static const std::array<std::array<double, 3>, 4> kShift = {
      {{0.02, 0.02, -0.02}, {-0.02, 0.02, 0.02}, {-0.02, -0.02, 0.0}, {0.02, -0.02, 0.01}}};
  Delivery d;
  d.time = t;
  d.shipment_type = w.type;
  d.agv = 0;
  for (size_t i = 0; i < w.products.size(); ++i) {
    TrayPart p{w.products[i].type, w.products[i].pose, false, ""};
    const auto& s = kShift[i % kShift.size()];
    p.pose.xyz += Eigen::Vector3d(s[0], s[1], s[2]);
    d.parts.push_back(p);
  }
  return d;
}

struct Game {
  std::vector<OrderEvent> orders;
  std::vector<Delivery> submissions;
  bool collision = false;
  [[nodiscard]] TrialScore score() const { return score_game(orders, submissions, collision); }
};

const OrderScore* find_order(const TrialScore& t, const std::string& id) {
  for (const auto& o : t.orders)
    if (o.id == id) return &o;
  return nullptr;
}

/// Apply one expected key ("total", "order_0_complete", ...) as the upstream test asserts it.
void check_expected(const TrialScore& t, const std::string& key, const YAML::Node& v) {
  static const std::regex order_key(R"(^(order_\d+)_(complete|time_taken|total|completion_score)$)");
  std::smatch m;
  if (key == "total") {
    EXPECT_EQ(t.total, v.as<int>());
  } else if (key == "pose_points") {
    int pose = 0;
    for (const auto& o : t.orders)
      for (const auto& s : o.shipments) pose += s.pose;
    EXPECT_EQ(pose, v.as<int>());
  } else if (std::regex_match(key, m, order_key)) {
    const OrderScore* o = find_order(t, m[1].str());
    ASSERT_NE(o, nullptr) << "no order " << m[1].str();
    const std::string what = m[2].str();
    if (what == "complete") EXPECT_EQ(o->all_submitted(), v.as<bool>());
    if (what == "time_taken") EXPECT_NEAR(o->time_taken, v.as<double>(), 1e-9);
    if (what == "total") EXPECT_EQ(o->weighted(), v.as<int>());  // GameScore zeroes, not orders
    if (what == "completion_score") EXPECT_EQ(o->raw(), v.as<int>());
  } else if (key != "formula" && key != "note") {
    ADD_FAILURE() << "unknown expected key " << key;
  }
}

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const auto& c : YAML::LoadFile(kFile)["cases"]) names.push_back(c["name"].as<std::string>());
  return names;
}

class AriacUnitCase : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(AriacUnitCases, AllThirtyThreeAreRead) { EXPECT_EQ(case_names().size(), 33u); }

TEST_P(AriacUnitCase, ScoresAsAriac2019) {
  YAML::Node c;
  for (const auto& x : YAML::LoadFile(kFile)["cases"])
    if (x["name"].as<std::string>() == GetParam()) c.reset(x);
  ASSERT_TRUE(c) << GetParam();
  Game g;
  YAML::Node permuted;  // submit_every_permutation: each ordering is a game of its own
  bool every_permutation = false;
  for (const auto& ev : c["events"]) {
    if (ev["start"]) {
      g.orders.push_back({ev["start"]["t"].as<double>(), order_of(ev["start"]["order"])});
    } else if (ev["update"]) {
      OrderEvent e{ev["update"]["t"].as<double>(), order_of(ev["update"]["order"])};
      e.order.replaces = ev["update"]["original"].as<std::string>();
      g.orders.push_back(std::move(e));
    } else if (ev["submit"]) {
      g.submissions.push_back(submission_of(ev["submit"]));
    } else if (ev["submit_each_shipment"]) {
      const double t = ev["submit_each_shipment"]["t"].as<double>();
      for (const auto& w : g.orders.back().order.shipments)
        g.submissions.push_back(shifted_copy(w, t));
    } else if (ev["submit_every_permutation"]) {
      permuted.reset(ev["submit_every_permutation"]);
      every_permutation = true;
    } else if (ev["collide"]) {
      g.collision = true;
    } else if (ev["check"]) {
      for (const auto& kv : ev["check"])
        check_expected(g.score(), kv.first.as<std::string>(), kv.second);
    } else {
      FAIL() << "unknown event in " << GetParam();
    }
  }
  if (every_permutation) {
    const Delivery d = submission_of(permuted);
    std::vector<size_t> order(d.parts.size());
    std::iota(order.begin(), order.end(), 0);
    int orderings = 0;
    do {
      Game one = g;
      Delivery p = d;
      for (size_t i = 0; i < order.size(); ++i) p.parts[i] = d.parts[order[i]];
      one.submissions.push_back(p);
      for (const auto& kv : c["expected"])
        check_expected(one.score(), kv.first.as<std::string>(), kv.second);
      ++orderings;
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_EQ(orderings, 120);
    return;
  }
  const TrialScore t = g.score();
  EXPECT_EQ(t.rules, ScoreRules::Ariac2019);
  for (const auto& kv : c["expected"]) check_expected(t, kv.first.as<std::string>(), kv.second);
}

INSTANTIATE_TEST_SUITE_P(UnitCases, AriacUnitCase, ::testing::ValuesIn(case_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
