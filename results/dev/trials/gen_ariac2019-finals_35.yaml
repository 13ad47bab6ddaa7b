# raekit generate: profile ariac2019-finals seed 35; challenges: drops, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 4 products per shipment: 1 gear_part, 1 piston_rod_part, 2 pulley_part
# - drop: pulley_part held over bin2 falls back into it
# - drop: piston_rod_part held over agv2's tray falls onto it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 8
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [0.14, -0.29, 0]
          rpy: [0, 0, 'pi/2']
      part_1:
        type: gear_part
        pose:
          xyz: [-0.16, 0.1, 0]
          rpy: [0, 0, 0]
      part_2:
        type: pulley_part
        pose:
          xyz: [0.12, 0.18, 0]
          rpy: [0, 0, 2.1618]
      part_3:
        type: pulley_part
        pose:
          xyz: [-0.06, -0.12, 0]
          rpy: [0, 0, -0.2702]

models_over_bins:
  bin1:
    models:
      pulley_part:
        xyz_start: [0.14, 0.22, 0]
        xyz_end: [0.435, 0.47, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.185, 0.455, 0]
        xyz_end: [0.46, 0.455, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.15, 0.13, 0]
        xyz_end: [0.465, 0.415, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      gear_part:
        xyz_start: [0.06, 0.055, 0]
        xyz_end: [0.19, 0.195, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
      piston_rod_part:
        xyz_start: [0.415, 0.385, 0]
        xyz_end: [0.415, 0.515, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 1
        num_models_y: 2

belt_models:
  gear_part:
    39.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.3060]

drops:
  drop_regions:
    over_bin2:
      min:
        xyz: [-0.6, -1.45, 0.8]
      max:
        xyz: [0, -0.85, 1.1]
      destination:
        xyz: [-0.37, -1.11, 0.76]
        rpy: [0, 0, 0.2718]
      product_type_to_drop: pulley_part
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [-0.09, -0.24, 0.15]
        rpy: [0, 0, -0.0490]
      product_type_to_drop: piston_rod_part

