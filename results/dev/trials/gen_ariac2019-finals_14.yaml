# raekit generate: profile ariac2019-finals seed 14; challenges: faulty, drops, update
# - order_0, announced at 0 s: 2 shipments to any, any; 4 products per shipment: 1 gasket_part, 3 gear_part
# - order_0_update_0 (replaces order_0), announced after 1 wanted product: 2 shipments to any, any; 4 products per shipment: 3 gasket_part, 1 gear_part
# - drop: gear_part held over agv1's tray falls onto it
# - faulty: gasket_part_6, gear_part_9
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [-0.13, -0.25, 0]
          rpy: [0, 0, '-pi/2']
      part_1:
        type: gasket_part
        pose:
          xyz: [-0.09, -0.13, 0]
          rpy: [0, 0, 2.3208]
      part_2:
        type: gear_part
        pose:
          xyz: [-0.05, 0.24, 0]
          rpy: [0, 0, -2.8614]
      part_3:
        type: gear_part
        pose:
          xyz: [0.05, 0.06, 0]
          rpy: [0, 0, -1.7591]
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 2
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [-0.13, -0.25, 0]
          rpy: [0, 0, '-pi/2']
      part_1:
        type: gasket_part
        pose:
          xyz: [0.01, -0.15, 0]
          rpy: [0, 0, 0.5236]
      part_2:
        type: gasket_part
        pose:
          xyz: [0.04, 0.01, 0]
          rpy: [0, 0, 0]
      part_3:
        type: gasket_part
        pose:
          xyz: [0.02, 0.15, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin5:
    models:
      disk_part:
        xyz_start: [0.1, 0.12, 0]
        xyz_end: [0.31, 0.265, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.195, 0.285, 0]
        xyz_end: [0.465, 0.525, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 3
  bin3:
    models:
      gasket_part:
        xyz_start: [0.18, 0.135, 0]
        xyz_end: [0.395, 0.51, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 4
  bin1:
    models:
      gasket_part:
        xyz_start: [0.195, 0.075, 0]
        xyz_end: [0.42, 0.535, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 5
  bin6:
    models:
      pulley_part:
        xyz_start: [0.14, 0.14, 0]
        xyz_end: [0.455, 0.38, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.4, -0.4, 0]
      max:
        xyz: [0.4, 0.4, 0.5]
      destination:
        xyz: [-0.07, 0.16, 0.15]
        rpy: [0, 0, -0.4186]
      product_type_to_drop: gear_part

faulty_products:
  - gasket_part_6
  - gear_part_9

