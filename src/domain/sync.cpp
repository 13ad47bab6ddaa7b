#include "raekit/domain/sync.hpp"

namespace raekit::domain {

void sync_belief(Belief& belief, const sim::World& world, double time, bool blackout) {
  belief.set_time(time);
  belief.set_blackout(blackout);
  for (int a = 0; a < 2; ++a) {
    const sim::ArmState st = world.arm_state(a);
    belief.set_arm(a + 1, world.gripping(a), st.q, world.tcp_pose(a).xyz);
  }
}

}  // namespace raekit::domain
