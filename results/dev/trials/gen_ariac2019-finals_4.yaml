# raekit generate: profile ariac2019-finals seed 4; challenges: belt-only-type
# - order_0, announced at 0 s: 2 shipments to any, any; 4 products per shipment: 1 gear_part, 3 piston_rod_part
# - belt-only type: gear_part (1 per cycle, 4 cycles; none in the bins)
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 4
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: gear_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0.13, 0.13, 0]
          rpy: [0, 0, 'pi/2']
      part_1:
        type: order_part1
        pose:
          xyz: [0.04, -0.03, 0]
          rpy: [0, 0, 'pi']
      part_2:
        type: order_part2
        pose:
          xyz: [0.12, 0.25, 0]
          rpy: [0, 0, -0.2127]
      part_3:
        type: order_part1
        pose:
          xyz: [0.02, -0.26, 0]
          rpy: [0, 0, '3*pi/4']

models_over_bins:
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.105, 0.25, 0]
        xyz_end: [0.485, 0.55, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 5
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.105, 0.145, 0]
        xyz_end: [0.475, 0.38, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 2
  bin4:
    models:
      pulley_part:
        xyz_start: [0.145, 0.16, 0]
        xyz_end: [0.415, 0.445, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      gasket_part:
        xyz_start: [0.135, 0.065, 0]
        xyz_end: [0.36, 0.505, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 5

belt_models:
  gear_part:
    21.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 2.2432]

random_seed: 813
