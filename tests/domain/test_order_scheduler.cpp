// The orders' schedule (OrderScheduler): updates, interruptions, deferred orders, without
// simulation (the engine's stacks are posted, never stepped).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "domain/fake_platform.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/order_scheduler.hpp"

using namespace raekit;
using namespace raekit::domain;
using raekit::domain::testing::FakeCellPlatform;

namespace {

orders::Order gear_order(const std::string& id, const std::string& destination,
                         const std::string& replaces = "") {
  orders::Order o;
  o.id = id;
  o.replaces = replaces;
  o.destinations = {destination};
  orders::Product p;
  p.name = "p0";
  p.type = "gear_part";
  o.products.push_back(p);
  return o;
}

/// A scheduler over a real engine that is never stepped: the orders' stacks are posted only.
struct Schedule {
  void announce(const orders::Order& o) { ann.push_back(sim::Announcement{b.time(), o}); }
  void step() { scheduler.step(ann, false); }
  acting::MethodLibrary lib = make_library();
  Belief b;
  FakeCellPlatform platform{b};
  acting::FirstSelector first;
  acting::Engine engine{lib, platform, first, b};
  JsonlTrace trace{"", [] { return 0.0; }};
  MethodOptions methods;
  OrderScheduler scheduler{engine, b, trace, 1, methods};
  std::vector<sim::Announcement> ann;
};

}  // namespace

TEST(OrderScheduler, ANewOrderInterruptsTheOneInProgressWhenAnAgvIsFree) {
  Schedule s;
  s.announce(gear_order("o", "agv1"));
  s.step();
  EXPECT_EQ(s.scheduler.current(), "o");
  s.announce(gear_order("n", "agv2"));
  s.step();
  EXPECT_EQ(s.scheduler.paused_by().at("o"), "n");
  EXPECT_EQ(s.scheduler.queue(), std::vector<std::string>{"n"});
}

TEST(OrderScheduler, ANewOrderAnnouncedWithAnUpdateInterruptsTheUpdate) {
  // The update aborts the order in progress, so none is in progress when the new order is
  // read in the same tick: it still has the priority over the update, and interrupts it once
  // the update runs (before: it waited behind the whole update).
  Schedule s;
  s.announce(gear_order("o", "agv1"));
  s.step();
  s.announce(gear_order("o_update_0", "agv1", "o"));
  s.announce(gear_order("n", "agv2"));
  s.step();
  EXPECT_EQ(s.scheduler.current(), "o_update_0");
  s.step();
  ASSERT_EQ(s.scheduler.paused_by().count("o_update_0"), 1u);
  EXPECT_EQ(s.scheduler.paused_by().at("o_update_0"), "n");
}

TEST(OrderScheduler, ANewOrderWaitsWhileTheOneInProgressHoldsItsOnlyAgv) {
  Schedule s;
  s.announce(gear_order("o", "agv1"));
  s.step();
  s.b.kits[0].agv = 1;  // o's kit is built on agv1
  s.announce(gear_order("n", "agv1"));
  s.step();
  EXPECT_TRUE(s.scheduler.paused_by().empty());
  EXPECT_EQ(s.scheduler.queue(), std::vector<std::string>{"n"});
  s.b.kits[0].delivered = true;  // agv1 is free again
  s.step();
  EXPECT_EQ(s.scheduler.paused_by().at("o"), "n");
}
