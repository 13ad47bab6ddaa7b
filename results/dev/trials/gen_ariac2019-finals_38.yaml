# raekit generate: profile ariac2019-finals seed 38; challenges: drops, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 3 products per shipment: 3 disk_part
# - drop: disk_part held over agv1's tray falls onto it
# - drop: disk_part held over bin3 falls back into it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 7
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [0.14, 0.07, 0]
          rpy: [0, 0, 'pi/4']
      part_1:
        type: disk_part
        pose:
          xyz: [0.07, 0.22, 0]
          rpy: [0, 0, 'pi/2']
      part_2:
        type: disk_part
        pose:
          xyz: [-0.09, 0.19, 0]
          rpy: [0, 0, 'pi/4']

models_over_bins:
  bin4:
    models:
      pulley_part:
        xyz_start: [0.13, 0.14, 0]
        xyz_end: [0.41, 0.14, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
      piston_rod_part:
        xyz_start: [0.125, 0.38, 0]
        xyz_end: [0.31, 0.55, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 3
  bin1:
    models:
      gear_part:
        xyz_start: [0.055, 0.43, 0]
        xyz_end: [0.305, 0.545, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 2
  bin3:
    models:
      disk_part:
        xyz_start: [0.13, 0.125, 0]
        xyz_end: [0.51, 0.515, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 3
  bin6:
    models:
      disk_part:
        xyz_start: [0.105, 0.085, 0]
        xyz_end: [0.275, 0.385, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 3
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.065, 0.105, 0]
        xyz_end: [0.53, 0.285, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 2

belt_models:
  gasket_part:
    9.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.7613]
  piston_rod_part:
    15.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.4, 0]
      max:
        xyz: [0.3, 0.4, 0.5]
      destination:
        xyz: [-0.04, -0.22, 0.15]
        rpy: [0, 0, -0.1329]
      product_type_to_drop: disk_part
    over_bin3:
      min:
        xyz: [-0.6, -0.683, 0.8]
      max:
        xyz: [0, -0.083, 1.1]
      destination:
        xyz: [-0.34, -0.29, 0.76]
        rpy: [0, 0, 0.2062]
      product_type_to_drop: disk_part

