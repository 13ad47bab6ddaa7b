# raekit generate: profile ariac2019-finals seed 36; challenges: faulty, interruption
# - order_0, announced at 0 s: 2 shipments to agv1, agv1; 8 products per shipment: 3 gasket_part, 5 gear_part
# - order_1 (priority 3 in ARIAC 2019), announced at 85 s: 1 shipment to agv1; 5 products: 1 disk_part, 2 gasket_part, 1 piston_rod_part, 1 pulley_part
# - faulty: gear_part_7, gear_part_10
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
    destinations: [agv1, agv1]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [-0.19, 0.02, 0]
          rpy: [0, 0, -2.4409]
      part_1:
        type: gasket_part
        pose:
          xyz: [0.15, 0.22, 0]
          rpy: [0, 0, 1.4222]
      part_2:
        type: gear_part
        pose:
          xyz: [0.1, -0.12, 0]
          rpy: [0, 0, '-3*pi/4']
      part_3:
        type: gear_part
        pose:
          xyz: [-0.04, 0.3, 0]
          rpy: [0, 0, '-pi/2']
      part_4:
        type: gasket_part
        pose:
          xyz: [-0.07, 0.12, 0]
          rpy: [0, 0, '3*pi/4']
      part_5:
        type: gasket_part
        pose:
          xyz: [-0.06, -0.08, 0]
          rpy: [0, 0, 0.0345]
      part_6:
        type: gear_part
        pose:
          xyz: [-0.14, 0.28, 0]
          rpy: [0, 0, -0.3829]
      part_7:
        type: gear_part
        pose:
          xyz: [0.17, -0.02, 0]
          rpy: [0, 0, 'pi/2']
  order_1:
    announcement_condition: time
    announcement_condition_value: 85.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.16, 0.12, 0]
          rpy: [0, 0, 2.5816]
      part_1:
        type: gasket_part
        pose:
          xyz: [0.14, -0.13, 0]
          rpy: [0, 0, 0]
      part_2:
        type: gasket_part
        pose:
          xyz: [-0.13, -0.14, 0]
          rpy: [0, 0, 'pi/4']
      part_3:
        type: pulley_part
        pose:
          xyz: [0.05, 0.1, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: disk_part
        pose:
          xyz: [-0.07, -0.27, 0]
          rpy: [0, 0, '-3*pi/4']

models_over_bins:
  bin1:
    models:
      gasket_part:
        xyz_start: [0.17, 0.26, 0]
        xyz_end: [0.53, 0.475, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 4
        num_models_y: 2
  bin3:
    models:
      pulley_part:
        xyz_start: [0.205, 0.135, 0]
        xyz_end: [0.445, 0.135, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
      gear_part:
        xyz_start: [0.12, 0.355, 0]
        xyz_end: [0.52, 0.545, 0]
        rpy: [0, 0, 0]
        num_models_x: 5
        num_models_y: 3
  bin2:
    models:
      disk_part:
        xyz_start: [0.1, 0.475, 0]
        xyz_end: [0.39, 0.475, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 1
      piston_rod_part:
        xyz_start: [0.39, 0.07, 0]
        xyz_end: [0.39, 0.23, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 1
        num_models_y: 3
  bin4:
    models:
      gasket_part:
        xyz_start: [0.195, 0.07, 0]
        xyz_end: [0.46, 0.51, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 5

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: disk_part
        pose:
          xyz: [-0.495, 1.235, 0.72]
          rpy: [0, 0, '-3*pi/4']

faulty_products:
  - gear_part_7
  - gear_part_10

