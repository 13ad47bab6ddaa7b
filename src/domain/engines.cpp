#include "raekit/domain/engines.hpp"

#include <map>
#include <mutex>
#include <optional>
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

/// What became of each planned decision: traces "plan_outcome" {decision, stack, task, method,
/// success, cost, reason} when the chosen method instance ends (Listener::on_method_end: popped
/// on success, retried on failure, or still open when its stack ended). Cost = the stack's cost
/// while the method was on it.
class DecisionOutcomes final : public acting::Listener {
 public:
  explicit DecisionOutcomes(TraceFn trace) : trace_(std::move(trace)) {}
  /// A decision was planned (RaePlanSelector's callback, before the engine's on_decision).
  void planned(std::uint64_t decision) { planned_.insert(decision); }

  void on_decision(acting::StackId stack, const acting::Task&,
                   const std::vector<acting::MethodInstance>&, std::size_t,
                   const acting::ChoiceContext& c) override {
    // The choice is the method at depth c.depth of the stack until on_method_end says it ended.
    if (planned_.erase(c.decision)) open_[{stack, c.depth}] = c.decision;
  }
  void on_method_end(acting::StackId stack, const acting::Task& task,
                     const acting::MethodInstance& method, std::size_t depth, bool success,
                     const std::string& reason, double cost) override {
    const auto it = open_.find({stack, depth});
    if (it == open_.end()) return;
    if (trace_)
      trace_("plan_outcome", {{"decision", it->second},
                              {"stack", stack},
                              {"task", task.to_string()},
                              {"method", method.to_string()},
                              {"success", success},
                              {"cost", cost},
                              {"reason", success ? std::string() : reason}});
    open_.erase(it);
  }

 private:
  TraceFn trace_;
  std::set<std::uint64_t> planned_;
  std::map<std::pair<acting::StackId, std::size_t>, std::uint64_t> open_;  ///< -> decision
};

nlohmann::json to_json(const planning::UpomDecisionRecord& r) {
  nlohmann::json cands = nlohmann::json::array();
  for (const auto& e : r.estimates) {
    // rae-plan's fields (rollouts = visits) and UCT's: visits and the mean utility (value).
    cands.push_back({{"method", e.method},
                     {"evaluated", e.visits > 0},
                     {"rollouts", e.visits},
                     {"visits", e.visits},
                     {"value", e.value},
                     {"success", e.success_rate},
                     {"cost", e.mean_cost},
                     {"efficiency", e.efficiency},
                     {"cuts", e.cuts},
                     {"truncated", e.truncated},
                     {"sim_time", e.mean_sim_time},
                     {"failure", e.failure}});
  }
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : r.nodes) {
    nlohmann::json arms = nlohmann::json::array();
    for (const auto& a : n.arms)
      arms.push_back({{"method", a.method}, {"visits", a.visits}, {"value", a.value}});
    nodes.push_back({{"task", n.task}, {"at", n.at}, {"visits", n.visits}, {"arms", arms}});
  }
  return {{"engine", "upom"},
          {"decision", r.decision},
          {"stack", r.stack},
          {"depth", r.depth},
          {"retry", r.retry},
          {"task", r.task},
          {"candidates", std::move(cands)},
          {"nodes", std::move(nodes)},
          {"nodes_total", r.nodes_total},
          {"chosen", r.chosen},
          {"method", r.estimates.at(r.chosen).method},
          {"rollouts", r.rollouts},
          {"batches", r.batches},
          {"wall_s", r.wall_s},
          {"budget_hit", r.budget_hit},
          {"fell_back", r.fell_back}};
}

/// A whole order or kit does not end within a rollout's horizon (max_sim_s): every candidate
/// would be truncated, i.e. tie. Their choices are RAE's; all the others are planned.
bool planned_kitting_task(const acting::Task& t) {
  return t.name != "fulfil_order" && t.name != "build_kit";
}

/// The kitting rollouts of a planning engine, from the belief (never the run's World).
/// `physics`: the rollouts' (nullopt: the context's rollout_fidelity.physics).
planning::RolloutFn kitting_rollout_of(const SelectorContext& c, const std::string& engine,
                                       std::optional<RolloutPhysics> physics = std::nullopt) {
  if (!c.trial || !c.library)
    throw InputError("engine", 0, engine + " needs the trial and the method library");
  KittingRolloutOptions ro;  // rollouts use the run's library (built with c.methods)
  ro.scene = c.scene;
  ro.world.sample_arrivals = c.rollout_arrivals;
  ro.world.world.sleep = c.sleep;
  ro.world.drop_region_prior = c.drop_region_prior;
  ro.physics = physics.value_or(c.rollout_fidelity.physics);
  return make_kitting_rollout(*c.trial, *c.library, ro);
}

/// The EngineSelector of a planning selector `sel` (RaePlanSelector or UpomSelector): its
/// counters, its decisions traced as "plan_decision" and their outcomes as "plan_outcome".
template <class Selector>
EngineSelector planning_engine(std::unique_ptr<Selector> sel, const SelectorContext& c) {
  Selector* raw = sel.get();
  EngineSelector e;
  auto outcomes = std::make_shared<DecisionOutcomes>(c.trace);
  raw->set_on_decision([trace = c.trace, outcomes](const auto& r) {
    outcomes->planned(r.decision);
    if (trace) trace("plan_decision", to_json(r));
  });
  e.planning_time = [raw] { return raw->stats().planning_time_s; };
  e.rollouts = [raw] { return static_cast<long>(raw->stats().rollouts); };
  e.planned_decisions = [raw] { return static_cast<long>(raw->stats().decisions); };
  if (c.trace) {
    e.attach = [outcomes](acting::Engine& engine) {
      engine.add_listener(*outcomes);
    };
  }
  e.selector = std::move(sel);
  return e;
}

/// A planning selector and its shadow (RolloutFidelity::shadow): the same selector over rollouts
/// of another physics. Both choose at every choice, on the same state and context (so with the
/// same rollout seeds); the engine gets the primary's choice. Each decision the primary planned
/// is traced as "plan_shadow" with both choices and wall times and the shadow's record.
template <class Selector>
class ShadowSelector final : public acting::MethodSelector {
 public:
  ShadowSelector(std::unique_ptr<Selector> primary, std::unique_ptr<Selector> shadow,
                 TraceFn trace)
      : primary_(std::move(primary)), shadow_(std::move(shadow)), trace_(std::move(trace)) {}
  std::size_t choose(const acting::Task& task, const std::vector<acting::MethodInstance>& cands,
                     const acting::State& state, const acting::ChoiceContext& context) override {
    const std::size_t planned = primary_->records().size();
    const std::size_t chosen = primary_->choose(task, cands, state, context);
    const std::size_t other = shadow_->choose(task, cands, state, context);
    if (trace_ && primary_->records().size() > planned && !shadow_->records().empty()) {
      const auto& p = primary_->records().back();
      const auto& s = shadow_->records().back();
      trace_("plan_shadow", {{"decision", p.decision},
                             {"task", p.task},
                             {"chosen", chosen},
                             {"shadow_chosen", other},
                             {"agree", chosen == other},
                             {"wall_s", p.wall_s},
                             {"shadow_wall_s", s.wall_s},
                             {"rollouts", p.rollouts},
                             {"shadow_rollouts", s.rollouts},
                             {"shadow", to_json(s)}});
    }
    return chosen;
  }

 private:
  std::unique_ptr<Selector> primary_, shadow_;
  TraceFn trace_;
};

/// planning_engine over `make(rollouts)`, with its shadow when the context asks for one.
template <class Selector, class Make>
EngineSelector planning_engine_of(const SelectorContext& c, const std::string& name, Make make) {
  EngineSelector e = planning_engine(make(kitting_rollout_of(c, name)), c);
  if (const auto shadow = c.rollout_fidelity.shadow) {
    auto primary = std::unique_ptr<Selector>(static_cast<Selector*>(e.selector.release()));
    e.selector = std::make_unique<ShadowSelector<Selector>>(
        std::move(primary), make(kitting_rollout_of(c, name, *shadow)), c.trace);
  }
  return e;
}

EngineSelector make_rae_plan(const SelectorContext& c) {
  planning::RaePlanOptions po = c.plan;
  if (!po.plan_task) po.plan_task = planned_kitting_task;
  return planning_engine_of<planning::RaePlanSelector>(c, "rae-plan", [&](planning::RolloutFn r) {
    return std::make_unique<planning::RaePlanSelector>(std::move(r), po, c.seed);
  });
}

EngineSelector make_upom(const SelectorContext& c) {
  planning::UpomOptions uo = c.upom;
  if (!uo.plan_task) uo.plan_task = planned_kitting_task;
  return planning_engine_of<planning::UpomSelector>(c, "upom", [&](planning::RolloutFn r) {
    return std::make_unique<planning::UpomSelector>(std::move(r), uo, c.seed);
  });
}

struct Entry {
  SelectorFactory factory;
  EngineInfo info;
};

/// rae-plan's parameters: the look-ahead's own (RaePlanOptions) and the rollouts' priors and
/// fidelity.
void declare_rollout_priors(ParamSet& ps, const EngineParamTargets& t) {
  ps.declare("belt_prior", "rollouts sample future belt arrivals from the belief's belt prior",
             *t.rollout_arrivals);
  ps.declare("drop_prior", "probability that a spot where a grip was lost is a drop region",
             *t.drop_region_prior);
  RolloutFidelity* f = t.rollout_fidelity;
  ps.declare({"rollout_physics",
              "rollouts' physics: full (every period integrated) or kinematic (arm transits "
              "followed kinematically while nothing else can move)",
              [f] { return std::string(to_string(f->physics)); },
              [f](const std::string& v) { f->physics = rollout_physics_from_string(v); }});
  ps.declare({"shadow_physics",
              "none, or a second look-ahead's rollout physics: it evaluates every planned "
              "decision too and the trace says where it chose otherwise (plan_shadow)",
              [f] { return std::string(f->shadow ? to_string(*f->shadow) : "none"); },
              [f](const std::string& v) {
                if (v == "none") f->shadow.reset();
                else f->shadow = rollout_physics_from_string(v);
              }});
}
void declare_rae_plan(ParamSet& ps, const EngineParamTargets& t) {
  t.plan->declare_params(ps);
  declare_rollout_priors(ps, t);
}
/// upom's parameters: UpomOptions' and the same rollout priors.
void declare_upom(ParamSet& ps, const EngineParamTargets& t) {
  t.upom->declare_params(ps);
  declare_rollout_priors(ps, t);
}

std::map<std::string, Entry>& registry() {
  // Built in here, not by a static registrar: this file is always linked (make_selector).
  static std::map<std::string, Entry> r = {
      {"rae",
       {[](const SelectorContext& c) {
          EngineSelector e;
          e.selector = std::make_unique<planning::ArbitrarySelector>(c.seed);
          return e;
        },
        {"RAE: at each choice an applicable method drawn from (seed, decision); a Retry "
         "draws among the untried ones",
         {}}}},
      {"rae-plan",
       {make_rae_plan,
        {"RAE-Plan: at each choice, candidate methods simulated in rollouts from the belief; "
         "the best by success, then efficiency, is executed",
         declare_rae_plan}}},
      {"upom",
       {make_upom,
        {"UPOM: at each choice, UCT over the refinement tree in rollouts from the belief: "
         "methods chosen by UCB1 at the root and at every nested choice; the best mean is "
         "executed (docs/upom.md)",
         declare_upom}}}};
  return r;
}
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

/// The entry of `name`; InputError naming the known engines when unknown. Caller holds the lock.
const Entry& entry(const std::string& name) {
  auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& [n, g] : registry()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("engine", 0, fmt::format("unknown engine '{}' (known: {})", name, known));
  }
  return it->second;
}

}  // namespace

void register_engine(const std::string& name, SelectorFactory factory, EngineInfo info) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = {std::move(factory), std::move(info)};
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

EngineInfo engine_info(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  return entry(name).info;
}

ParamSet engine_params(const std::string& name, const EngineParamTargets& targets) {
  const EngineInfo info = engine_info(name);
  ParamSet ps;
  if (info.params) {
    if (!targets.plan || !targets.rollout_arrivals || !targets.drop_region_prior || !targets.upom ||
        !targets.rollout_fidelity)
      throw std::invalid_argument("engine_params: every target must be set");
    info.params(ps, targets);
  }
  return ps;
}

EngineSelector make_selector(const std::string& name, const SelectorContext& ctx) {
  SelectorFactory f;
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    f = entry(name).factory;
  }
  return f(ctx);
}

}  // namespace raekit::domain
