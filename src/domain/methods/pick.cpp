// get_part(arm, type): which part (one instance per candidate), from where.
// pick_from(arm, part): a known part (the relay's hand-off, a dropped part re-seen).
#include <string>
#include <utility>

#include "common.hpp"
#include "families.hpp"

namespace raekit::domain::methods {

void register_pick(MethodLibrary& lib, const Options& o) {
  using namespace acting;
  IntOf arm0 = [](const Context& c) { return to_int(c.arg(0)); };
  IntOf part0 = [](const Context& c) { return to_int(c.param(0)); };
  IntOf part_arg = [](const Context& c) { return to_int(c.arg(1)); };
  // Wait for a belt part the belt prior expects soon, instead of fetching one from farther away
  // (or through the other arm): whether that pays depends on when it comes, which RAE-Plan's
  // rollouts sample.
  lib.add(MethodTemplate{
      .name = "m_await_belt",
      .task = "get_part",
      .applicable = applicable<Belief>([=](const Task& t, const Values&, const Belief& b) {
        const std::string& type = t.args.at(1).as_string();
        return belt_awaitable(b, int_arg(t, 0), type, o) &&
               !stray_to_take_first(b, int_arg(t, 0), type, o);
      }),
      .body = program({
          assign<Belief>("await since := now",
                         [](Belief& b, const Context& c) {
                           b.arm(to_int(c.arg(0))).await_since = b.time();
                         }),
          while_(
              [=](const Context& c) {
                const Belief& b = belief(c);
                return belt_fetchable(b, to_int(c.arg(0)), c.arg(1).as_string(), o).empty() &&
                       b.time() - b.arm(to_int(c.arg(0))).await_since < o.await_belt_max;
              },
              {command(cmd::wait(0.5))}),
          step([=](const Context& c) -> Step {
            // The one farthest along the belt: it comes into reach first.
            const Belief& b = belief(c);
            int best = 0;
            for (int id : belt_fetchable(b, to_int(c.arg(0)), c.arg(1).as_string(), o))
              if (!best || b.predicted(*b.find(id)).y() < b.predicted(*b.find(best)).y())
                best = id;
            if (!best) return Fail{"no belt part came"};
            return Subtask{Task{"pick_from", {c.arg(0), best}}, {}};
          }),
      })});
  // get_part(arm, type) by a part of the type at `where` (one instance per candidate part).
  auto from = [=](std::string name, Where where) {
    return MethodTemplate{
        .name = std::move(name),
        .task = "get_part",
        .parameters = {"part"},
        .params = bindings<Belief>([=](const Task& t, const Belief& b) {
          std::vector<Values> out;
          for (int id : fetchable_at(b, int_arg(t, 0), t.args.at(1).as_string(), where, o))
            out.push_back({id});
          return out;
        }),
        .applicable = applicable<Belief>([=](const Task& t, const Values& p, const Belief& b) {
          const int arm = int_arg(t, 0);
          return can_take(b, arm, to_int(p[0]), where, o) &&
                 (where == Where::Tray || !stray_to_take_first(b, arm, t.args.at(1).as_string(), o));
        }),
        .body = program(pick_steps(arm0, part0, where == Where::Belt, o)),
        .finally = leave_spot_unless_gripping(arm0)};
  };
  // A part the cameras see on a tray that we did not put there (dropped, or placed off its
  // target so that the slot's check did not find it): re-picked first, and while one lying
  // upright can be, the other methods do not apply (stray_to_take_first). One left on the slot's
  // spot is in the way of every other part placed there (ARIAC final_01 with both arms at work:
  // a second gasket pressed onto the first until the place timed out).
  lib.add(from("m_from_tray", Where::Tray));
  lib.add(from("m_from_bin", Where::Bin));
  lib.add(from("m_from_belt", Where::Belt));
  // pick_from(arm, part) where `pickable` says the known part is.
  auto pick_known = [=](std::string name, bool (*pickable)(const Belief&, int), bool belt) {
    return MethodTemplate{
        .name = std::move(name),
        .task = "pick_from",
        .applicable = applicable<Belief>([=](const Task& t, const Values&, const Belief& b) {
          return pickable(b, int_arg(t, 1));
        }),
        .body = program(pick_steps(arm0, part_arg, belt, o)),
        .finally = leave_spot_unless_gripping(arm0)};
  };
  lib.add(pick_known("m_pick_bin", pickable_from_bin, false));
  lib.add(pick_known("m_pick_belt", pickable_from_belt, true));
}

}  // namespace raekit::domain::methods
