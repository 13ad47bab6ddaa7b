# raekit generate: profile ariac2019-finals seed 20; challenges: opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv2; 7 products per shipment: 2 disk_part, 3 gasket_part, 2 pulley_part
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  model_type_aliases:
    order_part1: pulley_part
    order_part2: gasket_part
    order_part3: disk_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv2]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [-0.16, 0.07, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: order_part2
        pose:
          xyz: [-0.11, 0.25, 0]
          rpy: [0, 0, -3.0979]
      part_2:
        type: order_part1
        pose:
          xyz: [0.07, 0.07, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: order_part2
        pose:
          xyz: [-0.13, -0.06, 0]
          rpy: [0, 0, -2.9054]
      part_4:
        type: order_part3
        pose:
          xyz: [0.17, -0.13, 0]
          rpy: [0, 0, 'pi/2']
      part_5:
        type: order_part1
        pose:
          xyz: [-0.01, -0.22, 0]
          rpy: [0, 0, 'pi/2']
      part_6:
        type: order_part2
        pose:
          xyz: [0.1, 0.29, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin4:
    models:
      pulley_part:
        xyz_start: [0.205, 0.15, 0]
        xyz_end: [0.45, 0.46, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      gear_part:
        xyz_start: [0.075, 0.12, 0]
        xyz_end: [0.23, 0.215, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.19, 0.12, 0]
        xyz_end: [0.415, 0.49, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.125, 0.095, 0]
        xyz_end: [0.475, 0.3, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 2
  bin2:
    models:
      disk_part:
        xyz_start: [0.19, 0.3, 0]
        xyz_end: [0.4, 0.465, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

