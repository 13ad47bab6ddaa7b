# raekit generate: profile ariac2019-finals seed 5; challenges: faulty, update
# - order_0, announced at 0 s: 2 shipments to any, any; 1 product per shipment: 1 gear_part
# - order_0_update_0 (replaces order_0), announced at 70 s: 2 shipments to any, any; 1 product per shipment: 1 gear_part
# - faulty: gear_part_9, gear_part_29
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 10
  model_type_aliases:
    order_part1: gear_part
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
          xyz: [0.09, -0.25, 0]
          rpy: [0, 0, 0]
  order_0_update_0:
    announcement_condition: time
    announcement_condition_value: 70.0
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0.06, 0.26, 0]
          rpy: [0, 0, 'pi/4']

models_over_bins:
  bin2:
    models:
      disk_part:
        xyz_start: [0.085, 0.28, 0]
        xyz_end: [0.52, 0.485, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 4
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.095, 0.14, 0]
        xyz_end: [0.385, 0.14, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 1
      pulley_part:
        xyz_start: [0.15, 0.45, 0]
        xyz_end: [0.425, 0.45, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      gear_part:
        xyz_start: [0.2, 0.12, 0]
        xyz_end: [0.41, 0.22, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 2
  bin5:
    models:
      pulley_part:
        xyz_start: [0.135, 0.165, 0]
        xyz_end: [0.455, 0.165, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin6:
    models:
      gasket_part:
        xyz_start: [0.185, 0.265, 0]
        xyz_end: [0.44, 0.425, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

belt_models:
  gasket_part:
    12.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]

faulty_products:
  - gear_part_9
  - gear_part_29

random_seed: 253
