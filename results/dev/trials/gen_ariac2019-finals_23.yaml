# raekit generate: profile ariac2019-finals seed 23; challenges: drops, update, interruption, too-few, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to any, any; 8 products per shipment: 2 disk_part, 3 gasket_part, 2 piston_rod_part, 1 pulley_part
# - order_0_update_0 (replaces order_0), announced after 6 wanted products: 2 shipments to any, any; 8 products per shipment: 1 disk_part, 3 gasket_part, 3 piston_rod_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 1 unwanted product: 2 shipments to agv2, agv1; 2 products per shipment: 1 disk_part, 1 piston_rod_part
# - drop: disk_part held over agv1's tray falls onto it
# - too few: 3 good disk_part for 4 wanted
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  model_type_aliases:
    order_part1: disk_part
    order_part2: pulley_part
    order_part3: piston_rod_part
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
        type: order_part1
        pose:
          xyz: [-0.17, -0.23, 0]
          rpy: [0, 0, 'pi/4']
      part_1:
        type: order_part1
        pose:
          xyz: [0.16, -0.27, 0]
          rpy: [0, 0, -1.2098]
      part_2:
        type: order_part4
        pose:
          xyz: [-0.15, 0, 0]
          rpy: [0, 0, -1.0151]
      part_3:
        type: order_part4
        pose:
          xyz: [0.06, 0.29, 0]
          rpy: [0, 0, 3.1097]
      part_4:
        type: order_part3
        pose:
          xyz: [-0.04, -0.24, 0]
          rpy: [0, 0, 0]
      part_5:
        type: order_part3
        pose:
          xyz: [-0.1, 0.2, 0]
          rpy: [0, 0, 0]
      part_6:
        type: order_part2
        pose:
          xyz: [0.11, -0.08, 0]
          rpy: [0, 0, '-pi/2']
      part_7:
        type: order_part4
        pose:
          xyz: [0.03, 0.11, 0]
          rpy: [0, 0, 'pi/4']
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 6
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: order_part4
        pose:
          xyz: [-0.15, 0, 0]
          rpy: [0, 0, -1.0151]
      part_1:
        type: order_part1
        pose:
          xyz: [-0.17, -0.23, 0]
          rpy: [0, 0, 'pi/4']
      part_2:
        type: order_part4
        pose:
          xyz: [0.03, 0.11, 0]
          rpy: [0, 0, 'pi/4']
      part_3:
        type: order_part3
        pose:
          xyz: [-0.04, -0.24, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part3
        pose:
          xyz: [0.14, 0.25, 0]
          rpy: [0, 0, -2.4921]
      part_5:
        type: order_part2
        pose:
          xyz: [0.12, -0.12, 0]
          rpy: [0, 0, 0]
      part_6:
        type: order_part3
        pose:
          xyz: [0.15, -0.3, 0]
          rpy: [0, 0, 'pi/2']
      part_7:
        type: order_part4
        pose:
          xyz: [-0.12, 0.25, 0]
          rpy: [0, 0, 0.0002]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [-0.02, -0.22, 0]
          rpy: [0, 0, '-pi/2']
      part_1:
        type: order_part1
        pose:
          xyz: [0.13, 0.04, 0]
          rpy: [0, 0, -2.9527]

models_over_bins:
  bin2:
    models:
      pulley_part:
        xyz_start: [0.145, 0.345, 0]
        xyz_end: [0.465, 0.345, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin5:
    models:
      gasket_part:
        xyz_start: [0.265, 0.065, 0]
        xyz_end: [0.48, 0.295, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.1, 0.345, 0]
        xyz_end: [0.49, 0.545, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 3
      disk_part:
        xyz_start: [0.12, 0.22, 0]
        xyz_end: [0.52, 0.22, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 1
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.1, 0.055, 0]
        xyz_end: [0.49, 0.505, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 6
  bin4:
    models:
      pulley_part:
        xyz_start: [0.14, 0.15, 0]
        xyz_end: [0.41, 0.44, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.4, 0]
      max:
        xyz: [0.3, 0.4, 0.5]
      destination:
        xyz: [0.05, -0.2, 0.15]
        rpy: [0, 0, 0.1696]
      product_type_to_drop: order_part1

random_seed: 59
