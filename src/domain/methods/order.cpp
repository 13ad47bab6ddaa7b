// fulfil_order(order): the shipments, those on different AGVs at once, then the order is
// completed.
#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

namespace {

/// How many of the order's kits can be built at once now (kit_round: one per free AGV).
std::size_t kits_in_round(const Context& c) {
  return kit_round(belief(c), c.arg(0).as_string()).size();
}

}  // namespace

void register_order(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  lib.add(MethodTemplate{
      .name = "m_fulfil",
      .task = "fulfil_order",
      .body = program({
          subtask("clear_hands"),
          while_(
              [](const Context& c) {
                return !paused(c) && belief(c).has_live_kit(c.arg(0).as_string());
              },
              {
                  // Wait for an allowed AGV (the other may be away delivering).
                  while_(
                      [](const Context& c) {
                        if (paused(c)) return false;
                        const Belief& b = belief(c);
                        for (const auto& k : b.kits) {
                          if (!k.live_for(c.arg(0).as_string())) continue;
                          if (k.agv) return !agv_free(b, k.agv, k);
                          for (int a : allowed_agvs(k.destination))
                            if (agv_free(b, a, k)) return false;
                          return true;
                        }
                        return false;
                      },
                      {command(cmd::wait(1.0))}),
                  // Kits on both AGVs: each arm builds the one on its side, at once (a stack
                  // per kit; docs/rae.md, concurrent subtasks). Their AGVs are bound first, so
                  // that the two stacks' build_kit choices cannot both take one AGV. Otherwise
                  // the first live kit.
                  if_([](const Context& c) { return !paused(c); },
                      {if_([=](const Context& c) { return o.kits_at_once && kits_in_round(c) >= 2; },
                           {assign<Belief>("kit.agv := its AGV in the round",
                                           [](Belief& b, const Context& c) {
                                             for (auto [s, agv] :
                                                  kit_round(b, c.arg(0).as_string()))
                                               kit_of(b, c.arg(0).as_string(), s).agv = agv;
                                           }),
                            concurrent_of([](const Context& c) {
                              std::vector<Task> out;
                              for (auto [s, agv] : kit_round(belief(c), c.arg(0).as_string()))
                                out.push_back(Task{"build_kit", {c.arg(0).as_string(), s}});
                              return out;
                            })},
                           {step([](const Context& c) -> Step {
                             for (const auto& k : belief(c).kits)
                               if (k.live_for(c.arg(0).as_string()))
                                 return Subtask{Task{"build_kit", {k.order, k.shipment}}, {}};
                             return Done{};
                           })})}),
              }),
          // Paused for a higher-priority order: end here; run.cpp resumes the order later.
          if_([](const Context& c) { return !paused(c); },
              {assign<Belief>("order completed", [](Belief& b, const Context& c) {
                b.completed.push_back(c.arg(0).as_string());
              })}),
      })});
}

}  // namespace raekit::domain::methods
