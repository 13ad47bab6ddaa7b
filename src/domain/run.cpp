#include "raekit/domain/run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <sys/resource.h>

#include "raekit/acting/engine.hpp"
#include "raekit/common/error.hpp"
#include "raekit/domain/engines.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/order_scheduler.hpp"
#include "raekit/domain/preconditions.hpp"
#include "raekit/domain/recoveries.hpp"
#include "raekit/domain/sync.hpp"
#include "raekit/domain/trace.hpp"
#include "raekit/exec/commands.hpp"
#include "raekit/exec/platform.hpp"
#include "raekit/exec/run_loop.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/metrics/lost.hpp"
#include "raekit/metrics/scorer.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/sim/belief_world.hpp"
#include "raekit/sim/events.hpp"
#include "raekit/sim/scene.hpp"

namespace raekit::domain {

void PhysicsOptions::validate() const {
  const double kPeriod = sim::WorldOptions{}.control_period;  // what the run's World steps
  const double n = kPeriod / timestep;
  if (!(timestep > 0.0) || timestep > kPeriod || std::abs(n - std::round(n)) > 1e-9)
    throw InputError("run", 0,
                     fmt::format("timestep {} s: must divide the 10 ms control period "
                                 "(e.g. 0.002, 0.0025, 0.005)",
                                 timestep));
}

nlohmann::json PhysicsOptions::to_json() const {
  return {{"timestep", timestep}, {"sleep", sleep}};
}

ParamSet RunOptions::engine_params() {
  return domain::engine_params(
      engine, {&plan, &rollout_arrivals, &drop_region_prior, &upom, &rollout_fidelity});
}

void RunOptions::validate() const {
  if (order.empty()) throw InputError("run", 0, "no order file given");
  physics.validate();
  if (!(max_time >= 0.0) || !std::isfinite(max_time))
    throw InputError("run", 0, "max time must be >= 0");
  if (!(max_wall >= 0.0) || !std::isfinite(max_wall))
    throw InputError("--max-wall", 0, "must be a number of seconds >= 0");
  if (order_retries < 0) throw InputError("run", 0, "order retries must be >= 0");
  if (!(drop_region_prior >= 0.0 && drop_region_prior <= 1.0))
    throw InputError("run", 0, "drop region prior must be in [0, 1]");
  methods.validate();
  try {
    plan.validate();
    upom.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError("run", 0, e.what());
  }
}

namespace {

/// Sums the cost of every finished command.
struct CostListener : acting::Listener {
  double cost = 0.0;
  void on_command_end(acting::StackId, const acting::Command&, acting::CommandId,
                      const acting::CommandStatus& s) override {
    cost += s.cost;
  }
};

/// Each arm's busy time: sim seconds with at least one command running on it (exec::command_arm;
/// a let-go's suction switch may overlap its discard's transit, counted once).
class ArmBusy : public acting::Listener {
 public:
  explicit ArmBusy(std::function<double()> now) : now_(std::move(now)) {}
  void on_command_start(acting::StackId, const acting::Command& c, acting::CommandId id) override {
    const int a = exec::command_arm(c);
    if (a < 1 || a > 2) return;
    arm_of_[id] = a;
    if (running_[a - 1]++ == 0) since_[a - 1] = now_();
  }
  void on_command_end(acting::StackId, const acting::Command&, acting::CommandId id,
                      const acting::CommandStatus&) override {
    const auto it = arm_of_.find(id);
    if (it == arm_of_.end()) return;
    const int a = it->second;
    arm_of_.erase(it);
    if (--running_[a - 1] == 0) busy_[a - 1] += now_() - since_[a - 1];
  }
  /// Arm 1..2's busy seconds so far (a command still running counts up to now).
  [[nodiscard]] double busy(int arm) const {
    return busy_[arm - 1] + (running_[arm - 1] > 0 ? now_() - since_[arm - 1] : 0.0);
  }

 private:
  std::function<double()> now_;
  std::map<acting::CommandId, int> arm_of_;
  std::array<int, 2> running_{0, 0};
  std::array<double, 2> since_{0.0, 0.0}, busy_{0.0, 0.0};
};

std::string root_of(const orders::Order& o) { return o.replaces.empty() ? o.id : o.replaces; }


/// Scores the deliveries so far as ARIAC's game scorer does (metrics::score_game): the orders as
/// the World announced them, with their times (an update restarts its order's clock, so earlier
/// submissions do not count for it), and each World delivery as the submission of the shipment
/// that the agent's delivery record names: a World delivery on an AGV belongs to the latest
/// record on that AGV made at or before it (a record whose deliver command failed at its start
/// is superseded by the next one, and shifts no credit). The scorer's read of ground truth (and
/// the overlay's), never the agent's.
/// `announced` receives the announced orders; unmatched deliveries go to `warnings`.
metrics::TrialScore score_deliveries(const sim::World& world, const Belief& belief,
                                     const orders::Trial& trial,
                                     const std::map<std::string, std::string>& colour_of,
                                     std::vector<orders::Order>& announced,
                                     std::vector<std::string>* warnings) {
  metrics::ScoreOptions so;
  so.rules = metrics::rules_of_year(trial.year);
  announced.clear();
  std::vector<metrics::OrderEvent> events;
  for (const auto& a : world.announcements()) {
    announced.push_back(a.order);
    events.push_back({a.time, metrics::scored_order(a.order, so.rules)});
  }
  const sim::GroundTruth gt = world.ground_truth();
  std::vector<std::pair<int, double>> delivered;
  for (const auto& d : gt.deliveries) delivered.push_back({d.agv, d.time});
  const std::vector<const DeliveryRecord*> record_of = match_deliveries(belief.deliveries, delivered);
  std::vector<metrics::Delivery> submissions;
  for (std::size_t i = 0; i < gt.deliveries.size(); ++i) {
    const auto& d = gt.deliveries[i];
    if (!record_of[i]) {
      if (warnings)
        warnings->push_back(
            fmt::format("delivery on agv{} at {:.1f} s matches no order", d.agv, d.time));
      continue;
    }
    const DeliveryRecord& r = *record_of[i];
    const orders::Order* order = nullptr;
    for (const auto& o : announced)
      if (root_of(o) == r.root) order = &o;
    if (!order) {  // a record always names an announced order: a bug if not, so say it
      if (warnings)
        warnings->push_back(fmt::format(
            "delivery on agv{} at {:.1f} s: its record names order '{}', never announced; "
            "not scored",
            d.agv, d.time, r.root));
      continue;
    }
    metrics::Delivery md;
    md.agv = d.agv;
    md.time = d.time;
    md.shipment_type = metrics::shipment_type_name(*order, r.shipment, so.rules);
    for (const auto& p : d.parts) {
      const auto c = colour_of.find(p.name);
      md.parts.push_back(metrics::TrayPart{p.type, p.pose, p.faulty,
                                           c == colour_of.end() ? std::string() : c->second});
    }
    submissions.push_back(std::move(md));
  }
  return metrics::score_game(events, submissions, false, so);
}

/// The process's peak resident set (MiB): Linux reports ru_maxrss in KiB.
double peak_rss_mb() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// Trace events for what the belief noticed: drops, and the start and end of a blackout.
class BeliefEvents {
 public:
  void note(const Belief& belief, JsonlTrace& trace) {
    for (int a = 0; a < 2; ++a) {
      if (belief.arm(a + 1).drops != drops_[a]) {
        drops_[a] = belief.arm(a + 1).drops;
        trace.event("drop", {{"arm", a + 1}});
      }
    }
    if (belief.blackout() != blackout_) {
      blackout_ = belief.blackout();
      trace.event(blackout_ ? "blackout_start" : "blackout_end");
    }
  }

 private:
  std::array<int, 2> drops_{0, 0};
  bool blackout_ = false;
};

/// Whether arm `arm` is in a discard transit now: with its throw armed (throw_held_steps, in a
/// discard or a place that throws a faulty part away), a stack runs a move_above on it.
bool discard_transit_running(const acting::Engine& engine, acting::Platform& platform, int arm) {
  for (const auto& st : engine.agenda()) {
    if (st.elements.empty()) continue;
    const acting::StackElement& top = st.elements.back();
    if (!top.command || top.command->name != exec::cmd::kMoveAbove ||
        exec::command_arm(*top.command) != arm)
      continue;
    return platform.status(top.command_id).state == acting::CommandState::running;
  }
  return false;
}

/// The let-go events: an armed discard whose transit is over the discard area lets go now,
/// while the arm moves (the part falls off every tray and bin).
void post_let_go_events(Belief& belief, acting::Engine& engine, acting::Platform& platform,
                        JsonlTrace& trace) {
  for (int a = 1; a <= 2; ++a) {
    ArmBelief& ab = belief.arm(a);
    if (ab.throw_state != ArmBelief::Throw::Armed || !ab.gripping || ab.held == 0 ||
        !over_discard_area(a, ab.tcp) || !discard_transit_running(engine, platform, a))
      continue;
    ab.throw_state = ArmBelief::Throw::Fired;
    ab.throw_fired_at = belief.time();
    engine.post_event(acting::Task{"let_go", {a}});
    trace.event("let_go", {{"arm", a}});
  }
}

/// The conveyor as a source (issue 19): an arm free and empty-handed for o.stock_idle s stores
/// a passing belt part that the bins need (part_to_stock) in a bin, an event on its own stack;
/// one at a time. Idle is judged over time, not at one tick: between two transfers of a kit its
/// arm is free for a tick, and taking it then would delay the kit.
class StockPoster {
 public:
  explicit StockPoster(const MethodOptions& o) : o_(o) {}

  void post(const Belief& belief, acting::Engine& engine, JsonlTrace& trace) {
    const double now = belief.time();
    for (int a = 1; a <= 2; ++a) {
      const ArmBelief& ab = belief.arm(a);
      if (!ab.owner.empty() || ab.gripping || ab.held) busy_at_[a - 1] = now;
    }
    if (stack_ && !engine.outcome(*stack_)) return;
    stack_.reset();
    // Looked at five times a second, not at every 10 ms tick: the bins' free spots are a grid
    // search (part_to_stock), and a belt part moves 4 cm in that time.
    if (now < next_look_) return;
    next_look_ = now + 0.2;
    for (int a = 1; a <= 2; ++a) {
      if (now - busy_at_[a - 1] < o_.stock_idle) continue;
      const int part = part_to_stock(belief, a, o_);
      if (!part) continue;
      stack_ = engine.post_event(acting::Task{"stock_part", {a, part}});
      trace.event("stock", {{"arm", a}, {"part", part}, {"type", belief.find(part)->type}});
      return;
    }
  }

  /// Whether the agenda holds nothing but stock_part stacks: once the orders are done they are
  /// not waited for (ARIAC ends the trial when the last order is submitted).
  [[nodiscard]] static bool only_stocking(const acting::Engine& engine) {
    return std::all_of(engine.agenda().begin(), engine.agenda().end(),
                       [](const acting::RefinementStack& st) { return st.task.name == "stock_part"; });
  }

 private:
  const MethodOptions& o_;
  std::array<double, 2> busy_at_{0.0, 0.0};
  std::optional<acting::StackId> stack_;
  double next_look_ = 0.0;
};

/// What the run tells the outside after each engine step: completed orders to the World (its
/// announcer), completions and deliveries to the trace, the status to the on_tick hook.
class Publisher {
 public:
  Publisher(sim::World& world, const orders::Trial& trial,
            const std::map<std::string, std::string>& colour_of, JsonlTrace& trace,
            const RunHooks& hooks)
      : world_(world), trial_(trial), colour_of_(colour_of), trace_(trace), hooks_(hooks) {}

  void publish(const Belief& belief, const acting::Engine& engine, const std::string& current) {
    for (; completed_seen_ < belief.completed.size(); ++completed_seen_) {
      const std::string& id = belief.completed[completed_seen_];
      world_.mark_order_completed(id);
      trace_.event("order_completed", {{"order", id}});
    }
    for (; deliveries_seen_ < belief.deliveries.size(); ++deliveries_seen_) {
      const auto& d = belief.deliveries[deliveries_seen_];
      trace_.event("delivery", {{"order", d.order}, {"shipment", d.shipment}, {"agv", d.agv}});
    }
    if (hooks_.on_tick) hooks_.on_tick(world_, status(belief, engine, current));
  }

 private:
  RunStatus status(const Belief& belief, const acting::Engine& engine, const std::string& current) {
    RunStatus rs;
    rs.time = world_.time();
    rs.order = current;
    std::string s = current.empty() ? "idle" : current;
    if (!engine.agenda().empty()) s = acting::describe(engine.agenda().front());
    rs.summary = fmt::format("t={:.1f} {}", world_.time(), s);
    rs.arms = arms_.update(engine.agenda());
    if (world_.announcements().size() != status_announced_ ||
        world_.delivery_count() != status_deliveries_) {  // re-score only when it can change
      status_announced_ = world_.announcements().size();
      status_deliveries_ = world_.delivery_count();
      std::vector<orders::Order> seen;
      const metrics::TrialScore so_far =
          score_deliveries(world_, belief, trial_, colour_of_, seen, nullptr);
      status_score_ = {so_far.total, so_far.max};
    }
    rs.score = status_score_[0];
    rs.max_score = status_score_[1];
    rs.deliveries = static_cast<int>(world_.delivery_count());
    rs.year = trial_.year;
    rs.kits.reserve(belief.kits.size());
    for (const auto& k : belief.kits)
      rs.kits.push_back({k.order, k.shipment, k.destination, k.agv, k.delivered, k.cancelled});
    return rs;
  }

  sim::World& world_;
  const orders::Trial& trial_;
  const std::map<std::string, std::string>& colour_of_;
  JsonlTrace& trace_;
  const RunHooks& hooks_;
  std::size_t completed_seen_ = 0, deliveries_seen_ = 0;
  std::size_t status_announced_ = 0, status_deliveries_ = 0;  // the overlay's score cache
  std::array<int, 2> status_score_{0, 0};
  ArmActivityTracker arms_;  // the overlay's arm lines
};

}  // namespace

namespace {

/// The arm a refinement element works with, from its task or method (the domain's signatures,
/// docs/domain.md): get_part / pick_from / place_part / recover_part / let_go (arm, ...), and the
/// methods m_direct(arm), m_throw_away(arm) and m_put_back(arm). 0 when it names none.
int element_arm(const acting::StackElement& e) {
  static const std::set<std::string> arm_tasks{"get_part", "pick_from", "place_part",
                                                "recover_part", "let_go"};
  static const std::set<std::string> arm_methods{"m_direct", "m_throw_away", "m_put_back"};
  const auto arm_of = [](const acting::Values& v) {
    if (v.empty() || !v[0].is_int()) return 0;
    const auto a = v[0].as_int();
    return a == 1 || a == 2 ? static_cast<int>(a) : 0;
  };
  if (arm_tasks.count(e.task.name)) return arm_of(e.task.args);
  if (arm_methods.count(e.method.method)) return arm_of(e.method.params);
  return 0;
}

}  // namespace

std::array<ArmActivity, 2> ArmActivityTracker::update(
    const std::vector<acting::RefinementStack>& agenda) {
  std::array<ArmActivity, 2> out;
  std::map<acting::StackId, int> seen;
  // Arm commands first: they name their arm.
  for (const auto& st : agenda) {
    if (st.elements.empty()) continue;
    const acting::StackElement& top = st.elements.back();
    const int a = top.command ? exec::command_arm(*top.command) : 0;
    if (a == 0) continue;
    seen[st.id] = a;
    out[a - 1] = {top.task.to_string(), top.method.to_string(), top.command->to_string()};
  }
  // Commands without an arm (sense, wait) run for the arm of their refinement: the nearest
  // element that names one, or else, for a sense (a QC check over the tray, a part shown to a
  // camera), the arm this stack commanded last. deliver(agv) drives no arm.
  for (const auto& st : agenda) {
    if (st.elements.empty()) continue;
    const acting::StackElement& top = st.elements.back();
    if (!top.command || exec::command_arm(*top.command) != 0 || top.command->name == "deliver")
      continue;
    int a = 0;
    for (auto e = st.elements.rbegin(); e != st.elements.rend() && a == 0; ++e) a = element_arm(*e);
    if (a == 0 && top.command->name == "sense") {
      const auto it = last_arm_.find(st.id);
      if (it != last_arm_.end()) a = it->second;
    }
    if (a == 0 || !out[a - 1].task.empty()) continue;
    out[a - 1] = {top.task.to_string(), top.method.to_string(), top.command->to_string()};
  }
  // Remember each live stack's arm commands.
  for (const auto& [id, a] : seen) {
    last_arm_[id] = a;
    commanded_[id][static_cast<std::size_t>(a - 1)] = true;
  }
  const auto live = [&](acting::StackId id) {
    return std::any_of(agenda.begin(), agenda.end(),
                       [&](const acting::RefinementStack& s) { return s.id == id; });
  };
  std::erase_if(last_arm_, [&](const auto& kv) { return !live(kv.first); });
  std::erase_if(commanded_, [&](const auto& kv) { return !live(kv.first); });
  // An arm with nothing to run waits for what a stack that drove it runs now for no arm (its
  // deliver, a wait for a part): not idle.
  for (const auto& st : agenda) {
    if (st.elements.empty() || !st.elements.back().command ||
        exec::command_arm(*st.elements.back().command) != 0)
      continue;
    const auto it = commanded_.find(st.id);
    if (it == commanded_.end()) continue;
    const std::string cmd = st.elements.back().command->to_string();
    for (int a = 1; a <= 2; ++a)
      if (it->second[static_cast<std::size_t>(a - 1)] && out[a - 1].task.empty() &&
          out[a - 1].waits_for.empty())
        out[a - 1].waits_for = cmd;
  }
  return out;
}

std::vector<const DeliveryRecord*> match_deliveries(
    const std::vector<DeliveryRecord>& records,
    const std::vector<std::pair<int, double>>& delivered) {
  std::vector<const DeliveryRecord*> out(delivered.size(), nullptr);
  std::array<std::size_t, 2> next{0, 0};  // first record index not yet used or superseded
  for (std::size_t k = 0; k < delivered.size(); ++k) {
    const auto [agv, time] = delivered[k];
    if (agv < 1 || agv > 2) continue;
    std::size_t& from = next[agv - 1];
    for (std::size_t i = from; i < records.size(); ++i) {
      if (records[i].time > time + 1e-6) break;  // records are in time order
      if (records[i].agv != agv) continue;
      out[k] = &records[i];
      from = i + 1;
    }
  }
  return out;
}

metrics::RunResult run_order(const RunOptions& opt, const RunHooks& hooks) {
  opt.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  const orders::Trial trial = orders::load_trial(opt.order);
  const acting::MethodLibrary library = make_library(opt.methods);
  if (!engine_known(opt.engine))  // before the (slow) cell is built
    (void)make_selector(opt.engine, SelectorContext{});  // throws InputError naming the engines

  sim::SceneOptions scene;
  scene.timestep = opt.physics.timestep;
  const sim::Cell cell = sim::build_cell(trial, opt.seed, scene);
  sim::WorldOptions wopt;
  wopt.seed = opt.seed;
  wopt.sleep = opt.physics.sleep;
  wopt.recover = true;  // a bad acceleration re-seats the part (rollout worlds: off, as before)
  sim::World world(cell.model, cell.parts, trial, wopt);
  std::map<std::string, std::string> colour_of;  // 2020's part colours, for its scoring rules
  for (const auto& p : cell.parts.parts)
    if (!p.colour.empty()) colour_of[p.name] = p.colour;
  exec::PlatformOptions popt;
  popt.seed = opt.seed;
  exec::CellPlatform platform(world, popt);
  exec::RunLoop loop(world, platform);

  BeliefOptions bopt;
  bopt.belt_speed = trial.raekit.belt_speed;
  bopt.updates_restart_orders = !metrics::is_greedy_year(metrics::rules_of_year(trial.year));
  Belief belief(bopt);
  belief.time_limit = trial.time_limit;
  JsonlTrace trace(opt.trace, [&world] { return world.time(); });
  SelectorContext sctx;
  sctx.seed = opt.seed;
  sctx.library = &library;
  sctx.time_limit = trial.time_limit;
  sctx.scene = scene;  // the static cell only: `cell` (the true parts) stays the run's
  // What an engine may know of the trial file: its settings, not its parts, schedule, drop
  // regions or orders (rollout_trial); orders reach the agent by announcement only.
  const orders::Trial public_trial = sim::rollout_trial(trial);
  sctx.trial = &public_trial;
  sctx.methods = &opt.methods;
  sctx.plan = opt.plan;
  sctx.upom = opt.upom;
  sctx.rollout_arrivals = opt.rollout_arrivals;
  sctx.sleep = opt.physics.sleep;
  sctx.drop_region_prior = opt.drop_region_prior;
  sctx.rollout_fidelity = opt.rollout_fidelity;
  if (trace.enabled())
    sctx.trace = [&trace](const std::string& name, nlohmann::json fields) {
      trace.event(name, std::move(fields));
    };
  EngineSelector selector = make_selector(opt.engine, sctx);
  acting::Engine engine(library, platform, *selector.selector, belief);
  CostListener costs;
  ArmBusy arm_busy([&world] { return world.time(); });
  engine.add_listener(trace);
  engine.add_listener(costs);
  engine.add_listener(arm_busy);
  RecoveryCounter recoveries(trace);
  engine.add_listener(recoveries);
  if (selector.attach) selector.attach(engine);  // e.g. rae-plan's decision outcomes
  loop.subscribe([&belief](const std::vector<sim::SensorReport>& r) { belief.observe(r); });

  const double max_time =
      opt.max_time > 0 ? opt.max_time : (trial.time_limit > 0 ? trial.time_limit + 5.0 : 1500.0);

  OrderScheduler scheduler(engine, belief, trace, opt.order_retries, opt.methods);
  StockPoster stocker(opt.methods);
  BeliefEvents belief_events;
  Publisher publisher(world, trial, colour_of, trace, hooks);
  std::vector<std::string> warnings;
  bool unstable = false;
  std::string stopped;  // RunResult::stopped

  sync_belief(belief, world, world.time(), world.sensors_blacked_out());
  while (true) {
    // World::step; its sensor reports -> belief (the subscription above); the platform.
    if (loop.step() == sim::StepStatus::Unstable) {
      unstable = true;
      stopped = "unstable";
      warnings.push_back(fmt::format("t={:.2f}: simulation unstable, run stopped", world.time()));
      break;
    }
    sync_belief(belief, world, world.time(), world.sensors_blacked_out());
    belief_events.note(belief, trace);
    scheduler.step(world.announcements(), world.time_up());
    post_let_go_events(belief, engine, platform, trace);
    stocker.post(belief, engine, trace);
    engine.step();
    publisher.publish(belief, engine, scheduler.current());
    // The end.
    if (world.time_up()) {
      trace.event("time_limit");
      note_unfinished_kits(belief);
      break;
    }
    if (world.time() >= max_time) {
      trace.event("max_time");
      warnings.push_back(fmt::format("stopped at the maximum sim time {:.0f} s", max_time));
      stopped = "max_time";
      break;
    }
    if (opt.max_wall > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() >=
            opt.max_wall) {
      trace.event("max_wall", {{"max_wall", opt.max_wall}});
      warnings.push_back(fmt::format("stopped at t={:.2f} s: the run reached --max-wall {} s of "
                                     "wall-clock time",
                                     world.time(), opt.max_wall));
      stopped = "max_wall";
      break;
    }
    if (scheduler.done(trial) && (engine.idle() || StockPoster::only_stocking(engine))) break;
    if (!opt.quiet && std::fmod(world.time() + 1e-9, 30.0) < 0.0099)
      std::cerr << fmt::format("t={:.0f} s: {}\n", world.time(),
                               scheduler.current().empty() ? std::string("idle")
                                                           : scheduler.current());
  }

  // ---- scoring: the only ground-truth read ----
  std::vector<orders::Order> announced_orders;
  const metrics::TrialScore score =
      score_deliveries(world, belief, trial, colour_of, announced_orders, &warnings);

  metrics::RunResult r;
  r.order = opt.order;
  r.engine = opt.engine;
  r.seed = opt.seed;
  metrics::apply_score(r, score);
  // The yardstick: the same parts the cell was built from (sim::build_cell's plan_parts).
  const metrics::Achievable perfect =
      metrics::achievable_score(trial, orders::plan_parts(trial, opt.seed));
  r.achievable_score = perfect.score;
  r.lost_by_cause = metrics::lost_by_cause(score, perfect.game, belief.notes, unstable);
  std::vector<std::string> lost = belief.notes;
  for (const auto& o : trial.orders) {
    bool seen = false;
    for (const auto& a : announced_orders) seen = seen || a.id == o.id;
    if (!seen) lost.push_back(fmt::format("{}: never announced", o.id));
  }
  lost.insert(lost.end(), r.lost.begin(), r.lost.end());
  if (unstable) lost.push_back("the simulation became unstable; the run was stopped");
  r.lost = lost;
  r.warnings.insert(r.warnings.end(), warnings.begin(), warnings.end());
  for (const auto& w : world.warnings()) r.warnings.push_back(w);
  r.sim_time = world.time();
  r.cost = costs.cost;
  r.retries = static_cast<int>(engine.stats().retries);
  r.failed_commands = static_cast<int>(engine.stats().commands_failed);
  r.decisions = static_cast<long>(engine.stats().decisions);
  r.planning_time = selector.planning_time ? selector.planning_time() : 0.0;
  r.rollouts = selector.rollouts ? selector.rollouts() : 0;
  r.planned_decisions = selector.planned_decisions ? selector.planned_decisions() : 0;
  r.peak_rss_mb = peak_rss_mb();
  r.stopped = stopped;
  if (r.sim_time > 0) {
    r.arm1_busy = arm_busy.busy(1) / r.sim_time;
    r.arm2_busy = arm_busy.busy(2) / r.sim_time;
  }
  r.physics = opt.physics.to_json();
  r.kits = opt.methods.kits_at_once ? "at-once" : "one-at-a-time";
  r.stock_spare = opt.methods.stock_spare;
  r.flip_tries = opt.methods.flip_tries;
  r.reclaim = opt.methods.reclaim ? 1 : 0;
  r.recoveries = recoveries.counts();
  if (world.recoveries() > 0) r.recoveries["physics re-seat"] = world.recoveries();
  r.finalize();
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  trace.event("end", {{"score", r.score}, {"max_score", r.max_score}, {"success", r.success}});
  trace.close();
  return r;
}

}  // namespace raekit::domain
