# raekit generate: profile ariac2019-finals seed 30; challenges: handoff
# - order_0, announced at 0 s: 2 shipments to any, agv2; 5 products per shipment: 3 gasket_part, 2 piston_rod_part
# - hand-off: piston_rod_part is only in bin6, which only arm1 reaches; agv2 wants it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 9
  model_type_aliases:
    order_part1: gasket_part
    order_part2: piston_rod_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [any, agv2]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0, -0.02, 0]
          rpy: [0, 0, '-3*pi/4']
      part_1:
        type: order_part1
        pose:
          xyz: [0.14, -0.21, 0]
          rpy: [0, 0, 1.2033]
      part_2:
        type: order_part2
        pose:
          xyz: [0.15, 0.29, 0]
          rpy: [0, 0, '-pi/2']
      part_3:
        type: order_part2
        pose:
          xyz: [-0.08, -0.25, 0]
          rpy: [0, 0, '-3*pi/4']
      part_4:
        type: order_part1
        pose:
          xyz: [-0.08, 0.15, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin5:
    models:
      gasket_part:
        xyz_start: [0.43, 0.265, 0]
        xyz_end: [0.43, 0.265, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.17, 0.155, 0]
        xyz_end: [0.46, 0.47, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.41, 0.215, 0]
        xyz_end: [0.52, 0.425, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      gasket_part:
        xyz_start: [0.21, 0.275, 0]
        xyz_end: [0.44, 0.535, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.13, 0.165, 0]
        xyz_end: [0.375, 0.38, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2

belt_models:
  gear_part:
    9.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0.1252]

random_seed: 414
