#include "raekit/motion/planner.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <queue>
#include <stdexcept>

#include <fmt/format.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <spdlog/spdlog.h>

#include "raekit/sim/layout.hpp"

namespace raekit::motion {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace L = sim::layout;

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Success: return "success";
    case PlanStatus::InvalidStart: return "invalid start";
    case PlanStatus::InvalidGoal: return "invalid goal";
    case PlanStatus::Unreachable: return "unreachable";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::NoPath: return "no path";
  }
  return "?";
}

double PlanResult::length() const {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

// ---------------------------------------------------------------------------------------------
// Registry

struct PlannerRegistry::Impl {
  mutable std::mutex mu;
  std::map<std::string, PlannerAllocator> planners;
};

PlannerRegistry::PlannerRegistry() : impl_(std::make_shared<Impl>()) {
  auto& p = impl_->planners;
  p["RRTConnect"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTConnect>(si); };
  p["RRT"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRT>(si); };
  p["PRM"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::PRM>(si); };
  p["LazyPRM"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LazyPRM>(si); };
  p["RRTstar"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTstar>(si); };
  // BIT* defaults to its k-nearest variant, which OMPL insists on calling kBITstar.
  p["BITstar"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BITstar>(si, "kBITstar"); };
  p["KPIECE1"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::KPIECE1>(si); };
  p["BKPIECE1"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BKPIECE1>(si); };
  p["EST"] = [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::EST>(si); };
}

PlannerRegistry& PlannerRegistry::instance() {
  static PlannerRegistry r;
  return r;
}

void PlannerRegistry::add(const std::string& name, PlannerAllocator alloc) {
  if (name.empty() || !alloc) throw std::invalid_argument("PlannerRegistry::add: empty name or allocator");
  std::lock_guard lock(impl_->mu);
  impl_->planners[name] = std::move(alloc);
}

bool PlannerRegistry::has(const std::string& name) const {
  std::lock_guard lock(impl_->mu);
  return impl_->planners.count(name) > 0;
}

std::vector<std::string> PlannerRegistry::names() const {
  std::lock_guard lock(impl_->mu);
  std::vector<std::string> out;
  for (const auto& [n, a] : impl_->planners) out.push_back(n);
  return out;
}

ob::PlannerPtr PlannerRegistry::make(const std::string& name, const ob::SpaceInformationPtr& si) const {
  PlannerAllocator alloc;
  {
    std::lock_guard lock(impl_->mu);
    const auto it = impl_->planners.find(name);
    if (it == impl_->planners.end()) {
      std::vector<std::string> known;
      for (const auto& [n, a] : impl_->planners) known.push_back(n);
      throw std::invalid_argument(
          fmt::format("unknown planner '{}' (known: {})", name, fmt::join(known, ", ")));
    }
    alloc = it->second;
  }
  return alloc(si);
}

// ---------------------------------------------------------------------------------------------

void PlannerOptions::validate() const {
  if (!PlannerRegistry::instance().has(planner))
    throw std::invalid_argument(fmt::format("PlannerOptions: unknown planner '{}' (known: {})",
                                            planner,
                                            fmt::join(PlannerRegistry::instance().names(), ", ")));
  if (!(time_limit > 0)) throw std::invalid_argument("PlannerOptions: time_limit must be > 0");
  if (max_iterations == 0) throw std::invalid_argument("PlannerOptions: max_iterations must be > 0");
  if (!(range >= 0)) throw std::invalid_argument("PlannerOptions: range must be >= 0");
  if (!(max_tcp_step > 0)) throw std::invalid_argument("PlannerOptions: max_tcp_step must be > 0");
  if (seed == 0) throw std::invalid_argument("PlannerOptions: seed must be > 0");
}

namespace {

class OmplToSpdlog : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename,
           int line) override {
    if (text.find("Random number generation already started") != std::string::npos) return;
    switch (level) {
      case ompl::msg::LOG_DEV2:
      case ompl::msg::LOG_DEV1:
      case ompl::msg::LOG_DEBUG: spdlog::trace("OMPL: {}", text); break;
      case ompl::msg::LOG_INFO: spdlog::debug("OMPL: {}", text); break;
      case ompl::msg::LOG_WARN: spdlog::warn("OMPL: {}", text); break;
      default: spdlog::error("OMPL: {} ({}:{})", text, filename, line); break;
    }
  }
};

std::mutex& plan_mutex() {
  static std::mutex mu;
  return mu;
}

/// Distance (m) from joint i's axis to the farthest point beyond it: the sum of the DH lengths
/// from joint i on, the tool, the largest link radius and the held part.
std::array<double, 6> lever_arms(double held_reach) {
  std::array<double, 6> r{};
  const double tool = L::kCupLength + L::kCupRadius + 0.08 /*link radii + padding*/ + held_reach;
  for (int i = 0; i < 6; ++i) {
    double s = tool;
    for (int k = i; k < 6; ++k) s += std::abs(L::kDhA[k]) + std::abs(L::kDhD[k]);
    if (i == 0) s -= L::kD1;  // d1 is along joint 1's own axis
    r[i] = s;
  }
  return r;
}

double held_reach(const std::optional<HeldObject>& h) {
  if (!h) return 0;
  const auto& g = *h->shape.geometry();
  return h->tcp_T_object.translation().norm() +
         (h->tcp_T_object.linear() * g.aabb_center).norm() + g.aabb_radius;
}

ArmConfig to_config(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  ArmConfig q;
  for (int i = 0; i < kDof; ++i) q[i] = v->values[i];
  return q;
}

/// Checks straight joint-space motions so that no point moves more than `step` between checks.
class CartesianMotionValidator : public ob::MotionValidator {
 public:
  CartesianMotionValidator(const ob::SpaceInformationPtr& si, std::function<int(const ArmConfig&, const ArmConfig&)> steps)
      : ob::MotionValidator(si), steps_(std::move(steps)) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!si_->isValid(s2)) {
      ++invalid_;
      return false;
    }
    const ArmConfig a = to_config(s1), b = to_config(s2);
    const int n = steps_(a, b) + 1;  // segments
    // Bisection order: coarse samples first, so collisions are found early.
    std::queue<std::pair<int, int>> q;
    q.emplace(1, n - 1);
    auto* st = si_->allocState();
    bool ok = true;
    while (!q.empty() && ok) {
      auto [lo, hi] = q.front();
      q.pop();
      if (lo > hi) continue;
      const int mid = (lo + hi) / 2;
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(mid) / n, st);
      if (!si_->isValid(st)) ok = false;
      q.emplace(lo, mid - 1);
      q.emplace(mid + 1, hi);
    }
    si_->freeState(st);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const ArmConfig a = to_config(s1), b = to_config(s2);
    const int n = steps_(a, b) + 1;
    auto* st = si_->allocState();
    for (int j = 1; j <= n; ++j) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(j) / n, st);
      if (!si_->isValid(st)) {
        last_valid.second = static_cast<double>(j - 1) / n;
        if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        si_->freeState(st);
        ++invalid_;
        return false;
      }
    }
    si_->freeState(st);
    ++valid_;
    return true;
  }

 private:
  std::function<int(const ArmConfig&, const ArmConfig&)> steps_;
};

}  // namespace

void install_ompl_log_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    static OmplToSpdlog handler;
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

double max_point_displacement(const ArmConfig& a, const ArmConfig& b,
                              const std::optional<HeldObject>& held) {
  const auto r = lever_arms(held_reach(held));
  double d = std::abs(b[0] - a[0]);
  for (int i = 0; i < 6; ++i) d += r[i] * std::abs(b[i + 1] - a[i + 1]);
  return d;
}

MotionPlanner::MotionPlanner(std::shared_ptr<const CollisionModel> model, PlannerOptions options)
    : model_(std::move(model)), options_(std::move(options)) {
  if (!model_) throw std::invalid_argument("MotionPlanner: null collision model");
  options_.validate();
  install_ompl_log_handler();
}

bool MotionPlanner::is_valid(int arm, const ArmConfig& q, const WorldCollisionState& w) const {
  return model_->kinematics(arm).limits().contains(q) && !model_->in_collision(arm, q, w);
}

int MotionPlanner::motion_steps(const ArmConfig& a, const ArmConfig& b,
                                const WorldCollisionState& w) const {
  return static_cast<int>(std::ceil(max_point_displacement(a, b, w.held) / options_.max_tcp_step));
}

bool MotionPlanner::motion_valid(int arm, const ArmConfig& a, const ArmConfig& b,
                                 const WorldCollisionState& w) const {
  const int n = motion_steps(a, b, w) + 1;
  for (int j = 0; j <= n; ++j)
    if (!is_valid(arm, a + (b - a) * (static_cast<double>(j) / n), w)) return false;
  return true;
}

PlanResult MotionPlanner::plan(const PlanRequest& req) const { return plan(req, options_); }

PlanResult MotionPlanner::plan(const PlanRequest& req, const PlannerOptions& opt) const {
  opt.validate();
  PlanResult res;
  res.planner = opt.planner;
  const auto& kin = model_->kinematics(req.arm);  // throws for a missing arm
  const JointLimits bounds = req.bounds.value_or(kin.limits());
  bounds.validate();
  auto valid = [&](const ArmConfig& q) {
    return bounds.contains(q) && !model_->in_collision(req.arm, q, req.world);
  };
  if (!valid(req.start)) {
    res.status = PlanStatus::InvalidStart;
    res.message = bounds.contains(req.start) ? "start in collision: " +
        model_->check(req.arm, req.start, req.world).first + " x " +
        model_->check(req.arm, req.start, req.world).second : "start out of bounds";
    return res;
  }
  if (!valid(req.goal)) {
    res.status = PlanStatus::InvalidGoal;
    res.message = bounds.contains(req.goal) ? "goal in collision" : "goal out of bounds";
    return res;
  }

  if (opt.try_direct) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool direct = motion_valid(req.arm, req.start, req.goal, req.world);
    res.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (direct) {
      res.status = PlanStatus::Success;
      res.direct = true;
      res.path = {req.start, req.goal};
      return res;
    }
  }
  std::unique_lock<std::mutex> lock(plan_mutex(), std::defer_lock);
  if (opt.deterministic) {
    lock.lock();
    ompl::RNG::setSeed(opt.seed);
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(kDof);
  ob::RealVectorBounds b(kDof);
  for (int i = 0; i < kDof; ++i) {
    b.setLow(i, bounds.lower[i]);
    b.setHigh(i, bounds.upper[i]);
  }
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* s) {
    return si->satisfiesBounds(s) && !model_->in_collision(req.arm, to_config(s), req.world);
  });
  const auto held = req.world.held;
  const double step = opt.max_tcp_step;
  si->setMotionValidator(std::make_shared<CartesianMotionValidator>(
      si, [held, step](const ArmConfig& a, const ArmConfig& c) {
        return static_cast<int>(std::ceil(max_point_displacement(a, c, held) / step));
      }));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(space), g(space);
  for (int i = 0; i < kDof; ++i) {
    s[i] = req.start[i];
    g[i] = req.goal[i];
  }
  pdef->setStartAndGoalStates(s, g, 1e-9);
  if (opt.stop_at_first_solution) {
    auto obj = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    obj->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    pdef->setOptimizationObjective(obj);
  }
  auto planner = PlannerRegistry::instance().make(opt.planner, si);
  if (opt.range > 0 && planner->params().hasParam("range"))
    planner->params().setParam("range", fmt::format("{}", opt.range));
  planner->setProblemDefinition(pdef);
  planner->setup();

  const double budget = std::max(1e-3, opt.time_limit - res.planning_time);
  const auto t0 = std::chrono::steady_clock::now();
  // Iterations bound the search (deterministic); the clock only guards against a pathological
  // query, and says so when it was what stopped it.
  // Atomic: PRM evaluates the condition from its roadmap thread too.
  std::atomic<std::size_t> iterations{0};
  std::atomic<bool> capped{false};
  const ob::PlannerTerminationCondition by_clock = ob::timedPlannerTerminationCondition(budget);
  const ob::PlannerTerminationCondition ptc([&] {
    if (++iterations > opt.max_iterations) return true;
    if (by_clock()) capped = true;
    return capped.load();
  });
  const ob::PlannerStatus st = planner->solve(ptc);
  res.planning_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.iterations = std::min(iterations.load(), opt.max_iterations);
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    const bool out_of_budget = st == ob::PlannerStatus::TIMEOUT ||
                               st == ob::PlannerStatus::APPROXIMATE_SOLUTION ||
                               iterations > opt.max_iterations || capped;
    res.status = out_of_budget ? PlanStatus::Timeout : PlanStatus::NoPath;
    res.message = fmt::format("{}: {} after {} iterations, {:.3f} s{}", opt.planner, st.asString(),
                              res.iterations, res.planning_time,
                              capped ? ": the safety cap" : "");
    return res;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  if (opt.simplify) {
    const auto t1 = std::chrono::steady_clock::now();
    og::PathSimplifier simplifier(si);
    simplifier.reduceVertices(*path);
    simplifier.shortcutPath(*path);
    simplifier.reduceVertices(*path);
    simplifier.collapseCloseVertices(*path);
    res.simplify_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  for (std::size_t i = 0; i < path->getStateCount(); ++i) res.path.push_back(to_config(path->getState(i)));
  // Exact endpoints (the simplifier keeps them; guard against round-off).
  res.path.front() = req.start;
  res.path.back() = req.goal;
  res.status = PlanStatus::Success;
  return res;
}

PlanResult MotionPlanner::plan_to_pose(int arm, const ArmConfig& start,
                                       const Eigen::Isometry3d& tcp,
                                       const WorldCollisionState& world,
                                       const IkOptions& ik) const {
  const auto sol = model_->kinematics(arm).solve_ik(tcp, start, ik);
  PlanResult res;
  res.planner = options_.planner;
  if (!sol.ok()) {
    res.status = PlanStatus::Unreachable;
    res.message = fmt::format("IK: {}", to_string(sol.status));
    return res;
  }
  for (const auto& goal : sol.solutions) {
    if (!is_valid(arm, goal, world)) continue;
    PlanRequest req;
    req.arm = arm;
    req.start = start;
    req.goal = goal;
    req.world = world;
    return plan(req);
  }
  res.status = PlanStatus::InvalidGoal;
  res.message = fmt::format("all {} IK solutions in collision", sol.solutions.size());
  return res;
}

}  // namespace raekit::motion
