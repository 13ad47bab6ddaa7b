# raekit generate: profile ariac2019-finals seed 3; challenges: handoff
# - order_0, announced at 0 s: 1 shipment to agv1; 2 products: 2 disk_part
# - hand-off: disk_part is only in bin1, which only arm2 reaches; agv1 wants it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  model_type_aliases:
    order_part1: disk_part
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
          xyz: [0, 0.14, 0]
          rpy: [0, 0, 0.3626]
      part_1:
        type: order_part1
        pose:
          xyz: [0.15, 0.14, 0]
          rpy: [0, 0, '-pi/4']

models_over_bins:
  bin1:
    models:
      disk_part:
        xyz_start: [0.16, 0.3, 0]
        xyz_end: [0.315, 0.475, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.065, 0.145, 0]
        xyz_end: [0.41, 0.145, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 4
        num_models_y: 1
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.11, 0.06, 0]
        xyz_end: [0.5, 0.345, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 4

random_seed: 565
