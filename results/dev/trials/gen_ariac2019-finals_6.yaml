# raekit generate: profile ariac2019-finals seed 6; challenges: faulty, update
# - order_0, announced at 0 s: 2 shipments to any, any; 4 products per shipment: 1 disk_part, 3 gasket_part
# - order_0_update_0 (replaces order_0), announced after 1 wanted product: 2 shipments to any, any; 4 products per shipment: 1 disk_part, 3 gasket_part
# - faulty: disk_part_1, gasket_part_3
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  model_type_aliases:
    order_part1: disk_part
    order_part2: gasket_part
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
          xyz: [-0.01, 0.13, 0]
          rpy: [0, 0, 0]
      part_1:
        type: order_part1
        pose:
          xyz: [-0.13, 0.26, 0]
          rpy: [0, 0, -2.9198]
      part_2:
        type: order_part2
        pose:
          xyz: [-0.16, -0.09, 0]
          rpy: [0, 0, -1.4691]
      part_3:
        type: order_part2
        pose:
          xyz: [0.07, -0.16, 0]
          rpy: [0, 0, '-pi/4']
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [-0.16, -0.09, 0]
          rpy: [0, 0, -1.4691]
      part_1:
        type: order_part2
        pose:
          xyz: [-0.01, 0.13, 0]
          rpy: [0, 0, 0]
      part_2:
        type: order_part2
        pose:
          xyz: [0.07, -0.11, 0]
          rpy: [0, 0, '-3*pi/4']
      part_3:
        type: order_part1
        pose:
          xyz: [-0.11, 0.26, 0]
          rpy: [0, 0, 'pi/4']

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.045, 0.12, 0]
        xyz_end: [0.555, 0.49, 0]
        rpy: [0, 0, 0]
        num_models_x: 7
        num_models_y: 3
  bin3:
    models:
      gasket_part:
        xyz_start: [0.135, 0.075, 0]
        xyz_end: [0.405, 0.525, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 4
  bin5:
    models:
      disk_part:
        xyz_start: [0.115, 0.135, 0]
        xyz_end: [0.275, 0.295, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      gear_part:
        xyz_start: [0.1, 0.105, 0]
        xyz_end: [0.52, 0.545, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 5
        num_models_y: 5

faulty_products:
  - disk_part_1
  - gasket_part_3

