# raekit generate: profile ariac2019-finals seed 15; challenges: none
# - order_0, announced at 0 s: 1 shipment to any; 5 products: 1 gear_part, 2 piston_rod_part, 2 pulley_part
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
    shipment_count: 1
    destinations: [any]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.03, -0.29, 0]
          rpy: [0, 0, '-pi/2']
      part_1:
        type: piston_rod_part
        pose:
          xyz: [0.15, 0.15, 0]
          rpy: [0, 0, -2.5440]
      part_2:
        type: piston_rod_part
        pose:
          xyz: [-0.12, -0.01, 0]
          rpy: [0, 0, 2.3444]
      part_3:
        type: pulley_part
        pose:
          xyz: [-0.09, 0.2, 0]
          rpy: [0, 0, 'pi/4']
      part_4:
        type: pulley_part
        pose:
          xyz: [0.02, -0.1, 0]
          rpy: [0, 0, 0.7074]

models_over_bins:
  bin2:
    models:
      pulley_part:
        xyz_start: [0.14, 0.46, 0]
        xyz_end: [0.46, 0.46, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.085, 0.155, 0]
        xyz_end: [0.355, 0.155, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 1
      gear_part:
        xyz_start: [0.425, 0.38, 0]
        xyz_end: [0.525, 0.49, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.095, 0.355, 0]
        xyz_end: [0.345, 0.545, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 3
  bin5:
    models:
      pulley_part:
        xyz_start: [0.175, 0.185, 0]
        xyz_end: [0.425, 0.185, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1

