<!-- The static ARIAC 2019 kitting cell (world frame, metres). Numbers follow
     include/raekit/sim/layout.hpp (the one source of truth); keep them in sync.
     Loadable on its own (no arms, no parts). The scene builder (src/sim/scene.cpp) replaces the
     comment markers @ARMS@, @PARTS@ and @ACTUATORS@ with the arms (scenes/arm.xml.in), the parts
     of one trial and the arm actuators (scenes/arm_actuators.xml.in).
     Collision bits: static cell geoms contype 1 / conaffinity 1; parts 1/1; arms 2/1 (they touch
     the cell and parts, not each other); moving belt surface and AGV trays 0/1 (they touch parts,
     not the cell nor the arms). -->
<mujoco model="raekit_cell">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.002" cone="elliptic" impratio="10" integrator="Euler">
    <flag multiccd="enable"/>
  </option>
  <size nconmax="1500" njmax="6000" nstack="3000000"/>
  <visual>
    <global offwidth="1920" offheight="1080" azimuth="160" elevation="-30"/>
    <quality shadowsize="4096" offsamples="4"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.35 0.35 0.35" specular="0.1 0.1 0.1"/>
    <map znear="0.01" zfar="60" shadowclip="6"/>
  </visual>

  <default>
    <geom solref="0.01 1" solimp="0.95 0.99 0.001" friction="1 0.005 0.0001"/>
    <default class="cell">
      <geom contype="1" conaffinity="1" condim="3"/>
    </default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
    <default class="carrier">
      <!-- moving surfaces that carry parts: the belt and the AGV trays -->
      <geom contype="0" conaffinity="1" condim="4" friction="1.2 0.01 0.0001"/>
    </default>
    <default class="part">
      <geom contype="1" conaffinity="1" condim="6" friction="1 0.01 0.0005" solref="0.008 1"
            solimp="0.95 0.99 0.001"/>
    </default>
    <default class="sensor">
      <geom contype="0" conaffinity="0" group="2" type="box" size="0.04 0.04 0.03"
            material="sensor"/>
    </default>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.65 0.78" rgb2="0.1 0.12 0.16"
             width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.42 0.43 0.45" rgb2="0.36 0.37 0.39"
             width="512" height="512" mark="edge" markrgb="0.3 0.3 0.32"/>
    <texture name="belt_tex" type="2d" builtin="checker" rgb1="0.08 0.08 0.09" rgb2="0.13 0.13 0.14"
             width="128" height="128"/>
    <material name="floor" texture="grid" texrepeat="16 16" reflectance="0.05"/>
    <material name="bin" rgba="0.35 0.42 0.55 1" specular="0.3" shininess="0.3"/>
    <material name="bin_floor" rgba="0.55 0.58 0.62 1" specular="0.2"/>
    <material name="stand" rgba="0.25 0.25 0.27 1"/>
    <material name="belt" texture="belt_tex" texrepeat="2 24" specular="0.1"/>
    <material name="belt_frame" rgba="0.6 0.6 0.62 1" specular="0.5" shininess="0.5"/>
    <material name="agv" rgba="0.9 0.5 0.1 1" specular="0.4" shininess="0.4"/>
    <!-- Slate, not green: the target ghosts drawn on it are green (right part), red, amber. -->
    <material name="tray" rgba="0.34 0.37 0.42 1" specular="0.3"/>
    <material name="rail" rgba="0.5 0.5 0.52 1" specular="0.6" shininess="0.6"/>
    <material name="sensor" rgba="0.15 0.15 0.2 1" specular="0.5"/>
    <material name="gear" rgba="0.25 0.7 0.3 1" specular="0.5" shininess="0.6"/>
    <material name="piston_rod" rgba="0.75 0.75 0.8 1" specular="0.8" shininess="0.8"/>
    <material name="gasket" rgba="0.2 0.4 0.85 1" specular="0.3"/>
    <material name="pulley" rgba="0.8 0.2 0.2 1" specular="0.5" shininess="0.5"/>
    <material name="disk" rgba="0.9 0.8 0.15 1" specular="0.5" shininess="0.5"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 8" dir="-0.2 0.1 -1" diffuse="0.6 0.6 0.6"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="key_bins" pos="1.5 0 4" dir="-0.4 0 -1" diffuse="0.4 0.4 0.4" cutoff="60"
           castshadow="false"/>
    <light name="key_belt" pos="2.5 0 4" dir="-0.3 0 -1" diffuse="0.3 0.3 0.3" cutoff="60"
           castshadow="false"/>
    <geom name="floor" class="cell" type="plane" size="30 30 0.1" material="floor"/>

    <!-- overview: from above and in front of the belt, 60 deg down onto (0.45, 0, 0.8): the six
         bins, both arms on their rails and both trays (y = +-3.35) fill a 4:3 frame. -->
    <camera name="overview" pos="3.05 0 5.3" xyaxes="0 1 0 -0.866 0 0.5" fovy="55"/>
    <camera name="bins" pos="2.6 0 3.4" xyaxes="0 1 0 -0.6787 0 0.7344" fovy="55"/>
    <camera name="bins_1_3" pos="1.3 -1.15 2.7" xyaxes="0 1 0 -0.7778 0 0.6285" fovy="55"/>
    <camera name="bins_4_6" pos="1.3 1.15 2.7" xyaxes="0 1 0 -0.7778 0 0.6285" fovy="55"/>
    <camera name="belt" pos="2.9 1.8 2.3" xyaxes="-0.7270 0.6866 0 -0.3361 -0.3559 0.8720"
            fovy="50"/>
    <camera name="tray1" pos="1.3 3.0 2" xyaxes="0 1 0 -0.7809 0 0.6247" fovy="45"/>
    <camera name="tray2" pos="1.3 -3.0 2" xyaxes="0 1 0 -0.7809 0 0.6247" fovy="45"/>
    <!-- Straight down onto each tray at its station (0.5 x 0.7 m, long side up the picture,
         the belt side on the right), just below the AGV's logical camera (z 1.72-1.78): 0.93 m
         above the tray, a 52 deg fovy frames 0.9 m, so a portrait viewport (2:3) shows the
         whole tray. The split view "trays" puts them side by side. -->
    <camera name="tray1_top" pos="0.3 3.0 1.68" xyaxes="1 0 0 0 1 0" fovy="52"/>
    <camera name="tray2_top" pos="0.3 -3.0 1.68" xyaxes="1 0 0 0 1 0" fovy="52"/>
    <camera name="arm1" pos="2.2 2.6 2.3" xyaxes="-0.6624 0.7491 0 -0.3417 -0.3022 0.8899"
            fovy="50"/>
    <camera name="arm2" pos="2.2 -2.6 2.3" xyaxes="0.6624 0.7491 0 -0.3417 0.3022 0.8899"
            fovy="50"/>

    <!-- Linear rails of the arms (visual): along y at x 0.3, the carriages ride at z 0.9. -->
    <geom name="rail1" class="visual" type="box" pos="0.3 0.92 0.43" size="0.1 1.35 0.43"
          material="rail"/>
    <geom name="rail2" class="visual" type="box" pos="0.3 -0.92 0.43" size="0.1 1.35 0.43"
          material="rail"/>

    <!-- Six bins 0.6 x 0.6 at x -0.3, floor top at z 0.72; walls 0.08 high just outside. -->
    <body name="bin1" pos="-0.3 -1.916 0">
      <geom class="cell" type="box" pos="0 0 0.71" size="0.3 0.3 0.01" material="bin_floor"/>
      <geom class="cell" type="box" pos="0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="-0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 -0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="visual" type="box" pos="0 0 0.35" size="0.28 0.28 0.35" material="stand"/>
    </body>
    <body name="bin2" pos="-0.3 -1.15 0">
      <geom class="cell" type="box" pos="0 0 0.71" size="0.3 0.3 0.01" material="bin_floor"/>
      <geom class="cell" type="box" pos="0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="-0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 -0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="visual" type="box" pos="0 0 0.35" size="0.28 0.28 0.35" material="stand"/>
    </body>
    <body name="bin3" pos="-0.3 -0.383 0">
      <geom class="cell" type="box" pos="0 0 0.71" size="0.3 0.3 0.01" material="bin_floor"/>
      <geom class="cell" type="box" pos="0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="-0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 -0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="visual" type="box" pos="0 0 0.35" size="0.28 0.28 0.35" material="stand"/>
    </body>
    <body name="bin4" pos="-0.3 0.383 0">
      <geom class="cell" type="box" pos="0 0 0.71" size="0.3 0.3 0.01" material="bin_floor"/>
      <geom class="cell" type="box" pos="0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="-0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 -0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="visual" type="box" pos="0 0 0.35" size="0.28 0.28 0.35" material="stand"/>
    </body>
    <body name="bin5" pos="-0.3 1.15 0">
      <geom class="cell" type="box" pos="0 0 0.71" size="0.3 0.3 0.01" material="bin_floor"/>
      <geom class="cell" type="box" pos="0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="-0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 -0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="visual" type="box" pos="0 0 0.35" size="0.28 0.28 0.35" material="stand"/>
    </body>
    <body name="bin6" pos="-0.3 1.916 0">
      <geom class="cell" type="box" pos="0 0 0.71" size="0.3 0.3 0.01" material="bin_floor"/>
      <geom class="cell" type="box" pos="0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="-0.31 0 0.76" size="0.01 0.32 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="cell" type="box" pos="0 -0.31 0.76" size="0.3 0.01 0.05" material="bin"/>
      <geom class="visual" type="box" pos="0 0 0.35" size="0.28 0.28 0.35" material="stand"/>
    </body>

    <!-- Conveyor belt along y at x 1.2, top at z 0.91, 0.65 wide, from y +4 to -4. The static
         frame is visual; the carrying surface is a long box on a slide joint driven at the belt
         velocity by belt_motor (sim::World wraps its position every 1.2 m, two boxes: the surface
         and its seams come back where they were, so the wrap changes no contact). The surface is
         19 boxes of 0.6 m (11.4 m): convex collision of a small part against one 11 m box is
         numerically unreliable. The boxes are 0.6 m deep (top at 0.91) because a cylinder that
         lands across a seam gets a sideways contact normal from the neighbouring box when its
         penetration is a noticeable fraction of the box's half-height (MuJoCo's convex collider
         measures depth along the line between the geoms' centres): 0.02 m deep boxes threw 12 of
         75 pulleys, gears and disks dropped from 0.1 m off the belt, 0.6 m deep ones none
         (WorldSlow.APartDroppedOntoTheBeltAnywhereLandsAndRides). -->
    <geom name="belt_visual" class="visual" type="box" pos="1.2 0 0.8995" size="0.325 4 0.01"
          material="belt"/>
    <geom name="belt_side_l" class="visual" type="box" pos="0.86 0 0.89" size="0.015 4.05 0.035"
          material="belt_frame"/>
    <geom name="belt_side_r" class="visual" type="box" pos="1.54 0 0.89" size="0.015 4.05 0.035"
          material="belt_frame"/>
    <geom class="visual" type="box" pos="1.2 3.7 0.44" size="0.3 0.05 0.44" material="stand"/>
    <geom class="visual" type="box" pos="1.2 0 0.44" size="0.3 0.05 0.44" material="stand"/>
    <geom class="visual" type="box" pos="1.2 -3.7 0.44" size="0.3 0.05 0.44" material="stand"/>
    <body name="belt" pos="1.2 0 0.9">
      <joint name="belt_drive" type="slide" axis="0 1 0" damping="0"/>
      <geom name="belt_surface_0" class="carrier" type="box" pos="0 -5.40 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_1" class="carrier" type="box" pos="0 -4.80 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_2" class="carrier" type="box" pos="0 -4.20 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_3" class="carrier" type="box" pos="0 -3.60 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_4" class="carrier" type="box" pos="0 -3.00 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_5" class="carrier" type="box" pos="0 -2.40 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_6" class="carrier" type="box" pos="0 -1.80 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_7" class="carrier" type="box" pos="0 -1.20 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_8" class="carrier" type="box" pos="0 -0.60 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_9" class="carrier" type="box" pos="0 0.00 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_10" class="carrier" type="box" pos="0 0.60 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_11" class="carrier" type="box" pos="0 1.20 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_12" class="carrier" type="box" pos="0 1.80 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_13" class="carrier" type="box" pos="0 2.40 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_14" class="carrier" type="box" pos="0 3.00 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_15" class="carrier" type="box" pos="0 3.60 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_16" class="carrier" type="box" pos="0 4.20 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_17" class="carrier" type="box" pos="0 4.80 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
      <geom name="belt_surface_18" class="carrier" type="box" pos="0 5.40 -0.29" size="0.325 0.3 0.3"
            mass="26" rgba="0 0 0 0"/>
    </body>
    <site name="belt_origin" pos="1.2 4 0.91" size="0.01" rgba="1 1 0 0.5" group="3"/>

    <!-- AGVs with kit trays (0.5 x 0.7, surface at z 0.75) at y +-3.0 (layout.hpp: 0.3 m nearer
         the rails than ARIAC's +-3.3, so each arm reaches its whole tray): slide joints along y,
         driven by velocity actuators agvN_motor; they drive away from the cell (agv1 +y, agv2 -y). -->
    <body name="agv1" pos="0.3 3.0 0">
      <joint name="agv1_drive" type="slide" axis="0 1 0" damping="0"/>
      <geom name="agv1_chassis" class="visual" type="box" pos="0 0 0.35" size="0.3 0.4 0.3"
            material="agv" mass="200"/>
      <geom class="visual" type="cylinder" pos="0.3 0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom class="visual" type="cylinder" pos="-0.3 0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom class="visual" type="cylinder" pos="0.3 -0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom class="visual" type="cylinder" pos="-0.3 -0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom name="kit_tray_1" class="carrier" type="box" pos="0 0 0.735" size="0.25 0.35 0.015"
            material="tray" mass="5"/>
      <geom class="carrier" type="box" pos="0.26 0 0.76" size="0.01 0.36 0.01" material="tray"
            mass="0.5"/>
      <geom class="carrier" type="box" pos="-0.26 0 0.76" size="0.01 0.36 0.01" material="tray"
            mass="0.5"/>
      <geom class="carrier" type="box" pos="0 0.36 0.76" size="0.25 0.01 0.01" material="tray"
            mass="0.5"/>
      <geom class="carrier" type="box" pos="0 -0.36 0.76" size="0.25 0.01 0.01" material="tray"
            mass="0.5"/>
      <site name="kit_tray_1" pos="0 0 0.75" size="0.01" rgba="0 1 0 0.5" group="3"/>
    </body>
    <body name="agv2" pos="0.3 -3.0 0">
      <joint name="agv2_drive" type="slide" axis="0 1 0" damping="0"/>
      <geom name="agv2_chassis" class="visual" type="box" pos="0 0 0.35" size="0.3 0.4 0.3"
            material="agv" mass="200"/>
      <geom class="visual" type="cylinder" pos="0.3 0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom class="visual" type="cylinder" pos="-0.3 0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom class="visual" type="cylinder" pos="0.3 -0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom class="visual" type="cylinder" pos="-0.3 -0.3 0.05" euler="0 1.5708 0" size="0.05 0.02"
            material="stand"/>
      <geom name="kit_tray_2" class="carrier" type="box" pos="0 0 0.735" size="0.25 0.35 0.015"
            material="tray" mass="5"/>
      <geom class="carrier" type="box" pos="0.26 0 0.76" size="0.01 0.36 0.01" material="tray"
            mass="0.5"/>
      <geom class="carrier" type="box" pos="-0.26 0 0.76" size="0.01 0.36 0.01" material="tray"
            mass="0.5"/>
      <geom class="carrier" type="box" pos="0 0.36 0.76" size="0.25 0.01 0.01" material="tray"
            mass="0.5"/>
      <geom class="carrier" type="box" pos="0 -0.36 0.76" size="0.25 0.01 0.01" material="tray"
            mass="0.5"/>
      <site name="kit_tray_2" pos="0 0 0.75" size="0.01" rgba="0 1 0 0.5" group="3"/>
    </body>

    <!-- Sensors (bodies + sites; the sensing logic is MuJoCo-free, src/sim/sensors.cpp). Names and
         poses match sim::default_cameras() etc.: each body's +x axis looks down. -->
    <body name="logical_camera_bin1" pos="-0.3 -1.916 1.72" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_bin1" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_bin2" pos="-0.3 -1.15 1.72" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_bin2" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_bin3" pos="-0.3 -0.383 1.72" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_bin3" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_bin4" pos="-0.3 0.383 1.72" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_bin4" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_bin5" pos="-0.3 1.15 1.72" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_bin5" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_bin6" pos="-0.3 1.916 1.72" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_bin6" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_belt" pos="1.2 3.0 1.91" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_belt" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_agv1" pos="0.3 3.0 1.75" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_agv1" size="0.01" group="3"/>
    </body>
    <body name="logical_camera_agv2" pos="0.3 -3.0 1.75" euler="0 1.5708 0">
      <geom class="sensor"/><site name="logical_camera_agv2" size="0.01" group="3"/>
    </body>
    <body name="quality_control_sensor_1" pos="0.3 3.0 1.65" euler="0 1.5708 0">
      <geom class="sensor" rgba="0.5 0.1 0.1 1"/><site name="quality_control_sensor_1" size="0.01" group="3"/>
    </body>
    <body name="quality_control_sensor_2" pos="0.3 -3.0 1.65" euler="0 1.5708 0">
      <geom class="sensor" rgba="0.5 0.1 0.1 1"/><site name="quality_control_sensor_2" size="0.01" group="3"/>
    </body>
    <body name="break_beam" pos="0.84 2.4 0.95">
      <geom class="sensor" size="0.02 0.02 0.04"/>
      <site name="break_beam" type="capsule" fromto="0 0 0 0.72 0 0" size="0.002"
            rgba="1 0 0 0.4" group="3"/>
    </body>

    <!-- @ARMS@ -->
    <!-- @PARTS@ -->
  </worldbody>

  <actuator>
    <velocity name="belt_motor" joint="belt_drive" kv="50000"/>
    <velocity name="agv1_motor" joint="agv1_drive" kv="50000"/>
    <velocity name="agv2_motor" joint="agv2_drive" kv="50000"/>
    <!-- @ACTUATORS@ -->
  </actuator>
</mujoco>
