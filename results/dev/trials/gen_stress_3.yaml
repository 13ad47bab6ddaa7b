# raekit generate: profile stress seed 3; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 8 products per shipment: 6 disk_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced at 15 s: 2 shipments to agv2, agv1; 8 products per shipment: 4 disk_part, 2 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced at 85 s: 2 shipments to any, agv1; 8 products per shipment: 2 gasket_part, 6 gear_part
# - belt-only type: gasket_part (1 per cycle, 6 cycles; none in the bins)
# - hand-off: piston_rod_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: pulley_part held over agv1's tray falls onto it
# - drop: pulley_part held over agv1's tray falls onto it
# - sensor blackout after 3 products for 80 s
# - too few: 11 good gear_part for 12 wanted
# - faulty: gear_part_4, pulley_part_6, pulley_part_11
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 6
  model_type_aliases:
    order_part1: gear_part
    order_part2: pulley_part
    order_part3: gasket_part
    order_part4: piston_rod_part
    order_part5: disk_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part5
        pose:
          xyz: [0.16, 0.27, 0]
          rpy: [0, 0, 1.6260]
      part_1:
        type: order_part2
        pose:
          xyz: [-0.12, 0.21, 0]
          rpy: ['pi', 0, -2.5434]
      part_2:
        type: order_part5
        pose:
          xyz: [-0.17, -0.23, 0]
          rpy: [0, 0, '3*pi/4']
      part_3:
        type: order_part5
        pose:
          xyz: [-0.17, 0.02, 0]
          rpy: [0, 0, 'pi/4']
      part_4:
        type: order_part2
        pose:
          xyz: [0.12, -0.13, 0]
          rpy: [0, 0, 2.6929]
      part_5:
        type: order_part5
        pose:
          xyz: [0.16, 0.1, 0]
          rpy: [0, 0, '-pi/2']
      part_6:
        type: order_part5
        pose:
          xyz: [-0.02, -0.27, 0]
          rpy: [0, 0, 0]
      part_7:
        type: order_part5
        pose:
          xyz: [-0.08, -0.11, 0]
          rpy: [0, 0, 1.1804]
  order_0_update_0:
    announcement_condition: time
    announcement_condition_value: 15.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [0.12, -0.13, 0]
          rpy: [0, 0, 2.6929]
      part_1:
        type: order_part5
        pose:
          xyz: [-0.17, 0.02, 0]
          rpy: [0, 0, 'pi/4']
      part_2:
        type: order_part5
        pose:
          xyz: [-0.08, -0.11, 0]
          rpy: [0, 0, 1.1804]
      part_3:
        type: order_part5
        pose:
          xyz: [0.16, 0.27, 0]
          rpy: [0, 0, 1.6260]
      part_4:
        type: order_part2
        pose:
          xyz: [0.02, 0.11, 0]
          rpy: [0, 0, 0.0656]
      part_5:
        type: order_part4
        pose:
          xyz: [-0.18, -0.24, 0]
          rpy: [0, 0, -2.9763]
      part_6:
        type: order_part5
        pose:
          xyz: [-0.03, -0.27, 0]
          rpy: [0, 0, -2.4880]
      part_7:
        type: order_part4
        pose:
          xyz: [-0.12, 0.31, 0]
          rpy: [0, 0, '-pi/2']
  order_1:
    announcement_condition: time
    announcement_condition_value: 85.0
    shipment_count: 2
    destinations: [any, agv1]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [-0.2, -0.14, 0]
          rpy: [0, 0, 'pi/2']
      part_1:
        type: order_part1
        pose:
          xyz: [-0.17, -0.28, 0]
          rpy: [0, 0, '3*pi/4']
      part_2:
        type: order_part3
        pose:
          xyz: [-0.01, -0.13, 0]
          rpy: [0, 0, -2.4427]
      part_3:
        type: order_part1
        pose:
          xyz: [-0.05, 0.12, 0]
          rpy: [0, 0, 1.8205]
      part_4:
        type: order_part1
        pose:
          xyz: [0.15, 0.04, 0]
          rpy: [0, 0, '-pi/4']
      part_5:
        type: order_part1
        pose:
          xyz: [-0.11, -0.06, 0]
          rpy: [0, 0, -2.1754]
      part_6:
        type: order_part1
        pose:
          xyz: [-0.15, 0.06, 0]
          rpy: [0, 0, 0.0072]
      part_7:
        type: order_part3
        pose:
          xyz: [0.13, 0.19, 0]
          rpy: [0, 0, 2.8938]

models_over_bins:
  bin1:
    models:
      pulley_part:
        xyz_start: [0.175, 0.14, 0]
        xyz_end: [0.42, 0.44, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.095, 0.185, 0]
        xyz_end: [0.475, 0.425, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 2
  bin5:
    models:
      gear_part:
        xyz_start: [0.1, 0.055, 0]
        xyz_end: [0.445, 0.245, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 4
        num_models_y: 3
  bin2:
    models:
      pulley_part:
        xyz_start: [0.135, 0.47, 0]
        xyz_end: [0.395, 0.47, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      pulley_part:
        xyz_start: [0.205, 0.17, 0]
        xyz_end: [0.47, 0.455, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      disk_part:
        xyz_start: [0.165, 0.08, 0]
        xyz_end: [0.495, 0.515, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 4

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: pulley_part
        pose:
          xyz: [-0.235, -1.225, 0.72]
          rpy: [0, 0, -1.8936]
      extra_part_1:
        type: piston_rod_part
        pose:
          xyz: [-0.19, 1.921, 0.72]
          rpy: [0, 0, 'pi/4']
      extra_part_2:
        type: disk_part
        pose:
          xyz: [-0.465, -1.285, 0.72]
          rpy: [0, 0, 'pi/4']

belt_models:
  gasket_part:
    6.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -2.5206]
  disk_part:
    36.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '3*pi/4']

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.4, 0]
      max:
        xyz: [0.3, 0.4, 0.5]
      destination:
        xyz: [0.05, 0.12, 0.15]
        rpy: [0, 0, 0.4296]
      product_type_to_drop: order_part2
    above_agv_1_b:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [0.08, -0.13, 0.15]
        rpy: [0, 0, -0.1466]
      product_type_to_drop: order_part2

sensor_blackout:
  product_count: 3
  duration: 80

faulty_products:
  - gear_part_4
  - pulley_part_6
  - pulley_part_11

