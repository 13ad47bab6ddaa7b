#include "raekit/sim/belief_world.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "raekit/sim/layout.hpp"

namespace raekit::sim {

namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64 (sim does not depend on planning)
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double uniform(std::uint64_t seed, std::uint64_t i) {
  return static_cast<double>(mix(mix(seed ^ 0x62656c6965665721ULL) ^ i) >> 11) * 0x1.0p-53;
}

}  // namespace

void BeliefWorldOptions::validate() const {
  if (!(faulty_prior <= 1.0)) throw std::invalid_argument("BeliefWorldOptions: faulty_prior > 1");
  if (!std::isfinite(settle_s) || settle_s < 0.0) {
    throw std::invalid_argument("BeliefWorldOptions: settle_s must be finite and >= 0");
  }
  world.validate();
}

orders::Trial rollout_trial(const orders::Trial& trial) {
  orders::Trial t = trial;
  t.orders.clear();
  t.drops.clear();
  t.blackout.reset();
  t.time_limit = -1.0;
  return t;
}

namespace {

/// The registry and World options of a belief world: believed parts matched to registry bodies,
/// hidden faulty flags sampled, nothing spawning later, the arms at the measured configurations.
struct Prepared {
  PartRegistry reg;
  std::vector<int> believed_of;  ///< registry index -> believed part or -1
  WorldOptions wo;
};

Prepared prepare(const PartRegistry& registry, const orders::Trial& trial,
                 const BeliefSnapshot& snapshot, const BeliefWorldOptions& options,
                 BeliefWorldInfo& out) {
  options.validate();
  out = {};
  const double prior =
      options.faulty_prior >= 0.0 ? options.faulty_prior : trial.raekit.faulty_fraction;

  // Match believed parts to registry bodies of the same type: the nearest unused spawn pose
  // (ties: the lowest index), in belief order.
  const std::size_t n = registry.parts.size();
  Prepared p;
  p.believed_of.assign(n, -1);
  out.matched.assign(snapshot.parts.size(), -1);
  for (std::size_t b = 0; b < snapshot.parts.size(); ++b) {
    const BelievedPart& bp = snapshot.parts[b];
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const PartEntry& e = registry.parts[i];
      if (e.type != bp.type || p.believed_of[i] >= 0) continue;
      const double d = (e.spawn_pose.xyz - bp.pose.xyz).norm();
      if (d < best) {
        best = d;
        out.matched[b] = static_cast<int>(i);
      }
    }
    if (out.matched[b] >= 0) p.believed_of[out.matched[b]] = static_cast<int>(b);
  }

  // Hidden flags from the prior (or what QC told us); nothing spawns later (future belt
  // arrivals are unknown to the agent).
  p.reg = registry;
  out.faulty.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    PartEntry& e = p.reg.parts[i];
    const int b = p.believed_of[i];
    if (b >= 0 && snapshot.parts[b].faulty_known) {
      e.faulty = snapshot.parts[b].faulty;
    } else {
      e.faulty = prior > 0.0 && uniform(options.seed, i) < prior;
    }
    out.faulty[i] = e.faulty;
    e.spawn_time = std::numeric_limits<double>::infinity();
    e.starts_parked = b < 0;
  }

  p.wo = options.world;
  p.wo.seed = options.seed;
  p.wo.sensors = options.sensors;
  // The arms start at rest where they were measured (an unknown arm at home).
  std::array<ArmVector, 2> arms{p.wo.home, p.wo.home};
  for (int a = 0; a < 2; ++a)
    if (snapshot.arms_known[a]) arms[a] = snapshot.arms[a];
  p.wo.initial_arms = arms;
  return p;
}

/// Parts at their believed poses (unbelieved ones parked), held parts gripped.
void place(World& world, const Prepared& p, const BeliefSnapshot& snapshot,
           const BeliefWorldOptions& options, BeliefWorldInfo& out) {
  if (options.settle_s > 0.0) (void)world.run_for(options.settle_s);
  for (std::size_t i = 0; i < p.reg.parts.size(); ++i) {
    const PartEntry& e = p.reg.parts[i];
    const int b = p.believed_of[i];
    if (b < 0) {
      world.debug_place_part(e.name, e.park_pose);
      ++out.parked;
      continue;
    }
    const BelievedPart& bp = snapshot.parts[b];
    Pose pose = bp.pose;
    if (bp.held_by >= 0) {
      // Under the cup, its top face within the cup's contact margin (the part's origin is its
      // bottom centre), where a held part hangs: the suction engages. An overlap makes the
      // contact push it away (a drop in every rollout). The belief's xy offset is kept when it
      // is plausible (the camera saw it under the cup).
      const Eigen::Vector3d cup = world.tcp_pose(bp.held_by).xyz;
      if ((pose.xyz - cup).head<2>().norm() > 0.05) pose.xyz.head<2>() = cup.head<2>();
      pose.xyz.z() = cup.z() - layout::part_height(bp.type) - (layout::kCupMargin - 0.0005);
    }
    world.debug_place_part(e.name, pose);
  }
  bool grip = false;
  for (const BelievedPart& bp : snapshot.parts) {
    if (bp.held_by >= 0) {
      world.set_suction(bp.held_by, true);
      grip = true;
    }
  }
  if (grip) (void)world.run_for(0.2);
  for (int a = 0; a < 2; ++a) out.gripping[a] = world.gripping(a);
}

/// Prepares the registry and options, gets a World from `make` (built or reset: timed as
/// build_s), then places the believed parts (setup_s).
template <typename Make>
World& set_up(const PartRegistry& registry, const orders::Trial& trial,
              const BeliefSnapshot& snapshot, const BeliefWorldOptions& options,
              BeliefWorldInfo* info, Make make) {
  using Clock = std::chrono::steady_clock;
  BeliefWorldInfo local;
  BeliefWorldInfo& out = info ? *info : local;
  Prepared p = prepare(registry, trial, snapshot, options, out);
  const auto t0 = Clock::now();
  World& world = make(p.reg, rollout_trial(trial), p.wo);
  const auto t1 = Clock::now();
  out.build_s = std::chrono::duration<double>(t1 - t0).count();
  place(world, p, snapshot, options, out);
  out.setup_s = std::chrono::duration<double>(Clock::now() - t1).count();
  return world;
}

}  // namespace

std::unique_ptr<World> make_belief_world(ModelPtr model, const PartRegistry& registry,
                                         const orders::Trial& trial,
                                         const BeliefSnapshot& snapshot,
                                         const BeliefWorldOptions& options,
                                         BeliefWorldInfo* info) {
  std::unique_ptr<World> world;
  (void)set_up(registry, trial, snapshot, options, info,
               [&](const PartRegistry& reg, const orders::Trial& t,
                   const WorldOptions& wo) -> World& {
                 world = std::make_unique<World>(std::move(model), reg, t, wo);
                 return *world;
               });
  return world;
}

void reset_belief_world(World& world, const PartRegistry& registry, const orders::Trial& trial,
                        const BeliefSnapshot& snapshot, const BeliefWorldOptions& options,
                        BeliefWorldInfo* info) {
  (void)set_up(registry, trial, snapshot, options, info,
               [&](const PartRegistry& reg, const orders::Trial& t,
                   const WorldOptions& wo) -> World& {
                 world.reset(reg, t, wo);
                 return world;
               });
}

}  // namespace raekit::sim
