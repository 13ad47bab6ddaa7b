#pragma once
/// What RAE-Plan and UPOM do alike around a decision's rollouts (private to the planning
/// module): the shortcut choices, the deadline, the request, and running a batch on the pool.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "raekit/planning/rae_plan.hpp"
#include "worker_pool.hpp"

namespace raekit::planning {

using DecisionClock = std::chrono::steady_clock;

/// The choice made without rollouts, if any: the single candidate (a trivial decision), or RAE's
/// (`fallback` at the decision) for a task `plan_task` does not plan; counted in `stats`.
inline std::optional<std::size_t> shortcut_choice(
    const acting::Task& task, std::size_t candidates, const acting::ChoiceContext& context,
    const std::function<bool(const acting::Task&)>& plan_task, const ArbitrarySelector& fallback,
    PlanningStats& stats) {
  if (candidates <= 1) {
    ++stats.trivial_decisions;
    return 0;
  }
  if (plan_task && !plan_task(task)) {
    ++stats.unplanned;
    return fallback.pick(context.decision, candidates);
  }
  return std::nullopt;
}

/// The wall-clock deadline of a decision started at `t0` with `budget_s` seconds (0: none).
inline DecisionClock::time_point decision_deadline(DecisionClock::time_point t0, double budget_s) {
  if (budget_s <= 0.0) return DecisionClock::time_point::max();
  return t0 + std::chrono::duration_cast<DecisionClock::duration>(
                  std::chrono::duration<double>(budget_s));
}

/// The decision fields every record has (DecisionRecord, UpomDecisionRecord).
template <class Record>
void fill_decision(Record& rec, const acting::Task& task, const acting::ChoiceContext& context) {
  rec.decision = context.decision;
  rec.stack = context.stack;
  rec.depth = context.depth;
  rec.retry = context.retry;
  rec.task = task.to_string();
}

/// A request for a rollout of candidate `candidate` (`method`) on a clone of `state`. Made on
/// the engine's thread: State::clone and body copies need not be thread-safe.
inline RolloutRequest make_request(const acting::Task& task, const acting::MethodInstance& method,
                                   std::size_t candidate, std::size_t sample,
                                   const acting::State& state, std::uint64_t seed,
                                   std::uint64_t decision, std::size_t depth, double horizon_s,
                                   DecisionClock::time_point deadline) {
  RolloutRequest r;
  r.task = task;
  r.candidate = candidate;
  r.sample = sample;
  r.method = method;
  r.state = state.clone();
  r.seed = seed;
  r.decision = decision;
  r.depth = depth;
  r.horizon_s = horizon_s;
  r.deadline = deadline;
  return r;
}

/// Runs every request on the pool; outcome i is request i's, empty where `skip()` (checked as a
/// rollout would start) said not to run it. An exception thrown by a rollout is rethrown, the
/// first in request order, once all have finished.
inline std::vector<std::optional<RolloutOutcome>> run_requests(
    WorkerPool& pool, const RolloutFn& rollout, std::vector<RolloutRequest>& requests,
    const std::function<bool()>& skip = {}) {
  std::vector<std::optional<RolloutOutcome>> results(requests.size());
  std::vector<std::exception_ptr> errors(requests.size());
  pool.run(requests.size(), [&](std::size_t i, std::size_t worker) {
    if (skip && skip()) return;
    try {
      requests[i].worker = worker;
      results[i] = rollout(requests[i]);
    } catch (...) {
      errors[i] = std::current_exception();
    }
    requests[i].state.reset();  // free the clone on the worker
  });
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}

/// The end of a planned decision: counted in `stats`, reported to `on_decision`, kept in
/// `records` when `keep`. Returns its choice.
template <class Record>
std::size_t conclude_decision(Record rec, PlanningStats& stats,
                              const std::function<void(const Record&)>& on_decision, bool keep,
                              std::vector<Record>& records) {
  ++stats.decisions;
  stats.rollouts += rec.rollouts;
  stats.planning_time_s += rec.wall_s;
  if (rec.budget_hit) ++stats.budget_hits;
  if (rec.fell_back) ++stats.fallbacks;
  if (on_decision) on_decision(rec);
  const std::size_t chosen = rec.chosen;
  if (keep) records.push_back(std::move(rec));
  return chosen;
}

template <class Options, class Record>
PlanningSelector<Options, Record>::PlanningSelector(RolloutFn rollout, Options options,
                                                    std::uint64_t seed, const char* who)
    : rollout_(std::move(rollout)), options_(std::move(options)), seed_(seed), fallback_(seed) {
  options_.validate();
  if (!rollout_) throw std::invalid_argument(std::string(who) + ": empty rollout function");
  pool_ = std::make_unique<WorkerPool>(options_.threads);
}

template <class Options, class Record>
PlanningSelector<Options, Record>::~PlanningSelector() = default;

template <class Options, class Record>
std::size_t PlanningSelector<Options, Record>::choose(
    const acting::Task& task, const std::vector<acting::MethodInstance>& candidates,
    const acting::State& state, const acting::ChoiceContext& context) {
  if (const auto c = shortcut_choice(task, candidates.size(), context, options_.plan_task,
                                     fallback_, stats_))
    return *c;
  return plan(task, candidates, state, context);
}

template <class Options, class Record>
std::size_t PlanningSelector<Options, Record>::conclude(Record rec) {
  return conclude_decision(std::move(rec), stats_, on_decision_, options_.keep_records, records_);
}

}  // namespace raekit::planning
