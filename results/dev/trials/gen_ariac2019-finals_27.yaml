# raekit generate: profile ariac2019-finals seed 27; challenges: flipped, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 5 products per shipment: 1 disk_part, 1 gasket_part, 1 gear_part, 2 pulley_part
# - hand-off: disk_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: gear_part is only in bin6, which only arm1 reaches; agv2 wants it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 9
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: pulley_part
        pose:
          xyz: [-0.05, 0.08, 0]
          rpy: ['pi', 0, 'pi/2']
      part_1:
        type: disk_part
        pose:
          xyz: [0.07, -0.09, 0]
          rpy: [0, 0, 'pi/2']
      part_2:
        type: pulley_part
        pose:
          xyz: [-0.12, -0.18, 0]
          rpy: ['pi', 0, '-3*pi/4']
      part_3:
        type: gear_part
        pose:
          xyz: [0.19, -0.16, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: gasket_part
        pose:
          xyz: [0.13, 0.23, 0]
          rpy: [0, 0, '-3*pi/4']

models_over_bins:
  bin1:
    models:
      disk_part:
        xyz_start: [0.13, 0.095, 0]
        xyz_end: [0.285, 0.285, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      pulley_part:
        xyz_start: [0.195, 0.195, 0]
        xyz_end: [0.44, 0.465, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      gasket_part:
        xyz_start: [0.215, 0.13, 0]
        xyz_end: [0.485, 0.27, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      gear_part:
        xyz_start: [0.37, 0.34, 0]
        xyz_end: [0.475, 0.485, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2

belt_models:
  piston_rod_part:
    33.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0.1693]

