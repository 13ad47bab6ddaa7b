# raekit generate: profile ariac2019-finals seed 7; challenges: drops, interruption
# - order_0, announced at 0 s: 2 shipments to any, any; 8 products per shipment: 5 disk_part, 2 piston_rod_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 2 unwanted products: 2 shipments to any, any; 3 products per shipment: 2 disk_part, 1 piston_rod_part
# - drop: piston_rod_part held over agv1's tray falls onto it
# - drop: piston_rod_part held over agv1's tray falls onto it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 6
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [0.17, -0.16, 0]
          rpy: [0, 0, 'pi/4']
      part_1:
        type: disk_part
        pose:
          xyz: [0.01, 0.09, 0]
          rpy: [0, 0, 'pi/4']
      part_2:
        type: piston_rod_part
        pose:
          xyz: [-0.14, 0, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: piston_rod_part
        pose:
          xyz: [0.11, 0.25, 0]
          rpy: [0, 0, 0.5645]
      part_4:
        type: disk_part
        pose:
          xyz: [-0.05, 0.24, 0]
          rpy: [0, 0, -0.8471]
      part_5:
        type: disk_part
        pose:
          xyz: [0.16, 0.02, 0]
          rpy: [0, 0, -1.7166]
      part_6:
        type: disk_part
        pose:
          xyz: [-0.16, 0.14, 0]
          rpy: [0, 0, 2.1664]
      part_7:
        type: pulley_part
        pose:
          xyz: [-0.1, -0.21, 0]
          rpy: [0, 0, 3.1392]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 2
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [-0.12, -0.27, 0]
          rpy: [0, 0, 2.3493]
      part_1:
        type: disk_part
        pose:
          xyz: [0.07, -0.21, 0]
          rpy: [0, 0, 'pi/4']
      part_2:
        type: piston_rod_part
        pose:
          xyz: [0.05, 0.1, 0]
          rpy: [0, 0, 'pi/2']

models_over_bins:
  bin2:
    models:
      pulley_part:
        xyz_start: [0.145, 0.37, 0]
        xyz_end: [0.46, 0.37, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      disk_part:
        xyz_start: [0.08, 0.08, 0]
        xyz_end: [0.515, 0.515, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 4
        num_models_y: 4
  bin4:
    models:
      piston_rod_part:
        xyz_start: [0.05, 0.105, 0]
        xyz_end: [0.53, 0.105, 0]
        rpy: [0, 0, 0]
        num_models_x: 7
        num_models_y: 1
  bin5:
    models:
      pulley_part:
        xyz_start: [0.165, 0.19, 0]
        xyz_end: [0.165, 0.19, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 1
        num_models_y: 1
  bin6:
    models:
      pulley_part:
        xyz_start: [0.15, 0.195, 0]
        xyz_end: [0.415, 0.445, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2

belt_models:
  gasket_part:
    15.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -2.9229]

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.4, -0.3, 0]
      max:
        xyz: [0.4, 0.3, 0.5]
      destination:
        xyz: [0.07, -0.12, 0.15]
        rpy: [0, 0, 0.2933]
      product_type_to_drop: piston_rod_part
    above_agv_1_b:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.4, -0.4, 0]
      max:
        xyz: [0.4, 0.4, 0.5]
      destination:
        xyz: [0.09, 0.15, 0.15]
        rpy: [0, 0, 0.0560]
      product_type_to_drop: piston_rod_part

random_seed: 316
