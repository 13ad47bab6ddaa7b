# default.yaml with uncertainty turned up: a grip lets go mid-transport with probability 0.3
# (a drop, then recovery), and a 10% faulty fraction.

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 0

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [any]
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
          rpy: [0, 0, 'pi/2']
      part_2:
        type: piston_rod_part
        pose:
          xyz: [-0.12, 0.0, 0]
          rpy: [0, 0, 0]
      part_3:
        type: gasket_part
        pose:
          xyz: [0.12, 0.05, 0]
          rpy: [0, 0, '-pi/4']

models_over_bins:
  bin3:
    models:
      gear_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      piston_rod_part:
        xyz_start: [0.15, 0.15, 0.0]
        xyz_end: [0.45, 0.45, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
      gasket_part:
        xyz_start: [0.15, 0.45, 0.0]
        xyz_end: [0.45, 0.45, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1

random_seed: 1

# Uncertainty turned up for the RAE vs RAE-Plan evaluation (scripts/evaluate).
raekit:
  faulty_fraction: 0.1
  grip_slip_prob: 0.3
  sensor_pos_noise: 0.001
  sensor_rot_noise: 0.01
  belt_speed: 0.2
  belt_jitter: 0.0
