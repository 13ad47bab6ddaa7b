#pragma once
// A small test scene shared by the render tests and the benchmark.
#include <string>

namespace raekit::render::test {

/// A grey plane, a red box under a downward-looking camera "top", green and blue boxes, a
/// falling free body; off-screen buffer 800x600.
inline const std::string kSceneXml = R"(
<mujoco model="render_test">
  <visual>
    <global offwidth="800" offheight="600"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.3 0.3" rgb2="0.4 0.4 0.4"
             width="64" height="64"/>
    <material name="grid" texture="grid" texrepeat="4 4"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="grid"/>
    <geom name="red" type="box" pos="0 0 0.2" size="0.3 0.3 0.2" rgba="1 0 0 1"/>
    <geom name="green" type="box" pos="1 0 0.2" size="0.2 0.2 0.2" rgba="0 1 0 1"/>
    <geom name="blue" type="box" pos="-1 0.5 0.2" size="0.2 0.2 0.2" rgba="0 0 1 1"/>
    <camera name="top" pos="0 0 2.5" xyaxes="1 0 0 0 1 0" fovy="45"/>
    <camera name="side" pos="0 -3 1" xyaxes="1 0 0 0 0.3 1"/>
    <body name="drop" pos="0.5 0.8 1">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" rgba="1 1 0 1"/>
    </body>
  </worldbody>
</mujoco>
)";

}  // namespace raekit::render::test
