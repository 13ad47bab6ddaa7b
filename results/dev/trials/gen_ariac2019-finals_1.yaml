# raekit generate: profile ariac2019-finals seed 1; challenges: faulty, blackout, handoff
# - order_0, announced at 0 s: 1 shipment to agv1; 5 products: 3 gear_part, 2 piston_rod_part
# - hand-off: piston_rod_part is only in bin1, which only arm2 reaches; agv1 wants it
# - sensor blackout after 3 products for 35 s
# - faulty: piston_rod_part_2, piston_rod_part_3
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  model_type_aliases:
    order_part1: gear_part
    order_part2: piston_rod_part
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
          xyz: [0.12, 0.14, 0]
          rpy: [0, 0, '3*pi/4']
      part_1:
        type: order_part2
        pose:
          xyz: [0.08, 0.28, 0]
          rpy: [0, 0, 1.1506]
      part_2:
        type: order_part2
        pose:
          xyz: [-0.11, 0.12, 0]
          rpy: [0, 0, 0]
      part_3:
        type: order_part1
        pose:
          xyz: [-0.07, -0.16, 0]
          rpy: [0, 0, 2.9206]
      part_4:
        type: order_part1
        pose:
          xyz: [-0.17, -0.12, 0]
          rpy: [0, 0, -1.4274]

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.165, 0.225, 0]
        xyz_end: [0.42, 0.48, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      gasket_part:
        xyz_start: [0.2, 0.29, 0]
        xyz_end: [0.42, 0.53, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin3:
    models:
      gasket_part:
        xyz_start: [0.23, 0.195, 0]
        xyz_end: [0.39, 0.44, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.155, 0.16, 0]
        xyz_end: [0.28, 0.31, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      gear_part:
        xyz_start: [0.055, 0.06, 0]
        xyz_end: [0.535, 0.345, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 4

sensor_blackout:
  product_count: 3
  duration: 35

faulty_products:
  - piston_rod_part_2
  - piston_rod_part_3

