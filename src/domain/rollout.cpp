#include "raekit/domain/rollout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "raekit/domain/sync.hpp"
#include "raekit/exec/run_loop.hpp"

namespace raekit::domain {

const char* to_string(RolloutPhysics p) {
  return p == RolloutPhysics::kinematic ? "kinematic" : "full";
}

RolloutPhysics rollout_physics_from_string(const std::string& name) {
  if (name == "full") return RolloutPhysics::full;
  if (name == "kinematic") return RolloutPhysics::kinematic;
  throw std::invalid_argument("rollout physics '" + name + "': full or kinematic");
}

void KittingRolloutOptions::validate() const {
  world.validate();
  scene.validate();
  platform.validate();
  engine.validate();
  if (!std::isfinite(max_sim_s) || max_sim_s <= 0.0) {
    throw std::invalid_argument("KittingRolloutOptions: max_sim_s must be finite and > 0");
  }
  if (!std::isfinite(transfer_cost) || transfer_cost < 0.0) {
    throw std::invalid_argument("KittingRolloutOptions: transfer_cost must be finite and >= 0");
  }
}

double kitting_cost_to_go(const acting::Task& task, const Belief& belief, double transfer_cost) {
  auto slot_cost = [&](const Slot& sl) {
    if (sl.state != SlotState::Pending) return 0.0;
    for (int a = 1; a <= 2; ++a) {
      const BeliefPart* held = belief.arm(a).held > 0 ? belief.find(belief.arm(a).held) : nullptr;
      if (held && held->type == sl.product.type) return 0.5 * transfer_cost;
    }
    return transfer_cost;
  };
  auto kit_cost = [&](const Kit& k) {
    double h = 0.0;
    for (const Slot& sl : k.slots) h += slot_cost(sl);
    return h;
  };
  const auto& args = task.args;
  if (task.name == "fulfil_order" && !args.empty() && args[0].is_string()) {
    double h = 0.0;
    for (const Kit& k : belief.kits)
      if (k.live_for(args[0].as_string())) h += kit_cost(k);
    return h;
  }
  // The first (order, shipment[, slot]) run of arguments naming a kit of the belief.
  for (std::size_t j = 0; j + 1 < args.size(); ++j) {
    if (!args[j].is_string() || !args[j + 1].is_int()) continue;
    const Kit* k = belief.kit(args[j].as_string(), static_cast<int>(args[j + 1].as_int()));
    if (!k) continue;
    if (j + 2 < args.size() && args[j + 2].is_int()) {
      const auto slot = args[j + 2].as_int();
      if (slot < 0 || static_cast<std::size_t>(slot) >= k->slots.size()) return 0.0;
      return slot_cost(k->slots[static_cast<std::size_t>(slot)]);
    }
    return kit_cost(*k);
  }
  return 0.0;
}

sim::BeliefSnapshot snapshot_of(const Belief& belief, double horizon_s) {
  sim::BeliefSnapshot s;
  const double now = belief.time();
  for (const ExpectedArrival& a : belief.belt_prior(now, now + horizon_s))
    s.arrivals.push_back({a.type, a.mean - now, a.sd, a.pose});
  for (const DropSighting& d : belief.drop_sightings())
    if (!d.refuted) s.drops.push_back({d.type, d.at});
  for (const BeliefPart& p : belief.parts()) {
    sim::BelievedPart b;
    b.type = p.type;
    b.pose = p.pose;
    b.pose.xyz = belief.predicted(p);
    if (p.where == Where::Held && p.arm >= 1 && p.arm <= 2) b.held_by = p.arm - 1;
    b.faulty_known = p.faulty;  // a QC report; unreported parts are sampled from the prior
    b.faulty = p.faulty;
    s.parts.push_back(b);
  }
  for (int a = 0; a < 2; ++a) {
    s.arms[a] = belief.arm(a + 1).q;
    s.arms_known[a] = true;
  }
  return s;
}

namespace {

constexpr const char* kBeltCamera = "logical_camera_belt";

/// One rollout's cell: the belief world (owned, or a pool worker's reused one), its platform and
/// run loop, destroyed in reverse order.
struct Cell {
  std::shared_ptr<const sim::Cell> pool;  ///< the rollout cell the World is built over
  std::unique_ptr<sim::World> owned;
  sim::World* world = nullptr;
  std::unique_ptr<exec::CellPlatform> platform;
  std::unique_ptr<exec::RunLoop> loop;
  bool unstable = false;  ///< a step of its World went unstable
};

/// The nested engine's platform: forwards to the cell's CellPlatform and owns the cell.
class Forwarding final : public acting::Platform {
 public:
  explicit Forwarding(std::shared_ptr<Cell> cell) : cell_(std::move(cell)) {}
  acting::CommandId start(const acting::Command& c) override { return cell_->platform->start(c); }
  acting::CommandStatus status(acting::CommandId id) override {
    return cell_->platform->status(id);
  }
  void cancel(acting::CommandId id) override { cell_->platform->cancel(id); }

 private:
  std::shared_ptr<Cell> cell_;
};

/// A rollout cell and the collision model of its static cell (the platforms' motion planning).
struct PoolCell {
  std::shared_ptr<const sim::Cell> cell;
  std::shared_ptr<const motion::CollisionModel> collision;
};

/// The rollout cells, one per pool capacity, compiled on first use and shared by all workers
/// (read-only models), each with its collision model (built once instead of by every rollout's
/// platform: immutable, thread-safe). Which worker builds one first changes nothing: a cell is a
/// function of its capacity and the scene options, its collision model of the cell's model.
class PoolCells {
 public:
  PoolCells(sim::SceneOptions scene, exec::PlatformOptions platform)
      : scene_(std::move(scene)), platform_(std::move(platform)) {}
  PoolCell get(const sim::PoolCapacity& capacity) {
    std::lock_guard<std::mutex> lock(mutex_);
    PoolCell& c = cells_[capacity];
    if (!c.cell) {
      c.cell = std::make_shared<const sim::Cell>(sim::build_pool_cell(capacity, scene_));
      c.collision = exec::collision_model_for(c.cell->model.get(), platform_);
    }
    return c;
  }

 private:
  sim::SceneOptions scene_;
  exec::PlatformOptions platform_;
  std::mutex mutex_;
  std::map<sim::PoolCapacity, PoolCell> cells_;
};

/// Each pool worker's World over the rollout cell it used last, built on the first rollout over
/// a cell and reset for every later one (a World's mjData costs a large part of a rollout to
/// allocate; a reset a fraction of that: 0.16 against 0.06 s at final_01's size). One per worker,
/// and dropped before another is built: a World's constraint buffers grow with the square of its
/// bodies (tens of MB at ARIAC sizes), and a rebuild when the pool changes costs a fraction of one
/// rollout. Which World a worker has changes no result: a reset World is bit-identical to a new
/// one. Only worker w ever touches slot w; the mutex guards the map itself.
class WorkerWorlds {
 public:
  struct Slot {
    std::shared_ptr<const sim::Cell> cell;  ///< the World's model and registry
    std::unique_ptr<sim::World> world;
  };
  /// Worker `worker`'s World if it was built over `cell`; otherwise its World (over another
  /// cell) is destroyed, to free its buffers before the next one is built, and nullptr returned.
  sim::World* find(std::size_t worker, const sim::Cell* cell) {
    std::unique_ptr<sim::World> old;  // destroyed outside the lock
    std::lock_guard<std::mutex> lock(mutex_);
    Slot& s = worlds_[worker];
    if (s.cell.get() == cell && s.world) return s.world.get();
    old = std::move(s.world);
    s.cell.reset();
    return nullptr;
  }
  void put(std::size_t worker, Slot slot) {
    std::lock_guard<std::mutex> lock(mutex_);
    worlds_[worker] = std::move(slot);
  }

 private:
  std::mutex mutex_;
  std::map<std::size_t, Slot> worlds_;
};

}  // namespace

planning::RolloutFn make_kitting_rollout(orders::Trial trial,
                                         const acting::MethodLibrary& library,
                                         KittingRolloutOptions options) {
  options.validate();
  auto worlds = std::make_shared<WorkerWorlds>();
  auto cells = std::make_shared<PoolCells>(options.scene, options.platform);
  auto factory = [trial = sim::rollout_trial(trial), options, worlds, cells](
                     acting::State& state, const planning::RolloutRequest& request) {
    Belief& belief = acting::state_as<Belief>(state);
    sim::BeliefWorldOptions wo = options.world;
    wo.seed = request.seed;
    wo.world.kinematic = options.physics == RolloutPhysics::kinematic;
    auto cell = std::make_shared<Cell>();
    // The belief world: from the cloned belief only (snapshot_of), never from the run's World,
    // over a rollout cell sized from the same snapshot (never from the true parts).
    const sim::BeliefSnapshot snap = snapshot_of(belief, options.max_sim_s);
    const PoolCell pc = cells->get(sim::pool_capacity(snap, wo.sample_arrivals));
    const std::shared_ptr<const sim::Cell>& pool = pc.cell;
    cell->pool = pool;
    sim::World* reused = options.reuse_worlds ? worlds->find(request.worker, pool.get()) : nullptr;
    if (reused) {
      sim::reset_belief_world(*reused, pool->parts, trial, snap, wo);
      cell->world = reused;
    } else {
      auto w = sim::make_belief_world(pool->model, pool->parts, trial, snap, wo);
      cell->world = w.get();
      if (options.reuse_worlds) worlds->put(request.worker, {pool, std::move(w)});
      else cell->owned = std::move(w);
    }
    exec::PlatformOptions po = options.platform;
    po.seed = request.seed;
    cell->platform = std::make_unique<exec::CellPlatform>(*cell->world, po, pc.collision);
    cell->loop = std::make_unique<exec::RunLoop>(*cell->world, *cell->platform);
    // Open loop for the bin and tray cameras, but QC reports reach the rollout's belief (a
    // sampled faulty part is found and thrown away as in the cell), and so do the belt camera's
    // and the break beam's (a sampled arrival is seen, and can be waited for and caught).
    const double t0 = belief.time();
    const double w0 = cell->world->time();
    // Reports are stamped with the rollout World's time: moved to the belief's clock.
    cell->loop->subscribe([&belief, t0, w0](const std::vector<sim::SensorReport>& reports) {
      std::vector<sim::SensorReport> fed;
      for (const auto& r : reports) {
        if (r.kind == sim::SensorKind::LogicalCamera && r.sensor != kBeltCamera) continue;
        fed.push_back(r);
        fed.back().time += t0 - w0;
      }
      if (!fed.empty()) belief.observe(fed);
    });
    sim::World* w = cell->world;
    planning::SimulatedPlatform sim;
    sim.platform = std::make_unique<Forwarding>(cell);
    sim.sim_time = [w, w0] { return w->time() - w0; };
    // One engine step per control period, as in run_order; the rollout's belief gets
    // proprioception and time, not camera reports (open loop: see docs/rae_plan.md).
    sim.advance = [cell_raw = cell.get(), &belief, t0, w0] {
      if (cell_raw->loop->step() == sim::StepStatus::Unstable) cell_raw->unstable = true;
      const sim::World& world = *cell_raw->world;
      sync_belief(belief, world, t0 + world.time() - w0, false);
    };
    // The rollout's World does not recover (WorldOptions::recover is the run's): an unstable
    // step ends the rollout as a failure at once.
    sim.broken = [cell_raw = cell.get()] {
      return cell_raw->unstable ? std::string("the simulation became unstable") : std::string();
    };
    sim.keep_alive = cell;
    return sim;
  };
  planning::EngineRolloutOptions eo = options.engine;
  if (!eo.cost_to_go) {
    eo.cost_to_go = [cost = options.transfer_cost](const acting::Task& task,
                                                   const acting::State& state) {
      return kitting_cost_to_go(task, acting::state_as<Belief>(state), cost);
    };
  }
  const double period = options.world.world.control_period;
  eo.max_steps = std::min<std::size_t>(
      eo.max_steps, static_cast<std::size_t>(std::ceil(options.max_sim_s / period)) + 1);
  return planning::make_engine_rollout(library, std::move(factory), eo);
}

}  // namespace raekit::domain
