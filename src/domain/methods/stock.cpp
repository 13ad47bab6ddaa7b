// stock_part(arm, part): an idle arm stores a passing belt part in a bin (the conveyor as a
// source, issue 19). A belt part passes once: a type that only the belt brings is gone when an
// order announced later wants it (ARIAC 2019's example_custom_config: the pulleys pass in the
// first minute, the order wanting two of them comes at 115 s). The run loop posts the event
// (post_stock_events, run.cpp) when part_to_stock names a part; kits then take it from the bin
// like any bin part.
#include <string>
#include <utility>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

void register_stock(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  IntOf arm0 = [](const Context& c) { return to_int(c.arg(0)); };
  IntOf part1 = [](const Context& c) { return to_int(c.arg(1)); };
  std::vector<Stmt> body{
      // The check and the claim in one Progress. A kit that took the arm since the event was
      // posted keeps it (waiting for it, the part would pass).
      assign<Belief>("claim arm to stock",
                     [](Belief& b, const Context& c) {
                       ArmBelief& a = b.arm(to_int(c.arg(0)));
                       if (a.owner.empty()) a.owner = kStockOwner;
                     }),
      if_([](const Context& c) { return belief(c).arm(to_int(c.arg(0))).owner != kStockOwner; },
          {fail("arm taken")}),
  };
  // part_to_stock's bound, checked again after any wait for the work spot.
  body = cat(std::move(body),
             pick_steps(arm0, part1, true, o, /*recover=*/false,
                        [](const Context& c) { return stock_min_y(to_int(c.arg(0))); }));
  body = cat(std::move(body), stock_held_steps(arm0, o));
  lib.add(MethodTemplate{
      .name = "m_stock",
      .task = "stock_part",
      .applicable = applicable<Belief>([](const Task& t, const Values&, const Belief& b) {
        return pickable_from_belt(b, int_arg(t, 1));
      }),
      .body = program(std::move(body)),
      .finally = release_arms([](const Context&) { return std::string(kStockOwner); })});
}

}  // namespace raekit::domain::methods
