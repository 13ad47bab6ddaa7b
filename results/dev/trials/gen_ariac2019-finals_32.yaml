# raekit generate: profile ariac2019-finals seed 32; challenges: faulty, update
# - order_0, announced at 0 s: 1 shipment to agv2; 1 product: 1 gasket_part
# - order_0_update_0 (replaces order_0), announced at 85 s: 1 shipment to agv2; 1 product: 1 piston_rod_part
# - faulty: gasket_part_2, piston_rod_part_4, piston_rod_part_7
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 10
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv2]
    products:
      part_0:
        type: gasket_part
        pose:
          xyz: [-0.08, 0.09, 0]
          rpy: [0, 0, 'pi/2']
  order_0_update_0:
    announcement_condition: time
    announcement_condition_value: 85.0
    shipment_count: 1
    destinations: [agv2]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [0.04, -0.08, 0]
          rpy: [0, 0, -2.9762]

models_over_bins:
  bin6:
    models:
      gasket_part:
        xyz_start: [0.065, 0.2, 0]
        xyz_end: [0.505, 0.41, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 5
        num_models_y: 2
  bin5:
    models:
      gasket_part:
        xyz_start: [0.175, 0.08, 0]
        xyz_end: [0.455, 0.225, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.19, 0.1, 0]
        xyz_end: [0.43, 0.5, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 3
  bin4:
    models:
      piston_rod_part:
        xyz_start: [0.375, 0.165, 0]
        xyz_end: [0.505, 0.365, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.175, 0.455, 0]
        xyz_end: [0.43, 0.455, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1

belt_models:
  disk_part:
    6.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

faulty_products:
  - gasket_part_2
  - piston_rod_part_4
  - piston_rod_part_7

