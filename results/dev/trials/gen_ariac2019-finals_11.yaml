# raekit generate: profile ariac2019-finals seed 11; challenges: faulty, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 7 products per shipment: 5 piston_rod_part, 2 pulley_part
# - faulty: piston_rod_part_7, piston_rod_part_54, pulley_part_123
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 6
  model_type_aliases:
    order_part1: pulley_part
    order_part2: piston_rod_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [-0.13, -0.12, 0]
          rpy: [0, 0, 0.1438]
      part_1:
        type: order_part1
        pose:
          xyz: [0.09, -0.05, 0]
          rpy: [0, 0, 'pi/2']
      part_2:
        type: order_part2
        pose:
          xyz: [0.12, 0.25, 0]
          rpy: [0, 0, 2.5713]
      part_3:
        type: order_part2
        pose:
          xyz: [0.03, -0.25, 0]
          rpy: [0, 0, '-3*pi/4']
      part_4:
        type: order_part2
        pose:
          xyz: [0.18, -0.25, 0]
          rpy: [0, 0, 0]
      part_5:
        type: order_part2
        pose:
          xyz: [0.21, 0.16, 0]
          rpy: [0, 0, 0]
      part_6:
        type: order_part1
        pose:
          xyz: [-0.1, 0.22, 0]
          rpy: [0, 0, '-pi/2']

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.43, 0.325, 0]
        xyz_end: [0.54, 0.49, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.15, 0.39, 0]
        xyz_end: [0.405, 0.39, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      pulley_part:
        xyz_start: [0.175, 0.145, 0]
        xyz_end: [0.435, 0.395, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.095, 0.1, 0]
        xyz_end: [0.545, 0.295, 0]
        rpy: [0, 0, 0]
        num_models_x: 7
        num_models_y: 2

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gasket_part
        pose:
          xyz: [-0.2, 0.293, 0.72]
          rpy: [0, 0, 0]
      extra_part_1:
        type: gasket_part
        pose:
          xyz: [-0.37, 0.423, 0.72]
          rpy: [0, 0, 0]
      extra_part_2:
        type: gear_part
        pose:
          xyz: [-0.345, 0.183, 0.72]
          rpy: [0, 0, -1.8188]

belt_models:
  pulley_part:
    21.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

faulty_products:
  - piston_rod_part_7
  - piston_rod_part_54
  - pulley_part_123

random_seed: 896
