# raekit generate: profile ariac2019-finals seed 25; challenges: faulty, blackout
# - order_0, announced at 0 s: 2 shipments to any, any; 5 products per shipment: 3 piston_rod_part, 2 pulley_part
# - sensor blackout after 2 products for 95 s
# - faulty: piston_rod_part_8, piston_rod_part_1, pulley_part_12
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 6
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: pulley_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0.13, -0.23, 0]
          rpy: [0, 0, -1.6780]
      part_1:
        type: order_part2
        pose:
          xyz: [0.09, -0.04, 0]
          rpy: [0, 0, 'pi/2']
      part_2:
        type: order_part1
        pose:
          xyz: [-0.12, -0.25, 0]
          rpy: [0, 0, -1.6548]
      part_3:
        type: order_part2
        pose:
          xyz: [-0.02, 0.2, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part1
        pose:
          xyz: [-0.07, -0.09, 0]
          rpy: [0, 0, -3.0881]

models_over_bins:
  bin1:
    models:
      pulley_part:
        xyz_start: [0.14, 0.195, 0]
        xyz_end: [0.405, 0.47, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.205, 0.44, 0]
        xyz_end: [0.445, 0.44, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.1, 0.045, 0]
        xyz_end: [0.5, 0.255, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 3
      pulley_part:
        xyz_start: [0.165, 0.455, 0]
        xyz_end: [0.45, 0.455, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.135, 0.17, 0]
        xyz_end: [0.415, 0.45, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      pulley_part:
        xyz_start: [0.225, 0.17, 0]
        xyz_end: [0.225, 0.17, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1
  bin6:
    models:
      gear_part:
        xyz_start: [0.085, 0.1, 0]
        xyz_end: [0.445, 0.535, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 4

belt_models:
  disk_part:
    21.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/4']

sensor_blackout:
  product_count: 2
  duration: 95

faulty_products:
  - piston_rod_part_8
  - piston_rod_part_1
  - pulley_part_12

