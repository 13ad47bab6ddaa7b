# raekit generate: profile ariac2019-finals seed 24; challenges: flipped, drops, blackout, update, interruption
# - order_0, announced at 0 s: 1 shipment to any; 3 products: 1 disk_part, 1 gasket_part, 1 pulley_part
# - order_0_update_0 (replaces order_0), announced after 2 wanted products: 1 shipment to any; 3 products: 1 disk_part, 1 gear_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced at 20 s: 1 shipment to agv2; 4 products: 1 gasket_part, 2 gear_part, 1 pulley_part
# - drop: disk_part held over agv2's tray falls onto it
# - sensor blackout after 2 products for 75 s
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 5
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [0.09, 0.19, 0]
          rpy: [0, 0, -2.2222]
      part_1:
        type: pulley_part
        pose:
          xyz: [0.09, -0.13, 0]
          rpy: ['pi', 0, '3*pi/4']
      part_2:
        type: gasket_part
        pose:
          xyz: [-0.11, 0.01, 0]
          rpy: [0, 0, 'pi/4']
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 2
    shipment_count: 1
    products:
      part_0:
        type: pulley_part
        pose:
          xyz: [0.09, -0.13, 0]
          rpy: [0, 0, '3*pi/4']
      part_1:
        type: disk_part
        pose:
          xyz: [0.09, 0.19, 0]
          rpy: [0, 0, -2.2222]
      part_2:
        type: gear_part
        pose:
          xyz: [-0.2, -0.03, 0]
          rpy: [0, 0, 2.9872]
  order_1:
    announcement_condition: time
    announcement_condition_value: 20.0
    shipment_count: 1
    destinations: [agv2]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.14, 0.29, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: gear_part
        pose:
          xyz: [-0.13, 0.03, 0]
          rpy: [0, 0, '3*pi/4']
      part_2:
        type: gasket_part
        pose:
          xyz: [-0.01, 0.17, 0]
          rpy: [0, 0, 1.9322]
      part_3:
        type: pulley_part
        pose:
          xyz: [0.02, -0.08, 0]
          rpy: [0, 0, -1.3064]

models_over_bins:
  bin5:
    models:
      gasket_part:
        xyz_start: [0.2, 0.065, 0]
        xyz_end: [0.455, 0.23, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      disk_part:
        xyz_start: [0.13, 0.42, 0]
        xyz_end: [0.51, 0.42, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 1
      gear_part:
        xyz_start: [0.155, 0.115, 0]
        xyz_end: [0.32, 0.24, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      pulley_part:
        xyz_start: [0.145, 0.13, 0]
        xyz_end: [0.44, 0.45, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

belt_models:
  disk_part:
    6.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]
  piston_rod_part:
    39.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '-pi/2']

drops:
  drop_regions:
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.3, -0.4, 0]
      max:
        xyz: [0.3, 0.4, 0.5]
      destination:
        xyz: [0.09, 0.18, 0.15]
        rpy: [0, 0, -0.3179]
      product_type_to_drop: disk_part

sensor_blackout:
  product_count: 2
  duration: 75

random_seed: 875
