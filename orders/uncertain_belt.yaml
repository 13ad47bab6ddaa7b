# A choice between the belt and a bin, with belt timing turned up. agv1's kit (arm1) needs two
# gears and a piston rod. Gears come on the belt every 12 s with 5 s (std dev) of arrival jitter,
# and two sit in bin 3, at the far end of arm1's rail. The order is announced at 20 s, when the
# first belt gears are on their way: get_part(1, gear) can wait for a belt gear near the tray
# (m_from_belt) or fetch one from bin 3 (m_from_bin, about 2.6 m of rail each way), and a gear
# arm1 cannot catch may come through arm2 (m_relay). Which belt gears are in reach at each choice
# depends on the jitter; a belt gear caught late is missed. Grips slip with probability 0.05, 10%
# of the parts are faulty.

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 12

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 20.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.1, -0.2, 0]
          rpy: [0, 0, 0]
      part_1:
        type: gear_part
        pose:
          xyz: [-0.1, -0.2, 0]
          rpy: [0, 0, 0]
      part_2:
        type: piston_rod_part
        pose:
          xyz: [0.0, 0.15, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin3:
    models:
      gear_part:
        xyz_start: [0.2, 0.3, 0.0]
        xyz_end: [0.4, 0.3, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.15, 0.15, 0.0]
        xyz_end: [0.45, 0.45, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1

belt_models:
  gear_part:
    12.0:
      pose:
        xyz: [0.0, 0.0, 0.0]
        rpy: [0, 0, 0]

random_seed: 1

# Uncertainty turned up for the RAE vs RAE-Plan evaluation (scripts/evaluate).
raekit:
  faulty_fraction: 0.1
  grip_slip_prob: 0.05
  sensor_pos_noise: 0.001
  sensor_rot_noise: 0.01
  belt_speed: 0.2
  belt_jitter: 5.0
