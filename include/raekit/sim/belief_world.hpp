#pragma once
/// A World built from what the agent believes, not from ground truth: the clone a RAE-Plan
/// rollout simulates in. It is built over a rollout cell (build_pool_cell): the static cell plus
/// a pool of bodies per part type sized from the belief alone (pool_capacity), so that neither
/// the true part list nor its count can shape a rollout. Believed parts take the pool's bodies of
/// their type in belief order and are placed at their believed poses; every pool body not
/// believed is parked at its staging spot; hidden faulty flags are sampled from a prior with the
/// rollout's seed, and grip slips come from the World's own seeded PRNG. Future belt arrivals the
/// agent expects are sampled (their times from the belief's normal prior) onto free bodies of
/// their type, and each spot where a grip was lost becomes a drop region with a prior
/// probability. The arms start at rest at the measured configurations. A World can be reused
/// across rollouts (reset_belief_world: World::reset instead of a new mjData).
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "raekit/common/pose.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/mujoco.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::sim {

/// One believed part.
struct BelievedPart {
  std::string type;
  Pose pose;               ///< believed world pose now (belt parts: predicted to now)
  int held_by = -1;        ///< arm 0..1 whose cup holds it, -1 = none
  bool faulty_known = false;  ///< a QC sensor reported it (then `faulty` is its flag)
  bool faulty = false;
};

/// A belt arrival the agent expects (its belt prior), relative to now.
struct ExpectedBeltPart {
  std::string type;
  double mean_s = 0.0;  ///< s from now (may be < 0: expected already, not seen yet)
  double sd_s = 0.0;    ///< s
  Pose pose;            ///< in the belt frame; y is ignored (it comes onto the belt's start)
};

/// A spot where a grip was lost unexpectedly and not refuted since: maybe a drop region.
struct SuspectedDrop {
  std::string type;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  ///< the cup position at the loss (world)
};

/// The agent's belief as the belief world needs it.
struct BeliefSnapshot {
  std::vector<BelievedPart> parts;
  std::vector<ExpectedBeltPart> arrivals;  ///< future belt arrivals, expected
  std::vector<SuspectedDrop> drops;        ///< suspected drop regions
  std::array<ArmVector, 2> arms{};       ///< measured joint configurations
  std::array<bool, 2> arms_known{false, false};  ///< false: the arm starts at home
};

/// Options of make_belief_world.
struct BeliefWorldOptions {
  std::uint64_t seed = 1;       ///< faulty sampling, the World's PRNG and sensor noise
  /// Prior probability that a part not checked by QC is faulty; < 0: the trial's
  /// raekit.faulty_fraction.
  double faulty_prior = -1.0;
  /// Simulated seconds of physics before the parts are placed (0: none). The arms start at the
  /// measured configurations (WorldOptions::initial_arms), so nothing needs to settle.
  double settle_s = 0.0;
  bool sensors = false;         ///< run the SensorSuite (kitting rollouts: on, for `sense`)
  /// Sample the snapshot's expected belt arrivals: each spawns on the belt's start at a time
  /// drawn from N(mean, sd) given that it is not in the past (clamped to now after 8 draws).
  bool sample_arrivals = true;
  /// Probability that a suspected drop spot is a drop region in a rollout (drawn per spot by the
  /// seed): a held part of its type within 0.15 m (xy) of the spot, from 0.25 m below to 0.1 m
  /// above it, is let go there, once (as ARIAC's regions). 0: none.
  double drop_region_prior = 0.5;
  WorldOptions world = {};      ///< the rest of the World's options (seed/sensors overridden)

  /// Throws std::invalid_argument for a prior above 1, a drop_region_prior outside [0, 1], a
  /// negative or non-finite settle_s, or invalid world options.
  void validate() const;
};

/// What make_belief_world did.
struct BeliefWorldInfo {
  std::vector<int> matched;      ///< registry index per believed part, -1: no free body of its type
  std::vector<bool> faulty;      ///< the sampled (or known) flag per registry part
  int parked = 0;                ///< registry parts neither believed nor arriving (parked)
  /// Believed parts and sampled arrivals that found no free body of their type (0 over the pool
  /// of pool_capacity(snapshot)).
  int unplaced = 0;
  std::array<bool, 2> gripping{false, false};  ///< held parts the cup really grips after settling
  /// Per snapshot arrival: the sampled spawn time (World seconds), or -1 (no free body of its
  /// type, or sample_arrivals off).
  std::vector<double> arrivals;
  int drop_regions = 0;          ///< suspected drops made drop regions
  double build_s = 0.0;          ///< wall seconds of the World constructor (or reset)
  double setup_s = 0.0;          ///< wall seconds of placing, settling and gripping
};

/// The trial as a rollout sees it: no announcements, drop regions, blackout or time limit
/// (hidden or irrelevant to a rollout), none of the file's parts (bins, belt, faulty list,
/// spawns: ground truth); the raekit settings (belt speed, slips, noise) kept. The belief world
/// adds its sampled drop regions to it.
[[nodiscard]] orders::Trial rollout_trial(const orders::Trial& trial);

/// Bodies per part type of a rollout cell (types with none are absent).
using PoolCapacity = std::map<std::string, int>;

/// The bodies a belief world over `snapshot` needs, from the snapshot alone: per type, its
/// believed parts plus (with `arrivals`, i.e. BeliefWorldOptions::sample_arrivals) its expected
/// belt arrivals, rounded up to a power of two. Rounding up lets one rollout cell, and a
/// worker's World over it, serve the beliefs of many decisions (a type's pool changes only when
/// its count outgrows its bucket) at the cost of at most as many parked bodies as used ones.
[[nodiscard]] PoolCapacity pool_capacity(const BeliefSnapshot& snapshot, bool arrivals = true);

/// A rollout cell: the static cell (scenes/) with `capacity` free bodies of each type, named
/// "<type>_pool_<k>" (types in name order, k from 0), each at its staging spot, none faulty,
/// none spawning. Nothing of a trial is in it. Throws std::invalid_argument for an unknown type
/// or a negative count, or what build_cell throws.
[[nodiscard]] Cell build_pool_cell(const PoolCapacity& capacity, const SceneOptions& opts = {});

/// Builds the belief world over the shared `model` (built for `registry`: a rollout cell's pool,
/// build_pool_cell). Only the registry's types and order are read: believed parts take, in
/// belief order, the lowest-index free body of their type; sampled arrivals the next free ones.
/// Throws std::invalid_argument for invalid options.
[[nodiscard]] std::unique_ptr<World> make_belief_world(ModelPtr model,
                                                       const PartRegistry& registry,
                                                       const orders::Trial& trial,
                                                       const BeliefSnapshot& snapshot,
                                                       const BeliefWorldOptions& options,
                                                       BeliefWorldInfo* info = nullptr);

/// The same belief world in an existing `world` (built over the same model and `registry`, e.g.
/// one per rollout worker), by World::reset: bit-identical to make_belief_world with the same
/// arguments, without the cost of a new mjData. Throws std::invalid_argument for invalid
/// options or a World of another registry.
void reset_belief_world(World& world, const PartRegistry& registry, const orders::Trial& trial,
                        const BeliefSnapshot& snapshot, const BeliefWorldOptions& options,
                        BeliefWorldInfo* info = nullptr);

}  // namespace raekit::sim
