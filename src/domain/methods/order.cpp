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
                  // Wait until a kit can go on an allowed AGV (kit_round: another order's
                  // kit may hold it). Any kit, not the first: a priority order's first kit
                  // bound for the AGV a paused kit held waited there while its second kit's
                  // AGV was free (a generated finals trial, to the deadline).
                  while_(
                      [](const Context& c) {
                        return !paused(c) && kits_in_round(c) == 0;
                      },
                      {command(cmd::wait(1.0))}),
                  // Kits on both AGVs: each arm builds the one on its side, at once (a stack
                  // per kit; docs/rae.md, concurrent subtasks). Their AGVs are bound first, so
                  // that the two stacks' build_kit choices cannot both take one AGV. Otherwise
                  // the first kit of the round.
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
                             const auto round = kit_round(belief(c), c.arg(0).as_string());
                             if (round.empty()) return Done{};
                             return Subtask{
                                 Task{"build_kit", {c.arg(0).as_string(), round.front().first}},
                                 {}};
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
