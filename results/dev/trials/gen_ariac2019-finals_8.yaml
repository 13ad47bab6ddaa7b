# raekit generate: profile ariac2019-finals seed 8; challenges: belt-only-type
# - order_0, announced at 0 s: 1 shipment to any; 6 products: 3 disk_part, 3 gasket_part
# - belt-only type: gasket_part (1 per cycle, 8 cycles; none in the bins)
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 8
  model_type_aliases:
    order_part1: disk_part
    order_part2: gasket_part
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
          xyz: [0.02, -0.16, 0]
          rpy: [0, 0, 0]
      part_1:
        type: order_part2
        pose:
          xyz: [-0.07, -0.04, 0]
          rpy: [0, 0, 0.9659]
      part_2:
        type: order_part1
        pose:
          xyz: [-0.17, -0.25, 0]
          rpy: [0, 0, -2.8326]
      part_3:
        type: order_part1
        pose:
          xyz: [0.17, -0.22, 0]
          rpy: [0, 0, -2.8300]
      part_4:
        type: order_part2
        pose:
          xyz: [0.15, -0.01, 0]
          rpy: [0, 0, 2.1224]
      part_5:
        type: order_part2
        pose:
          xyz: [-0.11, 0.23, 0]
          rpy: [0, 0, 1.9564]

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.15, 0.175, 0]
        xyz_end: [0.5, 0.4, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 2
  bin2:
    models:
      disk_part:
        xyz_start: [0.29, 0.3, 0]
        xyz_end: [0.475, 0.515, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.11, 0.045, 0]
        xyz_end: [0.48, 0.345, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 5

belt_models:
  piston_rod_part:
    6.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -1.6858]
  gasket_part:
    15.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.3794]

random_seed: 653
