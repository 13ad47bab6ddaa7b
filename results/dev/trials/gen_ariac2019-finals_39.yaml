# raekit generate: profile ariac2019-finals seed 39; challenges: faulty, interruption, too-few, belt-only-type
# - order_0, announced at 0 s: 1 shipment to agv1; 5 products: 2 gear_part, 3 piston_rod_part
# - order_1 (priority 3 in ARIAC 2019), announced after 1 unwanted product: 2 shipments to any, any; 5 products per shipment: 1 gasket_part, 1 gear_part, 1 piston_rod_part, 2 pulley_part
# - belt-only type: gasket_part (1 per cycle, 4 cycles; none in the bins)
# - too few: 2 good gear_part for 4 wanted
# - faulty: gear_part_66, gear_part_140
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
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.13, -0.23, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: piston_rod_part
        pose:
          xyz: [0.08, 0.06, 0]
          rpy: [0, 0, 0]
      part_2:
        type: gear_part
        pose:
          xyz: [0.07, -0.08, 0]
          rpy: [0, 0, 0]
      part_3:
        type: piston_rod_part
        pose:
          xyz: [-0.11, -0.19, 0]
          rpy: [0, 0, 1.2943]
      part_4:
        type: piston_rod_part
        pose:
          xyz: [-0.07, 0.13, 0]
          rpy: [0, 0, -2.7541]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [any, any]
    products:
      part_0:
        type: gasket_part
        pose:
          xyz: [-0.17, -0.2, 0]
          rpy: [0, 0, '-pi/2']
      part_1:
        type: gear_part
        pose:
          xyz: [-0.06, 0.04, 0]
          rpy: [0, 0, 2.6737]
      part_2:
        type: piston_rod_part
        pose:
          xyz: [0.14, 0.14, 0]
          rpy: [0, 0, -0.6495]
      part_3:
        type: pulley_part
        pose:
          xyz: [0.04, -0.11, 0]
          rpy: [0, 0, -1.2747]
      part_4:
        type: pulley_part
        pose:
          xyz: [-0.1, 0.21, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin4:
    models:
      pulley_part:
        xyz_start: [0.205, 0.135, 0]
        xyz_end: [0.455, 0.445, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      disk_part:
        xyz_start: [0.29, 0.445, 0]
        xyz_end: [0.455, 0.445, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.28, 0.12, 0]
        xyz_end: [0.47, 0.48, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 3
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.1, 0.095, 0]
        xyz_end: [0.49, 0.245, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 3
      gear_part:
        xyz_start: [0.345, 0.355, 0]
        xyz_end: [0.45, 0.52, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.15, 0.435, 0]
        xyz_end: [0.46, 0.435, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1

belt_models:
  gasket_part:
    27.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

faulty_products:
  - gear_part_66
  - gear_part_140

random_seed: 223
