# raekit generate: profile ariac2019-finals seed 34; challenges: flipped, drops, interruption, opposite-agvs
# - order_0, announced at 0 s: 1 shipment to any; 4 products: 1 gear_part, 1 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 3 unwanted products: 2 shipments to agv1, agv2; 2 products per shipment: 1 gasket_part, 1 piston_rod_part
# - drop: piston_rod_part held over agv2's tray falls onto it
# - drop: gear_part held over bin2 falls back into it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 4
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    products:
      part_0:
        type: pulley_part
        pose:
          xyz: [0.03, 0.13, 0]
          rpy: ['pi', 0, 2.8919]
      part_1:
        type: piston_rod_part
        pose:
          xyz: [-0.13, 0.24, 0]
          rpy: [0, 0, 2.0554]
      part_2:
        type: gear_part
        pose:
          xyz: [0.08, -0.24, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: pulley_part
        pose:
          xyz: [-0.12, -0.08, 0]
          rpy: ['pi', 0, 0]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 3
    shipment_count: 2
    destinations: [agv1, agv2]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.16, -0.25, 0]
          rpy: [0, 0, 2.7242]
      part_1:
        type: gasket_part
        pose:
          xyz: [-0.06, -0.08, 0]
          rpy: [0, 0, 2.7962]

models_over_bins:
  bin5:
    models:
      pulley_part:
        xyz_start: [0.16, 0.135, 0]
        xyz_end: [0.41, 0.135, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.16, 0.23, 0]
        xyz_end: [0.16, 0.23, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1
  bin3:
    models:
      gasket_part:
        xyz_start: [0.22, 0.375, 0]
        xyz_end: [0.45, 0.535, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
      piston_rod_part:
        xyz_start: [0.12, 0.095, 0]
        xyz_end: [0.305, 0.255, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 3
  bin2:
    models:
      gear_part:
        xyz_start: [0.43, 0.385, 0]
        xyz_end: [0.525, 0.525, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin1:
    models:
      disk_part:
        xyz_start: [0.085, 0.085, 0]
        xyz_end: [0.52, 0.52, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 4

belt_models:
  gear_part:
    21.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]
  disk_part:
    27.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 2.9142]

drops:
  drop_regions:
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.4, -0.3, 0]
      max:
        xyz: [0.4, 0.3, 0.5]
      destination:
        xyz: [-0.02, -0.11, 0.15]
        rpy: [0, 0, 0.0410]
      product_type_to_drop: piston_rod_part
    over_bin2:
      min:
        xyz: [-0.6, -1.45, 0.8]
      max:
        xyz: [0, -0.85, 1.1]
      destination:
        xyz: [-0.31, -1.19, 0.76]
        rpy: [0, 0, -0.1406]
      product_type_to_drop: gear_part

random_seed: 770
