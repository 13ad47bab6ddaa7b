# raekit generate: profile ariac2019-finals seed 13; challenges: interruption
# - order_0, announced at 0 s: 2 shipments to agv1, agv1; 7 products per shipment: 3 gasket_part, 4 gear_part
# - order_1 (priority 3 in ARIAC 2019), announced at 40 s: 1 shipment to agv1; 6 products: 6 disk_part
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 8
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
          xyz: [0.06, 0.21, 0]
          rpy: [0, 0, '-pi/4']
      part_1:
        type: gear_part
        pose:
          xyz: [-0.17, 0.01, 0]
          rpy: [0, 0, 'pi']
      part_2:
        type: gear_part
        pose:
          xyz: [-0.17, -0.09, 0]
          rpy: [0, 0, '3*pi/4']
      part_3:
        type: gasket_part
        pose:
          xyz: [-0.08, -0.26, 0]
          rpy: [0, 0, 2.7478]
      part_4:
        type: gasket_part
        pose:
          xyz: [0, -0.04, 0]
          rpy: [0, 0, 'pi/4']
      part_5:
        type: gasket_part
        pose:
          xyz: [-0.12, 0.18, 0]
          rpy: [0, 0, -0.9834]
      part_6:
        type: gear_part
        pose:
          xyz: [0.16, -0.28, 0]
          rpy: [0, 0, 2.2706]
  order_1:
    announcement_condition: time
    announcement_condition_value: 40.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [-0.08, 0.14, 0]
          rpy: [0, 0, 'pi/4']
      part_1:
        type: disk_part
        pose:
          xyz: [0, -0.01, 0]
          rpy: [0, 0, -2.1534]
      part_2:
        type: disk_part
        pose:
          xyz: [-0.04, -0.2, 0]
          rpy: [0, 0, 0.7083]
      part_3:
        type: disk_part
        pose:
          xyz: [0.12, 0.14, 0]
          rpy: [0, 0, 1.0595]
      part_4:
        type: disk_part
        pose:
          xyz: [-0.16, 0, 0]
          rpy: [0, 0, 0]
      part_5:
        type: disk_part
        pose:
          xyz: [0.13, -0.2, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin2:
    models:
      gasket_part:
        xyz_start: [0.16, 0.335, 0]
        xyz_end: [0.42, 0.335, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      disk_part:
        xyz_start: [0.09, 0.085, 0]
        xyz_end: [0.39, 0.27, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.22, 0.355, 0]
        xyz_end: [0.41, 0.545, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 3
  bin5:
    models:
      gasket_part:
        xyz_start: [0.21, 0.065, 0]
        xyz_end: [0.42, 0.315, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3

belt_models:
  disk_part:
    6.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -2.5615]

random_seed: 918
