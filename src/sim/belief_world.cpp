#include "raekit/sim/belief_world.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "raekit/common/random.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::sim {

namespace {

double uniform(std::uint64_t seed, std::uint64_t i) {
  return to_unit(derive_seed(seed, 0x62656c6965665721ULL, i));
}

// Streams of the belief world's draws, apart from the faulty flags' (index = registry index).
constexpr std::uint64_t kArrivalStream = 1ULL << 40, kDropStream = 2ULL << 40;

/// Standard normal by Box-Muller from two uniforms of stream `i`.
double normal(std::uint64_t seed, std::uint64_t i) {
  const double u1 = 1.0 - uniform(seed, 2 * i), u2 = uniform(seed, 2 * i + 1);  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

void BeliefWorldOptions::validate() const {
  if (!(faulty_prior <= 1.0)) throw std::invalid_argument("BeliefWorldOptions: faulty_prior > 1");
  if (!(drop_region_prior >= 0.0 && drop_region_prior <= 1.0)) {
    throw std::invalid_argument("BeliefWorldOptions: drop_region_prior must be in [0, 1]");
  }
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
  // The file's parts (bins, belt schedule, faulty list, spawns) are ground truth: a World does
  // not read them (the registry is its parts), and a rollout must not carry them either.
  t.bins.clear();
  t.belt.clear();
  t.faulty.clear();
  t.faulty_locs.clear();
  t.spawns.clear();
  return t;
}

PoolCapacity pool_capacity(const BeliefSnapshot& snapshot, bool arrivals) {
  std::map<std::string, int> need;
  for (const BelievedPart& p : snapshot.parts) ++need[p.type];
  if (arrivals)
    for (const ExpectedBeltPart& a : snapshot.arrivals) ++need[a.type];
  PoolCapacity cap;
  for (const auto& [type, n] : need) {
    int c = 1;
    while (c < n) c *= 2;
    cap[type] = c;
  }
  return cap;
}

Cell build_pool_cell(const PoolCapacity& capacity, const SceneOptions& opts) {
  std::vector<PartSpec> specs;
  for (const auto& [type, count] : capacity) {
    if (count < 0)
      throw std::invalid_argument(fmt::format("pool of {}: negative count {}", type, count));
    for (int k = 0; k < count; ++k) {
      PartSpec s;
      s.name = fmt::format("{}_pool_{}", type, k);
      s.type = type;  // build_scene throws for an unknown type
      s.pose = park_pose(static_cast<int>(specs.size()));  // its own staging spot (build_scene)
      specs.push_back(std::move(s));
    }
  }
  return build_cell(specs, opts);
}

namespace {

constexpr double kGripSettle = 0.2;  ///< s of physics for held parts' suction to engage

/// The registry and World options of a belief world: believed parts matched to registry bodies,
/// hidden faulty flags sampled, expected belt arrivals and suspected drop regions sampled, the arms
/// at the measured configurations.
struct Prepared {
  PartRegistry reg;
  std::vector<int> believed_of;  ///< registry index -> believed part or -1
  std::vector<bool> arriving;    ///< registry index -> spawns later (a sampled belt arrival)
  bool holds = false;            ///< an arm holds a believed part (suction on, kGripSettle run)
  orders::Trial trial;           ///< rollout_trial plus the sampled drop regions
  WorldOptions wo;
};

Prepared prepare(const PartRegistry& registry, const orders::Trial& trial,
                 const BeliefSnapshot& snapshot, const BeliefWorldOptions& options,
                 BeliefWorldInfo& out) {
  options.validate();
  out = {};
  const double prior =
      options.faulty_prior >= 0.0 ? options.faulty_prior : trial.raekit.faulty_fraction;

  // Believed parts take the registry's bodies of their type in belief order (the lowest free
  // index). Nothing else of a body is read: a pool body has no pose or history to match by, and a
  // registry with poses (the true cell's) must not steer the pairing either.
  const std::size_t n = registry.parts.size();
  Prepared p;
  p.believed_of.assign(n, -1);
  out.matched.assign(snapshot.parts.size(), -1);
  // Per type, the next registry index to look at (bodies are taken in index order).
  std::map<std::string, std::size_t> next;
  const auto take = [&](const std::string& type) -> int {
    std::size_t& i = next[type];
    while (i < n && registry.parts[i].type != type) ++i;
    if (i >= n) return -1;
    return static_cast<int>(i++);
  };
  for (std::size_t b = 0; b < snapshot.parts.size(); ++b) {
    out.matched[b] = take(snapshot.parts[b].type);
    if (out.matched[b] >= 0) p.believed_of[out.matched[b]] = static_cast<int>(b);
    else ++out.unplaced;
  }

  // Hidden flags from the prior (or what QC told us); nothing spawns later but the sampled
  // arrivals below (the file's belt schedule is not the agent's to know).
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
    // Whatever the registry says of a body's past or future is dropped (a pool body has none;
    // a registry with a schedule must not leak it): parked unless believed, no spawn, no colour.
    e.spawn_pose = e.park_pose;
    e.spawn_time = std::numeric_limits<double>::infinity();
    e.from_belt = false;
    e.colour.clear();
    e.starts_parked = b < 0;
  }

  // World time when the rollout starts (the belief's "now"): after settling and gripping.
  for (const BelievedPart& bp : snapshot.parts) p.holds = p.holds || bp.held_by >= 0;
  const double start = options.settle_s + (p.holds ? kGripSettle : 0.0);

  // Expected belt arrivals onto the next free bodies of their type, at a time drawn from the
  // prior given that it has not arrived yet.
  p.arriving.assign(n, false);
  out.arrivals.assign(snapshot.arrivals.size(), -1.0);
  for (std::size_t j = 0; options.sample_arrivals && j < snapshot.arrivals.size(); ++j) {
    const ExpectedBeltPart& a = snapshot.arrivals[j];
    const int body = take(a.type);
    if (body < 0) {
      ++out.unplaced;
      continue;
    }
    double t = -1.0;
    for (int k = 0; k < 8 && t < 0.0; ++k)
      t = a.mean_s + a.sd_s * normal(options.seed, kArrivalStream + 8 * j + k);
    t = std::max(t, 0.0);
    PartEntry& e = p.reg.parts[body];
    e.from_belt = true;
    e.spawn_time = start + t;
    e.spawn_pose = a.pose;
    e.spawn_pose.xyz.y() = 0.0;
    e.spawn_pose.xyz += layout::belt_origin();
    e.starts_parked = true;
    p.arriving[body] = true;
    out.arrivals[j] = e.spawn_time;
  }

  // Suspected drop spots as drop regions, each with the prior probability.
  p.trial = rollout_trial(trial);
  for (std::size_t k = 0; k < snapshot.drops.size(); ++k) {
    if (!(options.drop_region_prior > 0.0) ||
        uniform(options.seed, kDropStream + k) >= options.drop_region_prior)
      continue;
    const SuspectedDrop& d = snapshot.drops[k];
    orders::DropRegion r;
    r.name = fmt::format("suspected_drop_{}", k);
    r.frame = "world";
    r.type = d.type;
    r.min = d.at + Eigen::Vector3d(-0.15, -0.15, -0.25);
    r.max = d.at + Eigen::Vector3d(0.15, 0.15, 0.1);
    r.release_in_place = true;
    p.trial.drops.push_back(std::move(r));
    ++out.drop_regions;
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
    if (p.arriving[i]) {
      world.debug_park_part(e.name);  // spawns at its sampled arrival time
      continue;
    }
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
  for (const BelievedPart& bp : snapshot.parts)
    if (bp.held_by >= 0) world.set_suction(bp.held_by, true);
  if (p.holds) (void)world.run_for(kGripSettle);  // prepare() counted this in the start time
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
  World& world = make(p.reg, p.trial, p.wo);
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
