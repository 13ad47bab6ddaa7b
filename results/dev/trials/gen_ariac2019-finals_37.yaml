# raekit generate: profile ariac2019-finals seed 37; challenges: blackout
# - order_0, announced at 0 s: 1 shipment to any; 2 products: 1 gear_part, 1 piston_rod_part
# - sensor blackout after 1 products for 20 s
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 5
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: gear_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [-0.07, -0.09, 0]
          rpy: [0, 0, '-3*pi/4']
      part_1:
        type: order_part2
        pose:
          xyz: [0.09, -0.09, 0]
          rpy: [0, 0, 0.5395]

models_over_bins:
  bin1:
    models:
      disk_part:
        xyz_start: [0.165, 0.11, 0]
        xyz_end: [0.515, 0.51, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 3
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.295, 0.315, 0]
        xyz_end: [0.45, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      gear_part:
        xyz_start: [0.14, 0.06, 0]
        xyz_end: [0.44, 0.54, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 4
  bin4:
    models:
      gear_part:
        xyz_start: [0.25, 0.215, 0]
        xyz_end: [0.375, 0.355, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      gear_part:
        xyz_start: [0.2, 0.175, 0]
        xyz_end: [0.46, 0.34, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 2

belt_models:
  gasket_part:
    9.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -1.6433]

sensor_blackout:
  product_count: 1
  duration: 20

random_seed: 212
