# raekit generate: profile ariac2019-finals seed 19; challenges: faulty, flipped
# - order_0, announced at 0 s: 1 shipment to agv1; 6 products: 4 disk_part, 2 pulley_part
# - faulty: disk_part_67, disk_part_110
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 5
  model_type_aliases:
    order_part1: pulley_part
    order_part2: disk_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0.12, -0.06, 0]
          rpy: ['pi', 0, -2.9901]
      part_1:
        type: order_part2
        pose:
          xyz: [0.15, -0.27, 0]
          rpy: [0, 0, 2.2502]
      part_2:
        type: order_part2
        pose:
          xyz: [-0.03, -0.23, 0]
          rpy: [0, 0, 'pi']
      part_3:
        type: order_part1
        pose:
          xyz: [-0.12, 0.02, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part2
        pose:
          xyz: [0.09, 0.22, 0]
          rpy: [0, 0, 0]
      part_5:
        type: order_part2
        pose:
          xyz: [-0.09, 0.24, 0]
          rpy: [0, 0, -2.4912]

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.38, 0.345, 0]
        xyz_end: [0.515, 0.455, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      pulley_part:
        xyz_start: [0.19, 0.15, 0]
        xyz_end: [0.47, 0.445, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      disk_part:
        xyz_start: [0.145, 0.33, 0]
        xyz_end: [0.505, 0.48, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 2
  bin6:
    models:
      pulley_part:
        xyz_start: [0.14, 0.17, 0]
        xyz_end: [0.415, 0.455, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2

belt_models:
  gear_part:
    3.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

faulty_products:
  - disk_part_67
  - disk_part_110

random_seed: 496
