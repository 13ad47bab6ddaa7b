# raekit generate: profile ariac2019-finals seed 18; challenges: handoff
# - order_0, announced at 0 s: 1 shipment to agv1; 3 products: 1 gear_part, 1 piston_rod_part, 1 pulley_part
# - hand-off: piston_rod_part is only in bin1, which only arm2 reaches; agv1 wants it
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
    destinations: [agv1]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.05, 0.21, 0]
          rpy: [0, 0, -0.6798]
      part_1:
        type: gear_part
        pose:
          xyz: [0.05, 0.1, 0]
          rpy: [0, 0, 0.9253]
      part_2:
        type: pulley_part
        pose:
          xyz: [-0.03, -0.07, 0]
          rpy: [0, 0, 1.4727]

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.1, 0.16, 0]
        xyz_end: [0.29, 0.35, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.14, 0.415, 0]
        xyz_end: [0.45, 0.415, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      disk_part:
        xyz_start: [0.155, 0.12, 0]
        xyz_end: [0.315, 0.45, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin4:
    models:
      gear_part:
        xyz_start: [0.235, 0.295, 0]
        xyz_end: [0.375, 0.415, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      disk_part:
        xyz_start: [0.085, 0.1, 0]
        xyz_end: [0.52, 0.255, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 2

