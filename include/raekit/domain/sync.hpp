#pragma once
/// Reading a World into the belief after each of its steps: the clock, the sensor blackout and
/// proprioception (each arm's vacuum sensor, joints and cup position). Camera reports reach the
/// belief separately, through the run loop's subscription (exec::RunLoop). Shared by the run
/// (run.cpp) and by RAE-Plan's rollouts on their belief worlds (rollout.cpp).
#include "raekit/domain/belief.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::domain {

/// Sets the belief's time to `time` (a rollout's World keeps its own clock) and its blackout to
/// `blackout`, then each arm from `world` (Belief::set_arm, which also notes drops).
void sync_belief(Belief& belief, const sim::World& world, double time, bool blackout);

}  // namespace raekit::domain
