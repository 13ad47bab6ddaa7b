#pragma once
/// UPOM (Patra, Mason, Ghallab, Nau, Traverso, ICAPS 2020 / AIJ 2021, "Deliberative acting,
/// planning and learning with hierarchical operational models"): at a choice point, UCT over the
/// refinement space. Each rollout descends the refinement tree and chooses methods by UCB1 over
/// the rollouts so far, at the root and at every nested choice, so later rollouts concentrate on
/// the promising branches; a depth cut ends a rollout with a heuristic estimate. Anytime: the
/// choice is the root candidate with the best mean after `rollouts` rollouts (or the budget).
///
/// Over the same rollouts as RAE-Plan (a RolloutFn; planning/engine_rollout.hpp runs a nested
/// engine whose nested choices come from the request's NestedPolicy: UPOM's tree policy).
///
/// Determinism: rollouts run in fixed batches of `batch` (not `threads`). Every rollout of a batch
/// reads the tree as it was after the previous batch; at the root, rollout i of a batch also sees
/// the root choices of rollouts 0..i-1 of its batch as visits of value 0 (a deterministic virtual
/// loss). The batch's results are merged in rollout-index order. Seeds per (decision, rollout).
/// So the choice and every record except wall times are the same for any `threads`.
/// docs/upom.md maps the code onto the paper's pseudo-code.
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
#include "raekit/planning/rae_plan.hpp"
#include "raekit/planning/selector.hpp"

namespace raekit::planning {

/// What a rollout is worth to UPOM (the paper's utility functions).
enum class UpomUtility {
  /// 1/cost of the rest of the rollout from the choice (0 on failure): the paper's efficiency.
  efficiency,
  /// 1 on success, 0 on failure: the paper's success ratio.
  success,
};
/// What a rollout cut at the depth limit is worth (the paper's h at d = 0).
enum class UpomHeuristic {
  /// The paper's h = infinity for efficiency: the rest is free (value 1/cost so far), and for
  /// success the rest succeeds (1).
  none,
  /// Efficiency 1/(cost so far + the rollout's domain estimate of the cost to go,
  /// RolloutOutcome::cost_to_go). Success: 1, as `none`.
  cost_to_go,
};

[[nodiscard]] const char* to_string(UpomUtility u);                       ///< "efficiency", "success"
[[nodiscard]] const char* to_string(UpomHeuristic h);                     ///< "none", "cost-to-go"
[[nodiscard]] UpomUtility upom_utility_from_string(const std::string& s);  ///< invalid_argument
[[nodiscard]] UpomHeuristic upom_heuristic_from_string(const std::string& s);  ///< invalid_argument

/// UPOM's options.
struct UpomOptions {
  /// Rollouts per decision (n_ro). 8: RAE-Plan's default cap (max_rollouts), so the two compare at
  /// equal work.
  std::size_t rollouts = 8;
  /// Refinements (method choices, the root's included) a rollout makes before it is cut and
  /// valued by the heuristic: the paper's d_max. 1 = only the root method is chosen.
  std::size_t depth = 32;
  /// C of UCB1, over values scaled by the node's best mean (docs/upom.md, "Scale").
  double exploration = 1.4142135623730951;
  UpomUtility utility = UpomUtility::efficiency;
  UpomHeuristic heuristic = UpomHeuristic::none;
  /// Rollouts that run together against the same tree (the determinism unit; not `threads`).
  /// 1 = sequential UCT. Larger batches parallelise more and adapt less: on the toy domain of
  /// tests/planning/test_upom.cpp UPOM needs 14, 17 and 33 rollouts with batches of 1, 2 and 4.
  /// 2: the project's machines have 2 cores.
  std::size_t batch = 2;
  /// Worker threads running a batch's rollouts (1 = on the calling thread).
  std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
  /// Wall seconds per decision (0 = none), reported only unless strict_budget (as RaePlanOptions).
  double decision_budget_s = 0.0;
  /// When true, no batch starts once the budget is spent: the choice is the tree's so far (the
  /// anytime property), or ArbitrarySelector(seed)'s when no rollout ran. Whether that happens
  /// depends on machine speed and load.
  bool strict_budget = false;
  /// Simulated-time horizon of a rollout (0 = none); a rollout stopped there is a failure, as in
  /// RAE-Plan (it is not a depth cut).
  double horizon_s = 0.0;
  /// The nested engine's stack depth limit (RaePlanOptions::depth's meaning).
  std::size_t max_stack = 16;
  /// Costs below this count as this in 1/cost.
  double min_cost = 1e-6;
  /// Keep an UpomDecisionRecord per planned decision (records()).
  bool keep_records = true;
  /// Nested nodes a record keeps: the most visited (ties: first reached). 0 = none.
  std::size_t record_nodes = 8;
  /// Which tasks are planned (empty: all); the others are RAE's (as RaePlanOptions::plan_task).
  std::function<bool(const acting::Task&)> plan_task;

  /// Throws std::invalid_argument when rollouts, depth, batch, threads or max_stack is 0, or a
  /// number is negative or not finite, or min_cost is not positive.
  void validate() const;
  /// Declares rollouts, depth, exploration, utility, heuristic, batch, threads, budget,
  /// strict_budget, horizon and max_stack in `ps`, bound to this object's fields.
  void declare_params(ParamSet& ps);
};

/// One candidate of a node: its UCT statistics.
struct UpomArm {
  std::string method;    ///< MethodInstance::to_string()
  std::size_t visits = 0;
  double value = 0.0;    ///< mean utility of the rollouts through it (0 when unvisited)
};

/// A nested choice point UCT explored (open loop: keyed by the path of choices leading to it).
struct UpomNode {
  std::string task;         ///< Task::to_string()
  std::size_t at = 0;       ///< which refinement of the rollout it is (the root choice is 0)
  std::size_t visits = 0;
  std::vector<UpomArm> arms;  ///< in the order first chosen
};

/// One root candidate's estimate.
struct UpomEstimate {
  std::size_t index = 0;
  std::string method;
  std::size_t visits = 0;      ///< rollouts that started with it
  double value = 0.0;          ///< mean utility (the choice's criterion)
  std::size_t successes = 0;
  std::size_t cuts = 0;        ///< rollouts ended at the depth cut
  std::size_t truncated = 0;   ///< rollouts stopped at the horizon (failures)
  double success_rate = 0.0;   ///< successes / visits
  double mean_cost = 0.0;      ///< mean cost of the successful rollouts
  double efficiency = 0.0;     ///< mean of 1/cost over the rollouts (failures and cuts 0)
  double mean_sim_time = 0.0;
  std::string failure;         ///< reason of its first failed rollout
};

/// One planned decision.
struct UpomDecisionRecord {
  std::uint64_t decision = 0;
  acting::StackId stack = 0;
  std::size_t depth = 0;
  bool retry = false;
  std::string task;
  std::vector<UpomEstimate> estimates;  ///< one per candidate, in candidate order
  std::vector<UpomNode> nodes;          ///< nested nodes, most visited first (record_nodes)
  std::size_t nodes_total = 0;          ///< nested nodes the tree had
  std::size_t chosen = 0;
  std::size_t rollouts = 0;
  std::size_t batches = 0;
  double wall_s = 0.0;
  bool budget_hit = false;
  bool fell_back = false;  ///< strict budget and no rollout ran: RAE's choice
};

/// The seed of rollout `rollout` of decision `decision` of a run seeded `run_seed`.
[[nodiscard]] std::uint64_t upom_rollout_seed(std::uint64_t run_seed, std::uint64_t decision,
                                              std::size_t rollout);

extern template class PlanningSelector<UpomOptions, UpomDecisionRecord>;

/// UPOM as a PlanningSelector: UCT decides, rollouts on the pool of `threads` workers. The
/// rollout must honour RolloutRequest::nested (make_engine_rollout does). An exception thrown by
/// a rollout is rethrown by choose() (the first in rollout order) once its batch has finished.
class UpomSelector final : public PlanningSelector<UpomOptions, UpomDecisionRecord> {
 public:
  /// Throws std::invalid_argument when `options` is invalid or `rollout` is empty.
  UpomSelector(RolloutFn rollout, UpomOptions options, std::uint64_t seed);
  ~UpomSelector() override;

 private:
  [[nodiscard]] std::size_t plan(const acting::Task& task,
                                 const std::vector<acting::MethodInstance>& candidates,
                                 const acting::State& state,
                                 const acting::ChoiceContext& context) override;
};

}  // namespace raekit::planning
