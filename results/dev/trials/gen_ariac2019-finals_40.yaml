# raekit generate: profile ariac2019-finals seed 40; challenges: faulty, flipped, blackout, interruption, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv2; 6 products per shipment: 2 disk_part, 2 gear_part, 2 piston_rod_part
# - order_1 (priority 3 in ARIAC 2019), announced after 3 unwanted products: 1 shipment to any; 4 products: 1 gear_part, 2 piston_rod_part, 1 pulley_part
# - hand-off: gear_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: disk_part is only in bin6, which only arm1 reaches; agv2 wants it
# - sensor blackout after 1 products for 95 s
# - faulty: piston_rod_part_77, piston_rod_part_28, pulley_part_143
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 5
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: disk_part
    order_part3: gear_part
    order_part4: pulley_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv2]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [-0.19, -0.27, 0]
          rpy: [0, 0, -0.5198]
      part_1:
        type: order_part1
        pose:
          xyz: [-0.04, 0.28, 0]
          rpy: [0, 0, 1.2138]
      part_2:
        type: order_part2
        pose:
          xyz: [-0.05, -0.14, 0]
          rpy: [0, 0, 'pi']
      part_3:
        type: order_part1
        pose:
          xyz: [0.04, 0.03, 0]
          rpy: [0, 0, 'pi/4']
      part_4:
        type: order_part2
        pose:
          xyz: [0.17, 0.18, 0]
          rpy: [0, 0, -0.3931]
      part_5:
        type: order_part3
        pose:
          xyz: [-0.06, 0.18, 0]
          rpy: [0, 0, 0]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 3
    shipment_count: 1
    destinations: [any]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0.08, 0.13, 0]
          rpy: [0, 0, 'pi/2']
      part_1:
        type: order_part1
        pose:
          xyz: [0.21, -0.22, 0]
          rpy: [0, 0, 0]
      part_2:
        type: order_part4
        pose:
          xyz: [-0.09, -0.17, 0]
          rpy: ['pi', 0, 0.0874]
      part_3:
        type: order_part3
        pose:
          xyz: [-0.02, 0, 0]
          rpy: [0, 0, 0.3505]

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.18, 0.135, 0]
        xyz_end: [0.285, 0.455, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 3
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.115, 0.245, 0]
        xyz_end: [0.495, 0.455, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 3
  bin4:
    models:
      pulley_part:
        xyz_start: [0.16, 0.16, 0]
        xyz_end: [0.45, 0.46, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.105, 0.055, 0]
        xyz_end: [0.495, 0.325, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 3
  bin6:
    models:
      disk_part:
        xyz_start: [0.095, 0.165, 0]
        xyz_end: [0.285, 0.495, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 3

belt_models:
  piston_rod_part:
    9.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]

sensor_blackout:
  product_count: 1
  duration: 95

faulty_products:
  - piston_rod_part_77
  - piston_rod_part_28
  - pulley_part_143

random_seed: 876
