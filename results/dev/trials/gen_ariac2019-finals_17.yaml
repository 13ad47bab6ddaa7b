# raekit generate: profile ariac2019-finals seed 17; challenges: faulty, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 4 products per shipment: 2 gasket_part, 2 gear_part
# - faulty: gasket_part_1, gasket_part_10, gear_part_8, gear_part_6
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.2, 0.24, 0]
          rpy: [0, 0, 0]
      part_1:
        type: gasket_part
        pose:
          xyz: [0.18, -0.12, 0]
          rpy: [0, 0, 1.5880]
      part_2:
        type: gear_part
        pose:
          xyz: [-0.15, -0.03, 0]
          rpy: [0, 0, 1.6855]
      part_3:
        type: gasket_part
        pose:
          xyz: [-0.05, 0.14, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.355, 0.25, 0]
        xyz_end: [0.49, 0.53, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 3
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.105, 0.3, 0]
        xyz_end: [0.53, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 6
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.155, 0.155, 0]
        xyz_end: [0.385, 0.3, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      gasket_part:
        xyz_start: [0.175, 0.095, 0]
        xyz_end: [0.39, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 4
  bin5:
    models:
      gear_part:
        xyz_start: [0.075, 0.07, 0]
        xyz_end: [0.205, 0.29, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3

faulty_products:
  - gasket_part_1
  - gasket_part_10
  - gear_part_8
  - gear_part_6

