# raekit generate: profile ariac2019-finals seed 12; challenges: opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 4 products per shipment: 2 gear_part, 1 piston_rod_part, 1 pulley_part
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: pulley_part
    order_part3: gear_part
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
          xyz: [-0.1, -0.19, 0]
          rpy: [0, 0, 1.8270]
      part_1:
        type: order_part3
        pose:
          xyz: [0.18, 0.27, 0]
          rpy: [0, 0, 0.3668]
      part_2:
        type: order_part1
        pose:
          xyz: [-0.07, 0.07, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: order_part3
        pose:
          xyz: [0.08, -0.17, 0]
          rpy: [0, 0, -2.6706]

models_over_bins:
  bin1:
    models:
      disk_part:
        xyz_start: [0.095, 0.085, 0]
        xyz_end: [0.485, 0.52, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 4
  bin2:
    models:
      pulley_part:
        xyz_start: [0.215, 0.435, 0]
        xyz_end: [0.47, 0.435, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      gear_part:
        xyz_start: [0.315, 0.22, 0]
        xyz_end: [0.49, 0.33, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      piston_rod_part:
        xyz_start: [0.085, 0.12, 0]
        xyz_end: [0.205, 0.32, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.105, 0.12, 0]
        xyz_end: [0.465, 0.24, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 2

