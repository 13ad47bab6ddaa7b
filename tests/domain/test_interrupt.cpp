// Pausing an order for a higher-priority one, and the discard area, without simulation.
#include <gtest/gtest.h>

#include <optional>

#include <fmt/format.h>

#include "domain/fake_platform.hpp"
#include "domain/helpers.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/preconditions.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::FakeCellPlatform;
using raekit::domain::testing::in_bin;
namespace L = raekit::sim::layout;

namespace {

orders::Order two_gears(const std::string& id) {
  orders::Order o;
  o.id = id;
  o.destinations = {"agv1"};
  for (int i = 0; i < 2; ++i) {
    orders::Product p;
    p.name = fmt::format("p{}", i);
    p.type = "gear_part";
    p.pose.xyz = Eigen::Vector3d(i == 0 ? 0.1 : -0.1, -0.1, 0);
    o.products.push_back(p);
  }
  return o;
}

/// Runs `task` (fulfil_order(id) by default) on the fake platform until idle; returns whether it
/// succeeded.
bool run(const acting::MethodLibrary& lib, Belief& b, FakeCellPlatform& platform,
         const std::string& id, std::optional<acting::Task> task = std::nullopt) {
  acting::FirstSelector first;
  acting::Engine engine(lib, platform, first, b);
  const auto stack = engine.post_task(task ? *task : acting::Task{"fulfil_order", {id}});
  for (int i = 0; i < 5000 && engine.step(); ++i) b.set_time(b.time() + 0.1);
  EXPECT_TRUE(engine.idle());
  const auto out = engine.outcome(stack);
  return out && out->success;
}

/// Order "o" (two gears on agv1) announced, `gears` gears in bin 5, the library and a fake
/// platform.
struct TwoGearKit {
  explicit TwoGearKit(int gears) {
    b.announce(two_gears("o"));
    for (int i = 0; i < gears; ++i)
      b.add_part("gear_part", in_bin(5, i == 0 ? -0.1 : 0.1), Where::Bin, 5);
  }
  /// Runs fulfil_order(o), which is asked to pause as the `n`-th descend_to ends (a part being
  /// placed); returns how many descents ran.
  int run_paused_at_descent(int n) {
    int descents = 0;
    platform.on_done = [this, n, &descents](const acting::Command& c) {
      if (c.name == "descend_to" && ++descents == n) b.paused.push_back("o");
    };
    EXPECT_TRUE(run(lib, b, platform, "o"));
    platform.on_done = nullptr;
    return descents;
  }
  acting::MethodLibrary lib = make_library();
  Belief b;
  FakeCellPlatform platform{b};
};

}  // namespace

TEST(Interrupt, PausedOrderStopsAfterItsTransferAndResumesWithItsTray) {
  TwoGearKit t(2);
  auto& [lib, b, platform] = t;
  // A higher-priority order arrives while the first gear is being placed.
  ASSERT_GE(t.run_paused_at_descent(1), 1);
  const Kit& k = b.kits[0];
  EXPECT_FALSE(k.finished);
  EXPECT_FALSE(k.delivered);
  EXPECT_EQ(k.agv, 1);
  EXPECT_EQ(k.slots[0].state, SlotState::Placed) << "the transfer under way is finished";
  EXPECT_TRUE(k.slots[0].checked) << "and checked";
  EXPECT_EQ(k.slots[1].state, SlotState::Pending);
  EXPECT_EQ(b.arm(1).held, 0) << "nothing left in the gripper";
  EXPECT_TRUE(b.completed.empty());
  EXPECT_EQ(platform.deliveries, 0);

  b.paused.clear();  // resumed
  EXPECT_TRUE(run(lib, b, platform, "o"));
  EXPECT_TRUE(b.kits[0].delivered);
  EXPECT_EQ(b.kits[0].slots[0].attempts, 1) << "the gear placed before the pause is kept";
  EXPECT_EQ(b.kits[0].slots[1].state, SlotState::Placed);
  EXPECT_EQ(b.completed, std::vector<std::string>{"o"});
}

TEST(Interrupt, APausedKitWithNothingLeftToDoIsDeliveredAndFreesItsAgv) {
  TwoGearKit t(2);
  auto& [lib, b, platform] = t;
  // The higher-priority order arrives while the last gear is being placed: the kit is complete
  // once that transfer and its check end.
  ASSERT_EQ(t.run_paused_at_descent(2), 2);
  const Kit& k = b.kits[0];
  EXPECT_EQ(k.slots[1].state, SlotState::Placed);
  EXPECT_TRUE(k.slots[1].checked);
  EXPECT_TRUE(k.delivered) << "a complete kit is not left on its AGV";
  EXPECT_EQ(platform.deliveries, 1);
  EXPECT_TRUE(agv_free(b, 1, Kit{})) << "its AGV is free for the order that paused it";
  EXPECT_TRUE(b.completed.empty()) << "the order itself is paused, not completed";

  b.paused.clear();  // resumed: nothing left, it completes without another delivery
  EXPECT_TRUE(run(lib, b, platform, "o"));
  EXPECT_EQ(platform.deliveries, 1);
  EXPECT_EQ(b.completed, std::vector<std::string>{"o"});
}

TEST(Interrupt, APausedKitWhosePendingSlotsHaveNoPartLeftIsDelivered) {
  TwoGearKit t(1);  // one gear for two slots
  auto& [lib, b, platform] = t;
  // The pause comes while the gear is placed: the second slot has no part left to wait for.
  ASSERT_GE(t.run_paused_at_descent(1), 1);
  const Kit& k = b.kits[0];
  EXPECT_EQ(k.slots[0].state, SlotState::Placed);
  EXPECT_EQ(k.slots[1].state, SlotState::Pending);
  EXPECT_TRUE(k.delivered) << "delivered with what it holds: its AGV is free";
  EXPECT_EQ(platform.deliveries, 1);
}

// The order that paused a kit may run to the time limit: at the deadline the paused kit is
// delivered with what it holds (run.cpp posts deliver_kit for each deadline_deliveries entry).
TEST(Interrupt, APausedKitHoldingPartsIsDeliveredAtTheDeadline) {
  TwoGearKit t(2);
  auto& [lib, b, platform] = t;
  MethodOptions o;
  b.time_limit = 500.0;
  ASSERT_GE(t.run_paused_at_descent(1), 1);
  const Kit& k = b.kits[0];
  ASSERT_EQ(k.slots[0].state, SlotState::Placed);
  ASSERT_EQ(k.slots[1].state, SlotState::Pending);
  ASSERT_FALSE(k.delivered) << "paused with a gear left to place";
  const std::vector<std::string> waiting{"o"};
  EXPECT_TRUE(deadline_deliveries(b, waiting, o).empty()) << "time left: it waits its turn";
  b.set_time(500.0 - o.time_reserve + 0.5);
  const auto due = deadline_deliveries(b, waiting, o);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0], (std::pair<std::string, int>{"o", 0}));
  EXPECT_TRUE(deadline_deliveries(b, {}, o).empty()) << "only the kits of waiting orders";
  EXPECT_TRUE(run(lib, b, platform, "o", acting::Task{"deliver_kit", {std::string("o"), 0}}));
  EXPECT_TRUE(k.delivered);
  EXPECT_EQ(platform.deliveries, 1);
  EXPECT_TRUE(deadline_deliveries(b, waiting, o).empty()) << "delivered: not again";
}

TEST(Interrupt, PausingFollowsUpdatesToTheirRoot) {
  Belief b;
  b.announce(two_gears("o"));
  orders::Order u = two_gears("o_update_0");
  u.replaces = "o";
  b.announce(u);
  b.paused.push_back("o");
  EXPECT_TRUE(b.pausing("o"));
  EXPECT_TRUE(b.pausing("o_update_0"));
  EXPECT_FALSE(b.pausing("p"));
}

TEST(Interrupt, NewOrderTakesTheFreeAgvWhenTheOtherHoldsAPausedKit) {
  const acting::MethodLibrary lib = make_library();
  Belief b;
  b.announce(two_gears("o"));
  b.kits[0].agv = 1;  // paused, half built on agv1
  orders::Order n = two_gears("n");
  n.destinations = {"any"};
  for (auto& p : n.products) p.pose.xyz.y() = 0.0;
  b.announce(n);
  std::vector<std::string> chosen;
  for (const auto& m : lib.instances(acting::Task{"build_kit", {"n", 0}}, b))
    chosen.push_back(m.to_string());
  EXPECT_EQ(chosen, std::vector<std::string>{"m_on_agv(2)"});
}

TEST(Discard, TheDiscardAreaIsOffEveryTrayAndBin) {
  for (int arm = 1; arm <= 2; ++arm) {
    const Eigen::Vector3d end = discard_transit_end(arm);
    EXPECT_TRUE(over_discard_area(arm, end)) << arm;
    EXPECT_FALSE(over_discard_area(3 - arm, end)) << arm;
    // Below every point of the area, a falling part lands on no resting surface.
    for (double x = L::kBinX - L::kBinSize / 2; x <= L::kBinX + L::kBinSize / 2; x += 0.05)
      for (double y = 0.0; y <= 4.0; y += 0.02) {
        const Eigen::Vector3d p(x, arm == 1 ? y : -y, 1.2);
        if (!over_discard_area(arm, p)) continue;
        for (double z : {L::kBinFloorZ, L::kTrayZ, L::kBeltTopZ}) {
          const Eigen::Vector3d below(p.x(), p.y(), z + 0.01);
          EXPECT_EQ(Belief::locate(below, nullptr), Where::Unknown) << below.transpose();
        }
      }
  }
}
