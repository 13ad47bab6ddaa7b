#include "raekit/domain/engines.hpp"

#include <map>
#include <mutex>
#include <set>

#include <fmt/format.h>

#include "raekit/common/error.hpp"
#include "raekit/domain/rollout.hpp"
#include "raekit/planning/rae_plan.hpp"
#include "raekit/planning/selector.hpp"

namespace raekit::domain {

namespace {

using TraceFn = std::function<void(const std::string&, nlohmann::json)>;

nlohmann::json to_json(const planning::DecisionRecord& r) {
  nlohmann::json cands = nlohmann::json::array();
  for (const auto& e : r.estimates) {
    cands.push_back({{"method", e.method},
                     {"evaluated", e.evaluated},
                     {"rollouts", e.rollouts},
                     {"success", e.success_rate},
                     {"cost", e.mean_cost},
                     {"efficiency", e.efficiency},
                     {"truncated", e.truncated},
                     {"sim_time", e.mean_sim_time},
                     {"failure", e.failure}});
  }
  return {{"decision", r.decision},
          {"stack", r.stack},
          {"depth", r.depth},
          {"retry", r.retry},
          {"task", r.task},
          {"candidates", std::move(cands)},
          {"chosen", r.chosen},
          {"method", r.estimates.at(r.chosen).method},
          {"rollouts", r.rollouts},
          {"wall_s", r.wall_s},
          {"cap_hit", r.cap_hit},
          {"budget_hit", r.budget_hit},
          {"fell_back", r.fell_back}};
}

/// What became of each planned decision: follows the chosen method instance on its stack and
/// traces "plan_outcome" {decision, task, method, success, cost, reason} when it ends. A method
/// failed when RAE retried it (on_retry); it succeeded when it left its stack another way (the
/// engine reports no successful pop, so that is noticed at the stack's next event, before any
/// later cost is added). Cost = the stack's cost while the method was on it.
class DecisionOutcomes final : public acting::Listener {
 public:
  explicit DecisionOutcomes(TraceFn trace) : trace_(std::move(trace)) {}
  void set_engine(const acting::Engine* engine) { engine_ = engine; }
  /// A decision was planned (RaePlanSelector's callback, before the engine's on_decision).
  void planned(std::uint64_t decision) { planned_.insert(decision); }

  void on_decision(acting::StackId stack, const acting::Task& task,
                   const std::vector<acting::MethodInstance>& candidates, std::size_t chosen,
                   const acting::ChoiceContext& c) override {
    // A choice at depth d: whatever was open at depth >= d on this stack has left it (a failure
    // was already closed by on_retry).
    close_from(stack, c.depth, true, "");
    if (!planned_.erase(c.decision)) return;
    open_.push_back({c.decision, stack, c.depth, task, candidates.at(chosen), stack_cost(stack)});
  }
  void on_command_start(acting::StackId stack, const acting::Command&,
                        acting::CommandId) override {
    check(stack);
  }
  void on_assign(acting::StackId stack, const std::string&) override { check(stack); }
  void on_goal_skipped(acting::StackId stack, const acting::Task&) override { check(stack); }
  void on_retry(acting::StackId stack, const acting::Task&, const acting::MethodInstance& method,
                const std::string& reason) override {
    // The failed element was popped: it was at depth == the stack's size now.
    const std::size_t depth = stack_size(stack);
    for (auto it = open_.begin(); it != open_.end();) {
      if (it->stack == stack && it->depth == depth && it->method.same_as(method)) {
        emit(*it, false, reason);
        it = open_.erase(it);
      } else {
        ++it;
      }
    }
    check(stack);
  }
  void on_stack_done(acting::StackId stack, const acting::Task&, bool success,
                     const std::string& reason) override {
    // Every failed method had its on_retry; what is still open ends with the stack (an abort
    // is a failure). No check(): the finished stack's elements are already empty.
    for (auto it = open_.begin(); it != open_.end();) {
      if (it->stack == stack) {
        emit(*it, success, success ? "" : reason);
        it = open_.erase(it);
      } else {
        ++it;
      }
    }
  }

 private:
  struct Open {
    std::uint64_t decision;
    acting::StackId stack;
    std::size_t depth;
    acting::Task task;
    acting::MethodInstance method;
    double cost0;
  };

  const acting::RefinementStack* find(acting::StackId stack) const {
    if (!engine_) return nullptr;
    for (const auto& s : engine_->agenda())
      if (s.id == stack) return &s;
    return nullptr;
  }
  std::size_t stack_size(acting::StackId stack) const {
    const auto* s = find(stack);
    return s ? s->elements.size() : 0;
  }
  double stack_cost(acting::StackId stack) const {
    const auto* s = find(stack);
    return s ? s->cost : last_cost_.count(stack) ? last_cost_.at(stack) : 0.0;
  }
  /// Open decisions of `stack` whose element is gone or replaced: they succeeded.
  void check(acting::StackId stack) {
    const auto* s = find(stack);
    if (!s) return;
    last_cost_[stack] = s->cost;
    for (auto it = open_.begin(); it != open_.end();) {
      const bool gone = it->stack == stack &&
                        (it->depth >= s->elements.size() ||
                         !s->elements[it->depth].method.same_as(it->method) ||
                         s->elements[it->depth].task.to_string() != it->task.to_string());
      if (gone) {
        emit(*it, true, "");
        it = open_.erase(it);
      } else {
        ++it;
      }
    }
  }
  void close_from(acting::StackId stack, std::size_t depth, bool success,
                  const std::string& reason) {
    check(stack);
    for (auto it = open_.begin(); it != open_.end();) {
      if (it->stack == stack && it->depth >= depth) {
        emit(*it, success, reason);
        it = open_.erase(it);
      } else {
        ++it;
      }
    }
  }
  void emit(const Open& o, bool success, const std::string& reason) {
    if (!trace_) return;
    trace_("plan_outcome", {{"decision", o.decision},
                            {"stack", o.stack},
                            {"task", o.task.to_string()},
                            {"method", o.method.to_string()},
                            {"success", success},
                            {"cost", stack_cost(o.stack) - o.cost0},
                            {"reason", reason}});
  }

  TraceFn trace_;
  const acting::Engine* engine_ = nullptr;
  std::set<std::uint64_t> planned_;
  std::vector<Open> open_;
  std::map<acting::StackId, double> last_cost_;  ///< a finished stack's last known cost
};

EngineSelector make_rae_plan(const SelectorContext& c) {
  if (!c.cell || !c.trial || !c.library)
    throw InputError("engine", 0, "rae-plan needs the cell, the trial and the method library");
  KittingRolloutOptions ro;  // rollouts use the run's library (built with c.methods)
  ro.world.sample_arrivals = c.rollout_arrivals;
  ro.world.world.sleep = c.sleep;
  ro.world.drop_region_prior = c.drop_region_prior;
  planning::RaePlanOptions po = c.plan;
  if (!po.plan_task) {
    // A whole order or kit does not end within a rollout's horizon (max_sim_s): every
    // candidate would be truncated, i.e. tie. Their choices are RAE's; all the others are planned.
    po.plan_task = [](const acting::Task& t) {
      return t.name != "fulfil_order" && t.name != "build_kit";
    };
  }
  auto sel = std::make_unique<planning::RaePlanSelector>(
      make_kitting_rollout(c.cell->model, c.cell->parts, *c.trial, *c.library, ro), po, c.seed);
  planning::RaePlanSelector* raw = sel.get();
  EngineSelector e;
  auto outcomes = std::make_shared<DecisionOutcomes>(c.trace);
  raw->set_on_decision([trace = c.trace, outcomes](const planning::DecisionRecord& r) {
    outcomes->planned(r.decision);
    if (trace) trace("plan_decision", to_json(r));
  });
  e.planning_time = [raw] { return raw->stats().planning_time_s; };
  e.rollouts = [raw] { return static_cast<long>(raw->stats().rollouts); };
  e.planned_decisions = [raw] { return static_cast<long>(raw->stats().decisions); };
  if (c.trace) {
    e.attach = [outcomes](acting::Engine& engine) {
      outcomes->set_engine(&engine);
      engine.add_listener(*outcomes);
    };
  }
  e.selector = std::move(sel);
  return e;
}

std::map<std::string, SelectorFactory>& registry() {
  // Built in here, not by a static registrar: this file is always linked (make_selector).
  static std::map<std::string, SelectorFactory> r = {
      {"rae",
       [](const SelectorContext& c) {
         EngineSelector e;
         e.selector = std::make_unique<planning::ArbitrarySelector>(c.seed);
         return e;
       }},
      {"rae-plan", make_rae_plan}};
  return r;
}
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void register_engine(const std::string& name, SelectorFactory factory) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = std::move(factory);
}

bool engine_known(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  return registry().count(name) > 0;
}

std::vector<std::string> engine_names() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> out;
  for (const auto& [n, f] : registry()) out.push_back(n);
  return out;
}

EngineSelector make_selector(const std::string& name, const SelectorContext& ctx) {
  SelectorFactory f;
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    auto it = registry().find(name);
    if (it == registry().end()) {
      std::string known;
      for (const auto& [n, g] : registry()) known += (known.empty() ? "" : ", ") + n;
      throw InputError("engine", 0, fmt::format("unknown engine '{}' (known: {})", name, known));
    }
    f = it->second;
  }
  return f(ctx);
}

}  // namespace raekit::domain
