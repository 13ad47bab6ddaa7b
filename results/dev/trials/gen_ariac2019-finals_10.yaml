# raekit generate: profile ariac2019-finals seed 10; challenges: flipped, update, interruption, handoff
# - order_0, announced at 0 s: 1 shipment to any; 7 products: 1 gasket_part, 5 gear_part, 1 pulley_part
# - order_0_update_0 (replaces order_0), announced after 2 wanted products: 1 shipment to any; 6 products: 2 gasket_part, 2 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 4 unwanted products: 1 shipment to agv1; 2 products: 1 disk_part, 1 gear_part
# - hand-off: disk_part is only in bin1, which only arm2 reaches; agv1 wants it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 9
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.11, -0.19, 0]
          rpy: [0, 0, 0.2465]
      part_1:
        type: gear_part
        pose:
          xyz: [0.08, -0.29, 0]
          rpy: [0, 0, 0.2228]
      part_2:
        type: gasket_part
        pose:
          xyz: [0.14, -0.07, 0]
          rpy: [0, 0, 'pi']
      part_3:
        type: gear_part
        pose:
          xyz: [-0.15, -0.12, 0]
          rpy: [0, 0, '-3*pi/4']
      part_4:
        type: gear_part
        pose:
          xyz: [-0.12, 0.2, 0]
          rpy: [0, 0, 'pi/4']
      part_5:
        type: pulley_part
        pose:
          xyz: [0.06, 0.11, 0]
          rpy: ['pi', 0, '-pi/4']
      part_6:
        type: gear_part
        pose:
          xyz: [-0.2, 0.04, 0]
          rpy: [0, 0, 'pi/2']
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 2
    shipment_count: 1
    products:
      part_0:
        type: pulley_part
        pose:
          xyz: [0.06, 0.11, 0]
          rpy: [0, 0, '-pi/4']
      part_1:
        type: gasket_part
        pose:
          xyz: [-0.13, 0.01, 0]
          rpy: [0, 0, -0.5763]
      part_2:
        type: gasket_part
        pose:
          xyz: [-0.08, 0.29, 0]
          rpy: [0, 0, 0]
      part_3:
        type: piston_rod_part
        pose:
          xyz: [0.14, 0.27, 0]
          rpy: [0, 0, 1.1502]
      part_4:
        type: piston_rod_part
        pose:
          xyz: [-0.19, -0.18, 0]
          rpy: [0, 0, 0]
      part_5:
        type: pulley_part
        pose:
          xyz: [0.05, -0.16, 0]
          rpy: ['pi', 0, 'pi/2']
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 4
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [0, -0.18, 0]
          rpy: [0, 0, -2.1747]
      part_1:
        type: gear_part
        pose:
          xyz: [-0.05, 0.05, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin1:
    models:
      disk_part:
        xyz_start: [0.495, 0.245, 0]
        xyz_end: [0.495, 0.245, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1
  bin2:
    models:
      gear_part:
        xyz_start: [0.38, 0.31, 0]
        xyz_end: [0.51, 0.54, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 3
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.255, 0.225, 0]
        xyz_end: [0.48, 0.46, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      pulley_part:
        xyz_start: [0.175, 0.45, 0]
        xyz_end: [0.435, 0.45, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
      gasket_part:
        xyz_start: [0.135, 0.09, 0]
        xyz_end: [0.39, 0.225, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      pulley_part:
        xyz_start: [0.135, 0.15, 0]
        xyz_end: [0.38, 0.45, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

belt_models:
  gear_part:
    18.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '3*pi/4']

