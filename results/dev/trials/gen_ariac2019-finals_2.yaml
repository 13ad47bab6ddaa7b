# raekit generate: profile ariac2019-finals seed 2; challenges: interruption, handoff
# - order_0, announced at 0 s: 1 shipment to agv2; 2 products: 1 disk_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced at 25 s: 2 shipments to agv2, agv2; 4 products per shipment: 1 gear_part, 2 piston_rod_part, 1 pulley_part
# - hand-off: piston_rod_part is only in bin6, which only arm1 reaches; agv2 wants it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: gear_part
    order_part3: disk_part
    order_part4: pulley_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv2]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [0, 0.23, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: order_part4
        pose:
          xyz: [0.07, -0.11, 0]
          rpy: [0, 0, -2.6034]
  order_1:
    announcement_condition: time
    announcement_condition_value: 25.0
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [0.04, -0.3, 0]
          rpy: [0, 0, '-3*pi/4']
      part_1:
        type: order_part4
        pose:
          xyz: [0.11, -0.04, 0]
          rpy: [0, 0, 0]
      part_2:
        type: order_part1
        pose:
          xyz: [-0.21, -0.02, 0]
          rpy: [0, 0, 'pi']
      part_3:
        type: order_part1
        pose:
          xyz: [0.09, 0.18, 0]
          rpy: [0, 0, 'pi']

models_over_bins:
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.17, 0.135, 0]
        xyz_end: [0.345, 0.375, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.1, 0.215, 0]
        xyz_end: [0.205, 0.36, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      pulley_part:
        xyz_start: [0.175, 0.135, 0]
        xyz_end: [0.465, 0.445, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      disk_part:
        xyz_start: [0.12, 0.455, 0]
        xyz_end: [0.12, 0.455, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: disk_part
        pose:
          xyz: [-0.39, 1.29, 0.72]
          rpy: [0, 0, '-pi/2']

random_seed: 622
