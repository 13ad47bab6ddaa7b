# raekit generate: profile ariac2019-finals seed 16; challenges: blackout, interruption, belt-only-type, handoff
# - order_0, announced at 0 s: 1 shipment to any; 4 products: 1 disk_part, 2 piston_rod_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 2 unwanted products: 1 shipment to agv2; 2 products: 1 gear_part, 1 pulley_part
# - belt-only type: pulley_part (1 per cycle, 8 cycles; none in the bins)
# - hand-off: gear_part is only in bin6, which only arm1 reaches; agv2 wants it
# - sensor blackout after 2 products for 65 s
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 8
  model_type_aliases:
    order_part1: disk_part
    order_part2: pulley_part
    order_part3: gear_part
    order_part4: piston_rod_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [any]
    products:
      part_0:
        type: order_part4
        pose:
          xyz: [-0.11, -0.11, 0]
          rpy: [0, 0, '3*pi/4']
      part_1:
        type: order_part1
        pose:
          xyz: [0.14, -0.17, 0]
          rpy: [0, 0, -3.0647]
      part_2:
        type: order_part4
        pose:
          xyz: [0.05, -0.07, 0]
          rpy: [0, 0, -0.5341]
      part_3:
        type: order_part2
        pose:
          xyz: [-0.02, 0.21, 0]
          rpy: [0, 0, '-3*pi/4']
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 2
    shipment_count: 1
    destinations: [agv2]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [-0.04, -0.16, 0]
          rpy: [0, 0, 'pi/2']
      part_1:
        type: order_part2
        pose:
          xyz: [0.08, 0.01, 0]
          rpy: [0, 0, 'pi/2']

models_over_bins:
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.345, 0.3, 0]
        xyz_end: [0.485, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.125, 0.075, 0]
        xyz_end: [0.34, 0.535, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 5
  bin5:
    models:
      disk_part:
        xyz_start: [0.085, 0.145, 0]
        xyz_end: [0.24, 0.29, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      gear_part:
        xyz_start: [0.225, 0.26, 0]
        xyz_end: [0.365, 0.375, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gear_part
        pose:
          xyz: [-0.145, 1.796, 0.72]
          rpy: [0, 0, 2.0340]
      extra_part_1:
        type: piston_rod_part
        pose:
          xyz: [-0.065, -0.283, 0.72]
          rpy: [0, 0, 'pi']

belt_models:
  pulley_part:
    12.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]
  disk_part:
    30.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -1.5327]

sensor_blackout:
  product_count: 2
  duration: 65

