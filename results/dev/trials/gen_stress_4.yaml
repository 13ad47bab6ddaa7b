# raekit generate: profile stress seed 4; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 8 products per shipment: 3 gasket_part, 1 gear_part, 3 piston_rod_part, 1 pulley_part
# - order_0_update_0 (replaces order_0), announced after 1 unwanted product: 2 shipments to agv2, agv1; 8 products per shipment: 2 disk_part, 3 gasket_part, 2 gear_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced at 75 s: 2 shipments to agv1, agv1; 8 products per shipment: 2 disk_part, 2 gasket_part, 2 gear_part, 1 piston_rod_part, 1 pulley_part
# - belt-only type: pulley_part (1 per cycle, 5 cycles; none in the bins)
# - hand-off: disk_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: gear_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: pulley_part held over agv1's tray falls onto it
# - drop: disk_part held over agv1's tray falls onto it
# - sensor blackout after 2 products for 65 s
# - too few: 9 good gasket_part for 10 wanted
# - faulty: disk_part_14, gasket_part_128, gasket_part_11
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 5
  model_type_aliases:
    order_part1: gasket_part
    order_part2: piston_rod_part
    order_part3: pulley_part
    order_part4: disk_part
    order_part5: gear_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [-0.05, -0.21, 0]
          rpy: [0, 0, '-3*pi/4']
      part_1:
        type: order_part2
        pose:
          xyz: [-0.02, 0.3, 0]
          rpy: [0, 0, 'pi/2']
      part_2:
        type: order_part1
        pose:
          xyz: [0.13, -0.07, 0]
          rpy: [0, 0, 0.9433]
      part_3:
        type: order_part2
        pose:
          xyz: [-0.21, -0.1, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part5
        pose:
          xyz: [0.02, -0.03, 0]
          rpy: [0, 0, '-pi/4']
      part_5:
        type: order_part2
        pose:
          xyz: [0.12, -0.26, 0]
          rpy: [0, 0, 'pi/4']
      part_6:
        type: order_part1
        pose:
          xyz: [0.15, 0.23, 0]
          rpy: [0, 0, '-pi/2']
      part_7:
        type: order_part3
        pose:
          xyz: [-0.11, 0.11, 0]
          rpy: ['pi', 0, 0.4980]
  order_0_update_0:
    announcement_condition: unwanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part5
        pose:
          xyz: [0.02, -0.03, 0]
          rpy: [0, 0, '-pi/4']
      part_1:
        type: order_part1
        pose:
          xyz: [0.13, -0.07, 0]
          rpy: [0, 0, 0.9433]
      part_2:
        type: order_part1
        pose:
          xyz: [0.15, 0.23, 0]
          rpy: [0, 0, '-pi/2']
      part_3:
        type: order_part1
        pose:
          xyz: [-0.05, -0.21, 0]
          rpy: [0, 0, '-3*pi/4']
      part_4:
        type: order_part3
        pose:
          xyz: [-0.06, 0.13, 0]
          rpy: ['pi', 0, 'pi/2']
      part_5:
        type: order_part5
        pose:
          xyz: [0.03, -0.29, 0]
          rpy: [0, 0, 2.3781]
      part_6:
        type: order_part4
        pose:
          xyz: [-0.17, -0.09, 0]
          rpy: [0, 0, -0.8555]
      part_7:
        type: order_part4
        pose:
          xyz: [0.17, -0.24, 0]
          rpy: [0, 0, -1.9854]
  order_1:
    announcement_condition: time
    announcement_condition_value: 75.0
    shipment_count: 2
    destinations: [agv1, agv1]
    products:
      part_0:
        type: order_part5
        pose:
          xyz: [-0.12, 0.3, 0]
          rpy: [0, 0, '3*pi/4']
      part_1:
        type: order_part2
        pose:
          xyz: [-0.09, -0.23, 0]
          rpy: [0, 0, 'pi/4']
      part_2:
        type: order_part1
        pose:
          xyz: [-0.18, 0.12, 0]
          rpy: [0, 0, 1.4913]
      part_3:
        type: order_part4
        pose:
          xyz: [0.14, -0.23, 0]
          rpy: [0, 0, 'pi']
      part_4:
        type: order_part4
        pose:
          xyz: [-0.16, -0.07, 0]
          rpy: [0, 0, 1.9803]
      part_5:
        type: order_part3
        pose:
          xyz: [0.06, -0.05, 0]
          rpy: ['pi', 0, -0.5869]
      part_6:
        type: order_part5
        pose:
          xyz: [0.16, 0.14, 0]
          rpy: [0, 0, 0.2385]
      part_7:
        type: order_part1
        pose:
          xyz: [0.06, 0.2, 0]
          rpy: [0, 0, 'pi/4']

models_over_bins:
  bin1:
    models:
      disk_part:
        xyz_start: [0.08, 0.115, 0]
        xyz_end: [0.515, 0.495, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 4
        num_models_y: 3
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.085, 0.3, 0]
        xyz_end: [0.52, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 2
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.135, 0.195, 0]
        xyz_end: [0.495, 0.535, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 5
  bin4:
    models:
      gasket_part:
        xyz_start: [0.075, 0.13, 0]
        xyz_end: [0.535, 0.405, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 5
        num_models_y: 2
  bin5:
    models:
      gasket_part:
        xyz_start: [0.245, 0.275, 0]
        xyz_end: [0.245, 0.275, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 1
        num_models_y: 1
  bin6:
    models:
      gear_part:
        xyz_start: [0.31, 0.175, 0]
        xyz_end: [0.52, 0.515, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gear_part
        pose:
          xyz: [-0.46, 1.861, 0.72]
          rpy: [0, 0, 'pi/2']

belt_models:
  piston_rod_part:
    24.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0.9415]
  pulley_part:
    39.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0.9447]

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.4, 0]
      max:
        xyz: [0.3, 0.4, 0.5]
      destination:
        xyz: [-0.14, 0.24, 0.15]
        rpy: [0, 0, -0.0977]
      product_type_to_drop: order_part3
    above_agv_1_b:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [0.02, 0.19, 0.15]
        rpy: [0, 0, -0.3911]
      product_type_to_drop: order_part4

sensor_blackout:
  product_count: 2
  duration: 65

faulty_products:
  - disk_part_14
  - gasket_part_128
  - gasket_part_11

random_seed: 885
