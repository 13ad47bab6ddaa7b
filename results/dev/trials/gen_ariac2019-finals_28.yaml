# raekit generate: profile ariac2019-finals seed 28; challenges: flipped, interruption
# - order_0, announced at 0 s: 1 shipment to any; 1 product: 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 1 wanted product: 1 shipment to any; 4 products: 2 gasket_part, 1 piston_rod_part, 1 pulley_part
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  model_type_aliases:
    order_part1: pulley_part
    order_part2: gasket_part
    order_part3: piston_rod_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [any]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0.07, 0.16, 0]
          rpy: ['pi', 0, 1.7747]
  order_1:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 1
    destinations: [any]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [-0.07, 0.14, 0]
          rpy: [0, 0, '3*pi/4']
      part_1:
        type: order_part2
        pose:
          xyz: [0.1, 0.16, 0]
          rpy: [0, 0, 2.1795]
      part_2:
        type: order_part1
        pose:
          xyz: [0.09, -0.19, 0]
          rpy: ['pi', 0, 0.4009]
      part_3:
        type: order_part3
        pose:
          xyz: [-0.19, -0.19, 0]
          rpy: [0, 0, 'pi']

models_over_bins:
  bin2:
    models:
      gasket_part:
        xyz_start: [0.365, 0.37, 0]
        xyz_end: [0.515, 0.37, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.18, 0.195, 0]
        xyz_end: [0.465, 0.46, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.495, 0.295, 0]
        xyz_end: [0.495, 0.295, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1

