#include <gtest/gtest.h>

#include "raekit/sim/mujoco.hpp"

using namespace raekit::sim;

TEST(Mujoco, CompilesFromStringAndReportsErrors) {
  auto m = compile_mjcf("<mujoco><worldbody><body name='b'><freejoint/><geom size='0.1'/></body>"
                        "</worldbody></mujoco>");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nbody, 2);
  EXPECT_GE(id_of(m.get(), mjOBJ_BODY, "b"), 0);
  EXPECT_THROW((void)id_of(m.get(), mjOBJ_BODY, "nope"), std::out_of_range);
  EXPECT_THROW((void)compile_mjcf("<mujoco><worldbody><bogus/></worldbody></mujoco>", "bad.xml"),
               MujocoError);
  auto d = make_data(m.get());
  for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
  EXPECT_LT(d->qpos[2], 0.0);  // it falls
  auto c = copy_data(m.get(), d.get());
  EXPECT_EQ(c->qpos[2], d->qpos[2]);
  EXPECT_EQ(take_warnings(d.get()), "");
}

TEST(Mujoco, ErrorHandlerThrowsInsteadOfExiting) {
  install_mujoco_handlers();
  EXPECT_THROW(mju_error("boom"), MujocoError);
}
