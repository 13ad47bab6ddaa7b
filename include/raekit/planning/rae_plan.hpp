#pragma once
/// RAE-Plan (Patra, Ghallab, Nau, Traverso, ICAPS 2019, "Acting and Planning Using Operational
/// Models"): at a choice point with several candidate method instances, estimate each candidate
/// by Monte-Carlo rollouts on a clone of the state and take the one with the best utility.
///
/// Generic: the rollout itself is a user-supplied function (planning/engine_rollout.hpp builds one
/// from a nested acting::Engine over a simulated platform; the kitting domain builds one over a
/// belief world). See docs/rae_plan.md.
///
/// Determinism: rollout j of candidate c at decision d draws its random stream from
/// rollout_seed(run seed, d, c, j) (splitmix64), never from thread scheduling, and results are
/// aggregated in (candidate, sample) order, so the choice and every record except wall times do
/// not depend on `threads`.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "raekit/acting/method.hpp"
#include "raekit/acting/selector.hpp"
#include "raekit/acting/state.hpp"
#include "raekit/common/params.hpp"
#include "raekit/planning/selector.hpp"

namespace raekit::planning {

class WorkerPool;  // the rollout workers (src/planning/worker_pool.hpp)

/// The nested choices of a rollout when they are not RAE's arbitrary ones: UPOM's tree policy
/// (planning/upom.hpp). One object per rollout, used on the worker that runs it only.
class NestedPolicy {
 public:
  virtual ~NestedPolicy() = default;
  /// The index into `candidates` (never empty) for a choice below the rollout's root choice;
  /// `cost` is what the rollout has spent so far.
  [[nodiscard]] virtual std::size_t choose(const acting::Task& task,
                                           const std::vector<acting::MethodInstance>& candidates,
                                           const acting::State& state,
                                           const acting::ChoiceContext& context, double cost) = 0;
  /// True once the rollout is to stop where it is (a depth cut): checked after every engine step.
  /// The method chosen at the cut is pushed but the rollout ends before it runs a step.
  [[nodiscard]] virtual bool cut() const = 0;
};

/// What one rollout is asked to simulate: refine `task` with `method` on `state` (a clone, owned
/// by the rollout: mutate it freely).
struct RolloutRequest {
  acting::Task task;                     ///< the task being refined at the choice point
  std::size_t candidate = 0;             ///< index of `method` among the choice's candidates
  std::size_t sample = 0;                ///< which of the candidate's samples (0..samples-1)
  acting::MethodInstance method;         ///< the candidate, a fresh copy (body at its start)
  std::unique_ptr<acting::State> state;  ///< State::clone() of the state at the choice point
  std::uint64_t seed = 0;                ///< the rollout's random stream (rollout_seed)
  std::uint64_t decision = 0;            ///< the engine-wide decision index
  std::size_t depth = 0;                 ///< refinement depth limit (RaePlanOptions::depth)
  double horizon_s = 0.0;                ///< simulated-time limit (0 = none)
  /// Advisory wall-clock deadline of the decision. A rollout that stops early because of it makes
  /// its result depend on machine speed; the library's own rollouts ignore it (docs/rae_plan.md).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// Which pool worker runs it (0..threads-1), for per-worker resources (e.g. one World each).
  /// A rollout's outcome must not depend on it.
  std::size_t worker = 0;
  /// The nested choices (empty: ArbitrarySelector(seed), RAE-Plan's). Set by UPOM.
  std::shared_ptr<NestedPolicy> nested;
};

/// What one rollout found.
struct RolloutOutcome {
  bool success = false;   ///< the candidate refined the task
  double cost = 0.0;      ///< cost spent (e.g. simulated seconds of commands), >= 0
  double sim_time = 0.0;  ///< simulated seconds the rollout covered
  bool truncated = false; ///< stopped at the depth/horizon before the method ended
  std::string reason;     ///< why it failed ("" on success), for traces and debugging
  /// The nested policy cut the rollout (RolloutRequest::nested): neither success nor failure,
  /// `cost` is what it spent up to the cut.
  bool cut = false;
  /// At a cut: the rollout's domain estimate of the cost still to go from where it stopped
  /// (EngineRolloutOptions::cost_to_go; 0 without one).
  double cost_to_go = 0.0;
};

/// A rollout: must be callable concurrently from several threads (one request per call).
using RolloutFn = std::function<RolloutOutcome(const RolloutRequest&)>;

/// How candidates are compared.
enum class Utility {
  /// Highest success rate first, then highest expected efficiency (lexicographic).
  success_then_efficiency,
  /// Highest expected efficiency E[1/cost] only (failed rollouts count 0), as in Patra et al.
  expected_efficiency,
};

/// "success_then_efficiency" / "expected_efficiency".
[[nodiscard]] const char* to_string(Utility u);
/// Inverse of to_string; throws std::invalid_argument for another name.
[[nodiscard]] Utility utility_from_string(const std::string& name);

/// RAE-Plan's options.
struct RaePlanOptions {
  /// Rollouts per evaluated candidate (k). 2: a kitting rollout costs seconds of wall time
  /// (docs/rae_plan.md, "Costs").
  std::size_t samples = 2;
  /// Candidates evaluated per decision (b): the first b in candidate (registration) order;
  /// 0 = all. Candidates beyond b are never chosen when b < candidates.
  std::size_t breadth = 0;
  /// Refinement depth limit passed to rollouts (a nested engine's max_depth).
  std::size_t depth = 16;
  /// Simulated-time horizon passed to rollouts (0 = none): a rollout stops there, unfinished.
  double horizon_s = 0.0;
  /// Worker threads running the rollouts (1 = on the calling thread).
  std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
  /// Wall-clock budget per decision in seconds (0 = none). By default only REPORTED: all
  /// rollouts still run, so the choice stays deterministic; see `strict_budget`.
  double decision_budget_s = 0.0;
  /// When true, a decision whose budget is exhausted stops starting rollouts and takes the
  /// fallback choice (ArbitrarySelector(seed) at that decision). The fallback itself is
  /// deterministic but WHETHER it happens depends on machine speed and load.
  bool strict_budget = false;
  /// Deterministic cap on rollouts per decision (0 = breadth x samples). When breadth x samples
  /// exceeds it, each evaluated candidate gets max(1, cap / evaluated) samples (a "cap hit").
  /// 8: a choice among many parts gets one rollout per part instead of `samples`.
  std::size_t max_rollouts = 8;
  /// Candidate comparison.
  Utility utility = Utility::success_then_efficiency;
  /// Costs below this count as this in 1/cost (a free success would be infinitely efficient).
  double min_cost = 1e-6;
  /// Keep a DecisionRecord per planned decision (records()).
  bool keep_records = true;
  /// Which tasks are planned (empty: all). A choice for another task is RAE's own
  /// (ArbitrarySelector(seed) at that decision) and counted in PlanningStats::unplanned, e.g.
  /// for tasks whose rollouts would not end within any affordable horizon.
  std::function<bool(const acting::Task&)> plan_task;

  /// Throws std::invalid_argument when samples or threads is 0, or a number is negative/not
  /// finite, or min_cost is not positive.
  void validate() const;
  /// Declare the tunable options in `ps`, bound to this object's fields (which must outlive it):
  /// samples, breadth, depth, horizon, threads, budget, strict_budget, max_rollouts, utility.
  void declare_params(ParamSet& ps);
};

/// The estimate of one candidate at a decision.
struct CandidateEstimate {
  std::size_t index = 0;       ///< into the decision's candidates
  std::string method;          ///< MethodInstance::to_string()
  bool evaluated = false;      ///< within the breadth and rollouts were run
  std::size_t rollouts = 0;    ///< rollouts run for it
  std::size_t successes = 0;
  std::size_t truncated = 0;   ///< rollouts stopped at the depth/horizon
  double success_rate = 0.0;   ///< successes / rollouts
  double mean_cost = 0.0;      ///< mean cost of the successful rollouts (0 when none)
  double efficiency = 0.0;     ///< mean over rollouts of 1/cost (failure: 0)
  double mean_sim_time = 0.0;  ///< mean simulated seconds per rollout
  std::string failure;         ///< reason of its first failed rollout ("" = none failed)
};

/// One planned decision (a choice point with more than one candidate).
struct DecisionRecord {
  std::uint64_t decision = 0;  ///< ChoiceContext::decision
  acting::StackId stack = 0;
  std::size_t depth = 0;
  bool retry = false;
  std::string task;                         ///< Task::to_string()
  std::vector<CandidateEstimate> estimates; ///< one per candidate, in candidate order
  std::size_t chosen = 0;
  std::size_t rollouts = 0;     ///< rollouts run for this decision
  double wall_s = 0.0;          ///< planning wall time of this decision
  bool cap_hit = false;         ///< max_rollouts reduced the samples
  bool budget_hit = false;      ///< the wall budget was exhausted (before all rollouts ended)
  bool fell_back = false;       ///< strict budget: the fallback choice was taken
};

/// Totals over a run (for the result JSON).
struct PlanningStats {
  std::uint64_t decisions = 0;          ///< planned decisions (more than one candidate)
  std::uint64_t trivial_decisions = 0;  ///< choices with a single candidate (no rollout)
  std::uint64_t unplanned = 0;          ///< choices left to RAE's selector (plan_task)
  std::uint64_t rollouts = 0;
  double planning_time_s = 0.0;         ///< wall seconds spent in planned decisions
  std::uint64_t cap_hits = 0;
  std::uint64_t budget_hits = 0;
  std::uint64_t fallbacks = 0;
};

/// The seed of rollout `sample` of candidate `candidate` at decision `decision` of a run seeded
/// `run_seed`: derive_seed (common/random.hpp), independent of threads and of evaluation order.
[[nodiscard]] std::uint64_t rollout_seed(std::uint64_t run_seed, std::uint64_t decision,
                                         std::size_t candidate, std::size_t sample);

/// The better of two estimates under `utility`: true when `a` is strictly better than `b`
/// (unevaluated candidates are worse than evaluated ones; equal is not better).
[[nodiscard]] bool better(const CandidateEstimate& a, const CandidateEstimate& b, Utility utility);

/// What RAE-Plan and UPOM share as method selectors: the rollout function, the options, the run
/// seed, RAE's choice as the fallback, the pool of rollout workers (made at construction, once the
/// options are valid), and the decision's shortcut. choose() takes a single candidate at once (a
/// trivial decision) and leaves a task the options do not plan to RAE's choice; every other
/// decision is plan()'s, which ends by conclude(). choose() runs on the engine's thread.
/// Defined in src/planning/rollout_batch.hpp, instantiated for the two selectors only.
template <class Options, class Record>
class PlanningSelector : public acting::MethodSelector {
 public:
  PlanningSelector(const PlanningSelector&) = delete;
  PlanningSelector& operator=(const PlanningSelector&) = delete;

  [[nodiscard]] std::size_t choose(const acting::Task& task,
                                   const std::vector<acting::MethodInstance>& candidates,
                                   const acting::State& state,
                                   const acting::ChoiceContext& context) final;

  /// Called after each planned decision (on the engine's thread).
  void set_on_decision(std::function<void(const Record&)> callback) {
    on_decision_ = std::move(callback);
  }
  /// The planned decisions so far (when keep_records).
  [[nodiscard]] const std::vector<Record>& records() const { return records_; }
  [[nodiscard]] const PlanningStats& stats() const { return stats_; }
  [[nodiscard]] const Options& options() const { return options_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

 protected:
  /// Throws std::invalid_argument when `options` is invalid or `rollout` is empty (`who` names
  /// the selector in the message).
  PlanningSelector(RolloutFn rollout, Options options, std::uint64_t seed, const char* who);
  ~PlanningSelector() override;

  /// A decision between at least two candidates of a task the options plan.
  [[nodiscard]] virtual std::size_t plan(const acting::Task& task,
                                         const std::vector<acting::MethodInstance>& candidates,
                                         const acting::State& state,
                                         const acting::ChoiceContext& context) = 0;
  /// The end of a planned decision: counted in the stats, reported, kept when keep_records.
  /// Returns the record's choice.
  std::size_t conclude(Record rec);

  RolloutFn rollout_;
  Options options_;
  std::uint64_t seed_;
  ArbitrarySelector fallback_;
  std::unique_ptr<WorkerPool> pool_;
  PlanningStats stats_;

 private:
  std::function<void(const Record&)> on_decision_;
  std::vector<Record> records_;
};

extern template class PlanningSelector<RaePlanOptions, DecisionRecord>;

/// RAE-Plan as a PlanningSelector: each evaluated candidate gets `samples` rollouts on the pool
/// of `threads` workers. An exception thrown by a rollout is rethrown by choose() (the first in
/// (candidate, sample) order) after the decision's other rollouts have finished.
class RaePlanSelector final : public PlanningSelector<RaePlanOptions, DecisionRecord> {
 public:
  /// Throws std::invalid_argument when `options` is invalid or `rollout` is empty.
  RaePlanSelector(RolloutFn rollout, RaePlanOptions options, std::uint64_t seed);
  ~RaePlanSelector() override;

 private:
  [[nodiscard]] std::size_t plan(const acting::Task& task,
                                 const std::vector<acting::MethodInstance>& candidates,
                                 const acting::State& state,
                                 const acting::ChoiceContext& context) override;
};

}  // namespace raekit::planning
