// fulfil_order(order): every shipment in turn, then the order is completed.
#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

void register_order(MethodLibrary& lib, const Options&) {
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
                  if_([](const Context& c) { return !paused(c); },
                      {step([](const Context& c) -> Step {
                        for (const auto& k : belief(c).kits)
                          if (k.live_for(c.arg(0).as_string()))
                            return Subtask{Task{"build_kit", {k.order, k.shipment}}, {}};
                        return Done{};
                      })}),
              }),
          // Paused for a higher-priority order: end here; run.cpp resumes the order later.
          if_([](const Context& c) { return !paused(c); },
              {assign<Belief>("order completed", [](Belief& b, const Context& c) {
                b.completed.push_back(c.arg(0).as_string());
              })}),
      })});
}

}  // namespace raekit::domain::methods
