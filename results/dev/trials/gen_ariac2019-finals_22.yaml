# raekit generate: profile ariac2019-finals seed 22; challenges: faulty, interruption, too-few
# - order_0, announced at 0 s: 2 shipments to any, any; 7 products per shipment: 2 disk_part, 2 gasket_part, 2 piston_rod_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 2 unwanted products: 1 shipment to agv1; 7 products: 2 gasket_part, 1 gear_part, 2 piston_rod_part, 2 pulley_part
# - too few: 5 good piston_rod_part for 6 wanted
# - faulty: piston_rod_part_135, piston_rod_part_82
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 4
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: gasket_part
        pose:
          xyz: [-0.11, 0.2, 0]
          rpy: [0, 0, 2.5803]
      part_1:
        type: gasket_part
        pose:
          xyz: [0.14, 0.23, 0]
          rpy: [0, 0, 1.8749]
      part_2:
        type: pulley_part
        pose:
          xyz: [-0.02, -0.03, 0]
          rpy: [0, 0, -0.3567]
      part_3:
        type: piston_rod_part
        pose:
          xyz: [-0.13, -0.15, 0]
          rpy: [0, 0, 'pi/4']
      part_4:
        type: piston_rod_part
        pose:
          xyz: [0.18, -0.11, 0]
          rpy: [0, 0, 0]
      part_5:
        type: disk_part
        pose:
          xyz: [0.07, -0.27, 0]
          rpy: [0, 0, 'pi/2']
      part_6:
        type: disk_part
        pose:
          xyz: [-0.17, -0.27, 0]
          rpy: [0, 0, '3*pi/4']
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 2
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: gasket_part
        pose:
          xyz: [-0.12, -0.13, 0]
          rpy: [0, 0, '-3*pi/4']
      part_1:
        type: pulley_part
        pose:
          xyz: [-0.02, 0.1, 0]
          rpy: [0, 0, '3*pi/4']
      part_2:
        type: pulley_part
        pose:
          xyz: [0.07, -0.21, 0]
          rpy: [0, 0, -1.5577]
      part_3:
        type: gasket_part
        pose:
          xyz: [-0.08, 0.29, 0]
          rpy: [0, 0, 0]
      part_4:
        type: piston_rod_part
        pose:
          xyz: [0.13, 0, 0]
          rpy: [0, 0, -0.5174]
      part_5:
        type: gear_part
        pose:
          xyz: [0.14, 0.3, 0]
          rpy: [0, 0, '-pi/4']
      part_6:
        type: piston_rod_part
        pose:
          xyz: [-0.18, 0.03, 0]
          rpy: [0, 0, -2.7758]

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.185, 0.28, 0]
        xyz_end: [0.515, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 3
  bin2:
    models:
      gasket_part:
        xyz_start: [0.14, 0.275, 0]
        xyz_end: [0.425, 0.525, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.18, 0.375, 0]
        xyz_end: [0.42, 0.545, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 3
      gear_part:
        xyz_start: [0.38, 0.07, 0]
        xyz_end: [0.49, 0.235, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      pulley_part:
        xyz_start: [0.16, 0.13, 0]
        xyz_end: [0.455, 0.445, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      disk_part:
        xyz_start: [0.08, 0.115, 0]
        xyz_end: [0.52, 0.315, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 2
  bin6:
    models:
      gasket_part:
        xyz_start: [0.22, 0.065, 0]
        xyz_end: [0.485, 0.505, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 5

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.44, -0.438, 0.72]
          rpy: [0, 0, '3*pi/4']

belt_models:
  gasket_part:
    36.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.7455]

faulty_products:
  - piston_rod_part_135
  - piston_rod_part_82

random_seed: 431
