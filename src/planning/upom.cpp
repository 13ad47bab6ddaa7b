#include "raekit/planning/upom.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "raekit/common/random.hpp"
#include "rollout_batch.hpp"

namespace raekit::planning {

const char* to_string(UpomUtility u) {
  return u == UpomUtility::success ? "success" : "efficiency";
}
const char* to_string(UpomHeuristic h) {
  return h == UpomHeuristic::cost_to_go ? "cost-to-go" : "none";
}
UpomUtility upom_utility_from_string(const std::string& s) {
  if (s == "efficiency") return UpomUtility::efficiency;
  if (s == "success") return UpomUtility::success;
  throw std::invalid_argument("UpomOptions: unknown utility '" + s + "' (efficiency, success)");
}
UpomHeuristic upom_heuristic_from_string(const std::string& s) {
  if (s == "none") return UpomHeuristic::none;
  if (s == "cost-to-go") return UpomHeuristic::cost_to_go;
  throw std::invalid_argument("UpomOptions: unknown heuristic '" + s + "' (none, cost-to-go)");
}

void UpomOptions::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("UpomOptions: " + what); };
  if (rollouts == 0) bad("rollouts must be at least 1");
  if (depth == 0) bad("depth must be at least 1");
  if (batch == 0) bad("batch must be at least 1");
  if (threads == 0) bad("threads must be at least 1");
  if (max_stack == 0) bad("max_stack must be at least 1");
  if (!std::isfinite(exploration) || exploration < 0.0) bad("exploration must be finite and >= 0");
  if (!std::isfinite(horizon_s) || horizon_s < 0.0) bad("horizon_s must be finite and >= 0");
  if (!std::isfinite(decision_budget_s) || decision_budget_s < 0.0)
    bad("decision_budget_s must be finite and >= 0");
  if (!std::isfinite(min_cost) || min_cost <= 0.0) bad("min_cost must be finite and > 0");
}

void UpomOptions::declare_params(ParamSet& ps) {
  ps.declare("rollouts", "rollouts per decision (n_ro)", rollouts);
  ps.declare("depth", "refinements a rollout makes before the cut (d_max)", depth);
  ps.declare("exploration", "UCB1 constant C (values scaled by the node's best mean)",
             exploration);
  ps.declare({"utility", "what a rollout is worth: efficiency or success",
              [this] { return std::string(to_string(utility)); },
              [this](const std::string& v) { utility = upom_utility_from_string(v); }});
  ps.declare({"heuristic", "value at the depth cut: none or cost-to-go",
              [this] { return std::string(to_string(heuristic)); },
              [this](const std::string& v) { heuristic = upom_heuristic_from_string(v); }});
  ps.declare("batch", "rollouts run against the same tree (determinism unit, not threads)",
             batch);
  ps.declare("threads", "rollout worker threads", threads);
  ps.declare("budget", "wall seconds per decision, reported (0: none; see strict_budget)",
             decision_budget_s);
  ps.declare("strict_budget", "past the budget, start no batch (results then depend on load)",
             strict_budget);
  ps.declare("horizon", "simulated seconds a rollout may run (0: none)", horizon_s);
  ps.declare("max_stack", "refinement stack depth limit of a rollout's nested engine", max_stack);
}

std::uint64_t upom_rollout_seed(std::uint64_t run_seed, std::uint64_t decision,
                                std::size_t rollout) {
  return derive_seed(run_seed, 0x55504f4d2d524f00ULL /* "UPOM-RO" */, decision, rollout);
}

namespace {

/// Per candidate of a node: visits and the sum of the utilities of the rollouts through it.
struct ArmStats {
  std::size_t visits = 0;
  double sum = 0.0;
};

/// A nested node: its candidates keyed by MethodInstance::to_string (open loop over a
/// stochastic simulator: the same path may meet other candidates), in the order first chosen.
struct NodeStats {
  std::string task;
  std::size_t at = 0;
  std::size_t created = 0;  ///< creation order in the decision's tree (records' tie-break)
  std::size_t visits = 0;
  std::vector<std::pair<std::string, ArmStats>> arms;

  [[nodiscard]] const ArmStats* find(const std::string& m) const {
    for (const auto& [name, a] : arms)
      if (name == m) return &a;
    return nullptr;
  }
  ArmStats& get(const std::string& m) {
    for (auto& [name, a] : arms)
      if (name == m) return a;
    return arms.emplace_back(m, ArmStats{}).second;
  }
};

using Tree = std::unordered_map<std::uint64_t, NodeStats>;

/// UCB1 over candidates with `visits` and utility `sums` under a parent visited `parent` times.
/// Unvisited candidates first: the `rotate`-th of them (mod their number) in candidate order.
/// Otherwise argmax of mean/scale + c*sqrt(ln parent / visits), scale = the best mean (when
/// positive): efficiencies are in 1/cost units (~0.03 for a 30 s transfer), against which an
/// unscaled C would swamp the means. Ties go to the lowest index.
std::size_t ucb_pick(const std::vector<std::size_t>& visits, const std::vector<double>& sums,
                     std::size_t parent, double c, std::size_t rotate) {
  std::vector<std::size_t> untried;
  double best_mean = 0.0;
  for (std::size_t i = 0; i < visits.size(); ++i) {
    if (visits[i] == 0) untried.push_back(i);
    else best_mean = std::max(best_mean, sums[i] / static_cast<double>(visits[i]));
  }
  if (!untried.empty()) return untried[rotate % untried.size()];
  const double scale = best_mean > 0.0 ? best_mean : 1.0;
  const double log_parent = std::log(static_cast<double>(std::max<std::size_t>(parent, 1)));
  std::size_t best = 0;
  double best_score = -1.0;
  for (std::size_t i = 0; i < visits.size(); ++i) {
    const double n = static_cast<double>(visits[i]);
    const double score = sums[i] / n / scale + c * std::sqrt(log_parent / n);
    if (score > best_score) {
      best_score = score;
      best = i;
    }
  }
  return best;
}

std::uint64_t child_key(std::uint64_t node, const std::string& method) {
  return splitmix64(node ^ fnv1a(method));
}

/// One nested choice a rollout made through the tree.
struct PathStep {
  std::uint64_t node = 0;
  std::string method;
  double cost = 0.0;  ///< the rollout's cost when it chose (the utility is of the rest)
  std::string task;
  std::size_t at = 0;
};

/// UCT's tree policy for the nested choices of one rollout: reads the tree as it was after the
/// previous batch (never written while rollouts run), records the path for the merge.
class UctPolicy final : public NestedPolicy {
 public:
  UctPolicy(const Tree& tree, std::uint64_t key, std::size_t depth, double c, std::size_t rotate)
      : tree_(tree), key_(key), depth_(depth), c_(c), rotate_(rotate) {}

  std::size_t choose(const acting::Task& task,
                     const std::vector<acting::MethodInstance>& candidates, const acting::State&,
                     const acting::ChoiceContext& context, double cost) override {
    ++made_;  // the paper's d - 1 per refinement: the root choice was the first
    if (made_ > depth_) {
      cut_ = true;
      return 0;  // pushed, but the rollout ends before it runs
    }
    const std::string name = task.to_string();
    const std::uint64_t node = derive_seed(key_, fnv1a(name), context.tried);
    std::size_t k = 0;
    if (candidates.size() > 1) {
      const auto it = tree_.find(node);
      const NodeStats* stats = it == tree_.end() ? nullptr : &it->second;
      std::vector<std::size_t> visits(candidates.size(), 0);
      std::vector<double> sums(candidates.size(), 0.0);
      for (std::size_t i = 0; stats && i < candidates.size(); ++i) {
        if (const ArmStats* a = stats->find(candidates[i].to_string())) {
          visits[i] = a->visits;
          sums[i] = a->sum;
        }
      }
      k = ucb_pick(visits, sums, stats ? stats->visits : 0, c_, rotate_);
      path_.push_back({node, candidates[k].to_string(), cost, name, made_ - 1});
    }
    key_ = child_key(node, candidates[k].to_string());
    return k;
  }
  [[nodiscard]] bool cut() const override { return cut_; }
  [[nodiscard]] const std::vector<PathStep>& path() const { return path_; }

 private:
  const Tree& tree_;
  std::uint64_t key_;
  std::size_t depth_;
  double c_;
  std::size_t rotate_;
  std::size_t made_ = 1;
  bool cut_ = false;
  std::vector<PathStep> path_;
};

/// Root statistics of one candidate (the nested ones are in the Tree).
struct RootStats {
  std::size_t visits = 0;
  double sum = 0.0;
  std::size_t successes = 0, cuts = 0, truncated = 0;
  double cost_sum = 0.0, eff_sum = 0.0, sim_sum = 0.0;
  std::string failure;
};

}  // namespace

template class PlanningSelector<UpomOptions, UpomDecisionRecord>;

UpomSelector::UpomSelector(RolloutFn rollout, UpomOptions options, std::uint64_t seed)
    : PlanningSelector(std::move(rollout), std::move(options), seed, "UpomSelector") {}

UpomSelector::~UpomSelector() = default;

std::size_t UpomSelector::plan(const acting::Task& task,
                               const std::vector<acting::MethodInstance>& candidates,
                               const acting::State& state,
                               const acting::ChoiceContext& context) {
  using Clock = DecisionClock;
  const auto t0 = Clock::now();
  const auto deadline = decision_deadline(t0, options_.decision_budget_s);
  const bool strict = options_.strict_budget && options_.decision_budget_s > 0.0;
  UpomDecisionRecord rec;
  fill_decision(rec, task, context);

  const std::size_t n = candidates.size();
  std::vector<std::string> names(n);
  std::vector<std::uint64_t> root_keys(n);
  const std::uint64_t root = derive_seed(0x55504f4d2d54ULL /* "UPOM-T" */, fnv1a(rec.task));
  for (std::size_t c = 0; c < n; ++c) {
    names[c] = candidates[c].to_string();
    root_keys[c] = child_key(root, names[c]);
  }
  std::vector<RootStats> roots(n);
  Tree tree;
  const auto value = [this](const RolloutOutcome& o, double cost_before) {
    if (o.success) {
      if (options_.utility == UpomUtility::success) return 1.0;
      return 1.0 / std::max(o.cost - cost_before, options_.min_cost);
    }
    if (!o.cut) return 0.0;
    if (options_.utility == UpomUtility::success) return 1.0;
    const double to_go = options_.heuristic == UpomHeuristic::cost_to_go ? o.cost_to_go : 0.0;
    return 1.0 / std::max(o.cost + to_go - cost_before, options_.min_cost);
  };

  for (std::size_t first = 0; first < options_.rollouts; first += options_.batch) {
    if (strict && Clock::now() >= deadline) break;
    const std::size_t size = std::min(options_.batch, options_.rollouts - first);
    // The root choices, on this thread: UCB1 over the tree so far plus the batch's earlier
    // root choices as visits of value 0 (virtual loss), so a batch spreads over the candidates.
    std::vector<std::size_t> visits(n);
    std::vector<double> sums(n);
    std::size_t parent = 0;
    for (std::size_t c = 0; c < n; ++c) {
      visits[c] = roots[c].visits;
      sums[c] = roots[c].sum;
      parent += visits[c];
    }
    std::vector<RolloutRequest> requests;
    requests.reserve(size);
    std::vector<std::shared_ptr<UctPolicy>> policies(size);
    std::vector<std::size_t> in_batch(n, 0);  // rollouts of this batch under each candidate
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t c = ucb_pick(visits, sums, parent, options_.exploration, 0);
      ++visits[c];
      ++parent;
      // The j-th rollout of the batch under c takes the j-th untried method at a nested node
      // none of the batch has seen: the frozen tree cannot tell them apart otherwise.
      policies[i] = std::make_shared<UctPolicy>(tree, root_keys[c], options_.depth,
                                                options_.exploration, in_batch[c]++);
      requests.push_back(make_request(task, candidates[c], c, first + i, state,
                                      upom_rollout_seed(seed_, context.decision, first + i),
                                      context.decision, options_.max_stack, options_.horizon_s,
                                      deadline));
      requests.back().nested = policies[i];
    }
    const auto results = run_requests(*pool_, rollout_, requests);

    // Backpropagation in rollout-index order: the tree, hence the next batch, is
    // thread-independent. A node's value is the utility of the rest of the rollout from it.
    for (std::size_t i = 0; i < size; ++i) {
      const RolloutOutcome& o = *results[i];
      RootStats& s = roots[requests[i].candidate];
      ++s.visits;
      s.sum += value(o, 0.0);
      s.sim_sum += o.sim_time;
      if (o.cut) ++s.cuts;
      if (o.truncated) ++s.truncated;
      if (o.success) {
        ++s.successes;
        s.cost_sum += o.cost;
        s.eff_sum += 1.0 / std::max(o.cost, options_.min_cost);
      } else if (!o.cut && s.failure.empty()) {
        s.failure = o.reason.empty() ? "failed" : o.reason;
      }
      for (const PathStep& p : policies[i]->path()) {
        auto [it, fresh] = tree.try_emplace(p.node);
        NodeStats& node = it->second;
        if (fresh) {
          node.task = p.task;
          node.at = p.at;
          node.created = tree.size() - 1;
        }
        ++node.visits;
        ArmStats& a = node.get(p.method);
        ++a.visits;
        a.sum += value(o, p.cost);
      }
    }
    rec.rollouts += size;
    ++rec.batches;
  }

  rec.estimates.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const RootStats& s = roots[c];
    UpomEstimate& e = rec.estimates[c];
    e.index = c;
    e.method = names[c];
    e.visits = s.visits;
    e.successes = s.successes;
    e.cuts = s.cuts;
    e.truncated = s.truncated;
    e.failure = s.failure;
    if (s.visits > 0) {
      const double v = static_cast<double>(s.visits);
      e.value = s.sum / v;
      e.success_rate = static_cast<double>(s.successes) / v;
      e.efficiency = s.eff_sum / v;
      e.mean_sim_time = s.sim_sum / v;
    }
    if (s.successes > 0) e.mean_cost = s.cost_sum / static_cast<double>(s.successes);
  }
  // The final choice: the best mean among the visited candidates; ties to the higher
  // efficiency (success utility ties often), then to the lowest index.
  std::optional<std::size_t> best;
  for (std::size_t c = 0; c < n; ++c) {
    const UpomEstimate& e = rec.estimates[c];
    if (e.visits == 0) continue;
    if (!best) {
      best = c;
      continue;
    }
    const UpomEstimate& b = rec.estimates[*best];
    if (e.value > b.value || (e.value == b.value && e.efficiency > b.efficiency)) best = c;
  }
  if (best) {
    rec.chosen = *best;
  } else {
    rec.fell_back = true;
    rec.chosen = fallback_.pick(context.decision, n);
  }

  rec.nodes_total = tree.size();
  if (options_.record_nodes > 0) {
    std::vector<const NodeStats*> nodes;
    nodes.reserve(tree.size());
    for (const auto& [key, node] : tree) nodes.push_back(&node);
    std::sort(nodes.begin(), nodes.end(), [](const NodeStats* a, const NodeStats* b) {
      return a->visits != b->visits ? a->visits > b->visits : a->created < b->created;
    });
    if (nodes.size() > options_.record_nodes) nodes.resize(options_.record_nodes);
    for (const NodeStats* node : nodes) {
      UpomNode out{node->task, node->at, node->visits, {}};
      for (const auto& [name, a] : node->arms)
        out.arms.push_back({name, a.visits, a.sum / static_cast<double>(a.visits)});
      rec.nodes.push_back(std::move(out));
    }
  }

  const auto t1 = Clock::now();
  rec.wall_s = std::chrono::duration<double>(t1 - t0).count();
  rec.budget_hit = options_.decision_budget_s > 0.0 && t1 >= deadline;
  return conclude(std::move(rec));
}

}  // namespace raekit::planning
