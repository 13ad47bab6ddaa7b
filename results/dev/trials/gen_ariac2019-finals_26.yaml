# raekit generate: profile ariac2019-finals seed 26; challenges: faulty, interruption
# - order_0, announced at 0 s: 2 shipments to any, any; 4 products per shipment: 3 disk_part, 1 gear_part
# - order_1 (priority 3 in ARIAC 2019), announced after 2 wanted products: 2 shipments to any, any; 5 products per shipment: 1 disk_part, 2 gasket_part, 1 gear_part, 1 piston_rod_part
# - faulty: gear_part_4, gear_part_1
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: disk_part
    order_part3: gear_part
    order_part4: gasket_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [0.14, 0.24, 0]
          rpy: [0, 0, 'pi/4']
      part_1:
        type: order_part2
        pose:
          xyz: [-0.06, 0.11, 0]
          rpy: [0, 0, 3.1075]
      part_2:
        type: order_part2
        pose:
          xyz: [0.09, -0.1, 0]
          rpy: [0, 0, '-3*pi/4']
      part_3:
        type: order_part3
        pose:
          xyz: [-0.17, 0.22, 0]
          rpy: [0, 0, 0.4880]
  order_1:
    announcement_condition: wanted_products
    announcement_condition_value: 2
    shipment_count: 2
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [0.09, -0.22, 0]
          rpy: [0, 0, 0]
      part_1:
        type: order_part2
        pose:
          xyz: [-0.14, 0.18, 0]
          rpy: [0, 0, '-pi/2']
      part_2:
        type: order_part4
        pose:
          xyz: [-0.01, 0.11, 0]
          rpy: [0, 0, -1.6050]
      part_3:
        type: order_part1
        pose:
          xyz: [0.15, 0.2, 0]
          rpy: [0, 0, '3*pi/4']
      part_4:
        type: order_part4
        pose:
          xyz: [-0.15, -0.11, 0]
          rpy: [0, 0, 'pi/2']

models_over_bins:
  bin3:
    models:
      gasket_part:
        xyz_start: [0.13, 0.37, 0]
        xyz_end: [0.385, 0.495, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
      piston_rod_part:
        xyz_start: [0.14, 0.065, 0]
        xyz_end: [0.395, 0.22, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.145, 0.43, 0]
        xyz_end: [0.375, 0.53, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 2
  bin2:
    models:
      disk_part:
        xyz_start: [0.085, 0.295, 0]
        xyz_end: [0.52, 0.48, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 2
  bin5:
    models:
      disk_part:
        xyz_start: [0.155, 0.09, 0]
        xyz_end: [0.36, 0.3, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gasket_part
        pose:
          xyz: [-0.175, 0.328, 0.72]
          rpy: [0, 0, '-pi/4']

faulty_products:
  - gear_part_4
  - gear_part_1

