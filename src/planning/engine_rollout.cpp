#include "raekit/planning/engine_rollout.hpp"

#include <functional>
#include <stdexcept>

#include "raekit/acting/engine.hpp"

namespace raekit::planning {

void EngineRolloutOptions::validate() const {
  if (max_steps == 0) throw std::invalid_argument("EngineRolloutOptions: max_steps must be >= 1");
}

namespace {

/// The first root choice goes to the candidate; a root Retry marks the candidate failed; every
/// other choice is the nested policy's when the request has one (UPOM), else the fallback's
/// (ArbitrarySelector seeded with the rollout's seed).
class ForcedFirstSelector final : public acting::MethodSelector {
 public:
  ForcedFirstSelector(const acting::MethodInstance& candidate, std::uint64_t seed,
                      bool retry_candidate, NestedPolicy* nested)
      : candidate_(candidate), fallback_(seed), retry_candidate_(retry_candidate),
        nested_(nested) {}
  /// What the rollout has spent so far, for the nested policy (set once the engine exists).
  void set_cost(std::function<double()> cost) { cost_ = std::move(cost); }

  std::size_t choose(const acting::Task& task,
                     const std::vector<acting::MethodInstance>& candidates,
                     const acting::State& state, const acting::ChoiceContext& context) override {
    if (context.depth == 0 && !context.retry && !forced_) {
      forced_ = true;
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (candidates[i].same_as(candidate_)) return i;
      }
      not_applicable_ = true;  // the clone does not ground the candidate: a failure
      return 0;
    }
    if (context.depth == 0 && context.retry && !retry_candidate_) {
      candidate_failed_ = true;
      return 0;
    }
    if (nested_) return nested_->choose(task, candidates, state, context, cost_ ? cost_() : 0.0);
    return fallback_.choose(task, candidates, state, context);
  }

  [[nodiscard]] bool stop() const { return not_applicable_ || candidate_failed_; }
  [[nodiscard]] bool not_applicable() const { return not_applicable_; }
  [[nodiscard]] const std::string& failure() const { return failure_; }
  /// Records why the candidate failed (the engine's on_retry, before the root Retry's choice).
  void set_failure(std::string reason) {
    if (failure_.empty()) failure_ = std::move(reason);
  }

 private:
  const acting::MethodInstance& candidate_;
  ArbitrarySelector fallback_;
  bool retry_candidate_;
  NestedPolicy* nested_;
  std::function<double()> cost_;
  bool forced_ = false;
  bool not_applicable_ = false;
  bool candidate_failed_ = false;
  std::string failure_;
};

/// Keeps the reason of the first failed method instance of a rollout.
class FailureListener final : public acting::Listener {
 public:
  explicit FailureListener(ForcedFirstSelector& s) : s_(s) {}
  void on_retry(acting::StackId, const acting::Task& task, const acting::MethodInstance& m,
                const std::string& reason) override {
    s_.set_failure(m.to_string() + " for " + task.to_string() + ": " + reason);
  }

 private:
  ForcedFirstSelector& s_;
};

}  // namespace

RolloutFn make_engine_rollout(const acting::MethodLibrary& library, PlatformFactory factory,
                              EngineRolloutOptions options) {
  options.validate();
  if (!factory) throw std::invalid_argument("make_engine_rollout: empty platform factory");
  return [&library, factory = std::move(factory), options](const RolloutRequest& request) {
    acting::State& state = *request.state;
    SimulatedPlatform sim = factory(state, request);
    if (!sim.platform) throw std::runtime_error("make_engine_rollout: factory gave no platform");
    NestedPolicy* nested = request.nested.get();
    ForcedFirstSelector selector(request.method, request.seed, options.retry_candidate, nested);
    acting::EngineOptions eo;
    eo.max_depth = request.depth;
    acting::Engine engine(library, *sim.platform, selector, state, eo);
    FailureListener failures(selector);
    engine.add_listener(failures);
    const acting::StackId id = engine.post_task(request.task);
    auto stack_cost = [&engine, id] {
      for (const auto& s : engine.agenda())
        if (s.id == id) return s.cost;
      return 0.0;
    };
    if (nested) selector.set_cost(stack_cost);

    RolloutOutcome out;
    std::string broken;  // why the platform cannot go on (sim.broken)
    std::size_t steps = 0;
    auto now = [&] { return sim.sim_time ? sim.sim_time() : static_cast<double>(steps); };
    while (!engine.idle()) {
      if (steps >= options.max_steps ||
          (request.horizon_s > 0.0 && now() >= request.horizon_s)) {
        out.truncated = true;
        break;
      }
      engine.step();
      ++steps;
      if (sim.advance) sim.advance();
      if (sim.broken) broken = sim.broken();
      if (selector.stop() || !broken.empty() || (nested && nested->cut())) break;
    }
    out.sim_time = now();
    if (!broken.empty()) {
      out.success = false;
      out.reason = broken;
      out.cost = stack_cost();
      engine.abort(id, "rollout ended");
    } else if (nested && nested->cut() && !selector.stop() && !engine.outcome(id)) {
      // The depth cut: neither success nor failure; the policy values it (cost + cost to go).
      out.cut = true;
      out.reason = "cut at the depth limit";
      out.cost = stack_cost();
      if (options.cost_to_go) out.cost_to_go = options.cost_to_go(request.task, state);
      engine.abort(id, "rollout ended");
    } else if (const auto o = engine.outcome(id); o && !selector.stop()) {
      out.success = o->success;
      out.cost = o->cost;
      if (!o->success) out.reason = o->reason;
    } else {
      out.reason = selector.stop() ? (selector.not_applicable() ? "candidate not applicable"
                                                                : selector.failure())
                   : out.truncated ? "truncated at the horizon"
                                   : "unfinished";
      out.cost = o ? o->cost : stack_cost();
      out.success = false;
      engine.abort(id, "rollout ended");
    }
    return out;
  };
}

}  // namespace raekit::planning
