#include "raekit/planning/rae_plan.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>

#include "raekit/common/random.hpp"
#include "rollout_batch.hpp"

namespace raekit::planning {

const char* to_string(Utility u) {
  switch (u) {
    case Utility::success_then_efficiency:
      return "success_then_efficiency";
    case Utility::expected_efficiency:
      return "expected_efficiency";
  }
  return "?";
}

Utility utility_from_string(const std::string& name) {
  if (name == "success_then_efficiency") return Utility::success_then_efficiency;
  if (name == "expected_efficiency") return Utility::expected_efficiency;
  throw std::invalid_argument("RaePlanOptions: unknown utility '" + name +
                              "' (success_then_efficiency, expected_efficiency)");
}

void RaePlanOptions::declare_params(ParamSet& ps) {
  ps.declare("samples", "rollouts per candidate method (k)", samples);
  ps.declare("breadth", "candidates evaluated per decision, in registration order (0: all)",
             breadth);
  ps.declare("depth", "refinement depth limit of a rollout", depth);
  ps.declare("horizon", "simulated seconds a rollout may run (0: none)", horizon_s);
  ps.declare("threads", "rollout worker threads", threads);
  ps.declare("budget", "wall seconds per decision, reported (0: none; see strict_budget)",
             decision_budget_s);
  ps.declare("strict_budget", "past the budget, take RAE's choice (results then depend on load)",
             strict_budget);
  ps.declare("max_rollouts", "deterministic cap on rollouts per decision (0: none)", max_rollouts);
  ps.declare({"utility", "candidate comparison: success_then_efficiency or expected_efficiency",
              [this] { return std::string(to_string(utility)); },
              [this](const std::string& v) { utility = utility_from_string(v); }});
}

void RaePlanOptions::validate() const {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("RaePlanOptions: " + what);
  };
  if (samples == 0) bad("samples must be at least 1");
  if (threads == 0) bad("threads must be at least 1");
  if (depth == 0) bad("depth must be at least 1");
  if (!std::isfinite(horizon_s) || horizon_s < 0.0) bad("horizon_s must be finite and >= 0");
  if (!std::isfinite(decision_budget_s) || decision_budget_s < 0.0) {
    bad("decision_budget_s must be finite and >= 0");
  }
  if (!std::isfinite(min_cost) || min_cost <= 0.0) bad("min_cost must be finite and > 0");
  if (utility != Utility::success_then_efficiency && utility != Utility::expected_efficiency) {
    bad("unknown utility");
  }
}

std::uint64_t rollout_seed(std::uint64_t run_seed, std::uint64_t decision, std::size_t candidate,
                           std::size_t sample) {
  // One splitmix64 round per coordinate, so that nearby tuples give unrelated streams.
  return derive_seed(run_seed, 0x5241452d506c616eULL /* "RAE-Plan" */, decision, candidate, sample);
}

bool better(const CandidateEstimate& a, const CandidateEstimate& b, Utility utility) {
  if (a.evaluated != b.evaluated) return a.evaluated;
  if (utility == Utility::success_then_efficiency && a.success_rate != b.success_rate) {
    return a.success_rate > b.success_rate;
  }
  return a.efficiency > b.efficiency;
}

template class PlanningSelector<RaePlanOptions, DecisionRecord>;

RaePlanSelector::RaePlanSelector(RolloutFn rollout, RaePlanOptions options, std::uint64_t seed)
    : PlanningSelector(std::move(rollout), std::move(options), seed, "RaePlanSelector") {}

RaePlanSelector::~RaePlanSelector() = default;

std::size_t RaePlanSelector::plan(const acting::Task& task,
                                  const std::vector<acting::MethodInstance>& candidates,
                                  const acting::State& state,
                                  const acting::ChoiceContext& context) {
  using Clock = DecisionClock;
  const auto t0 = Clock::now();
  DecisionRecord rec;
  fill_decision(rec, task, context);

  const std::size_t n = candidates.size();
  std::size_t evaluated = options_.breadth == 0 ? n : std::min(n, options_.breadth);
  std::size_t samples = options_.samples;
  if (options_.max_rollouts > 0 && evaluated * samples > options_.max_rollouts) {
    rec.cap_hit = true;
    evaluated = std::min(evaluated, options_.max_rollouts);
    samples = std::max<std::size_t>(1, options_.max_rollouts / evaluated);
  }
  const auto deadline = decision_deadline(t0, options_.decision_budget_s);

  // Requests are prepared on this thread (State::clone and body copies need not be thread-safe).
  const std::size_t jobs = evaluated * samples;
  std::vector<RolloutRequest> requests;
  requests.reserve(jobs);
  for (std::size_t c = 0; c < evaluated; ++c) {
    for (std::size_t s = 0; s < samples; ++s) {
      requests.push_back(make_request(task, candidates[c], c, s, state,
                                      rollout_seed(seed_, context.decision, c, s),
                                      context.decision, options_.depth, options_.horizon_s,
                                      deadline));
    }
  }
  std::atomic<bool> skipped{false};
  const bool strict = options_.strict_budget && options_.decision_budget_s > 0.0;
  const auto results = run_requests(*pool_, rollout_, requests, [&] {
    if (!strict || Clock::now() < deadline) return false;
    skipped.store(true);
    return true;
  });

  // Aggregate in (candidate, sample) order: the sums, hence the choice, are thread-independent.
  rec.estimates.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    CandidateEstimate& e = rec.estimates[c];
    e.index = c;
    e.method = candidates[c].to_string();
    if (c >= evaluated) continue;
    double cost_sum = 0.0;
    double eff_sum = 0.0;
    double sim_sum = 0.0;
    for (std::size_t s = 0; s < samples; ++s) {
      const auto& out = results[c * samples + s];
      if (!out) continue;
      ++e.rollouts;
      sim_sum += out->sim_time;
      if (out->truncated) ++e.truncated;
      if (!out->success && e.failure.empty())
        e.failure = out->reason.empty() ? "failed" : out->reason;
      if (out->success) {
        ++e.successes;
        cost_sum += out->cost;
        eff_sum += 1.0 / std::max(out->cost, options_.min_cost);
      }
    }
    e.evaluated = e.rollouts > 0;
    if (e.evaluated) {
      e.success_rate = static_cast<double>(e.successes) / static_cast<double>(e.rollouts);
      e.efficiency = eff_sum / static_cast<double>(e.rollouts);
      e.mean_sim_time = sim_sum / static_cast<double>(e.rollouts);
    }
    if (e.successes > 0) e.mean_cost = cost_sum / static_cast<double>(e.successes);
    rec.rollouts += e.rollouts;
  }

  const auto t1 = Clock::now();
  rec.wall_s = std::chrono::duration<double>(t1 - t0).count();
  rec.budget_hit = options_.decision_budget_s > 0.0 && (skipped.load() || t1 >= deadline);
  if (skipped.load()) {
    rec.fell_back = true;
    rec.chosen = fallback_.pick(context.decision, n);
  } else {
    std::size_t best = 0;  // strict improvement only: ties go to the lowest index
    for (std::size_t c = 1; c < n; ++c) {
      if (better(rec.estimates[c], rec.estimates[best], options_.utility)) best = c;
    }
    rec.chosen = best;
  }

  if (rec.cap_hit) ++stats_.cap_hits;
  return conclude(std::move(rec));
}

}  // namespace raekit::planning
