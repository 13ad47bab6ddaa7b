# raekit generate: profile stress seed 6; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, any; 8 products per shipment: 3 gasket_part, 1 gear_part, 2 piston_rod_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced after 1 wanted product: 2 shipments to agv2, any; 8 products per shipment: 2 gasket_part, 2 gear_part, 2 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced at 75 s: 2 shipments to agv2, agv1; 8 products per shipment: 2 disk_part, 3 gasket_part, 2 piston_rod_part, 1 pulley_part
# - belt-only type: gasket_part (2 per cycle, 7 cycles; none in the bins)
# - hand-off: disk_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: piston_rod_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: disk_part held over agv1's tray falls onto it
# - drop: piston_rod_part held over agv2's tray falls onto it
# - sensor blackout after 2 products for 30 s
# - too few: 5 good pulley_part for 6 wanted
# - faulty: pulley_part_103, pulley_part_28
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 7
  model_type_aliases:
    order_part1: gasket_part
    order_part2: gear_part
    order_part3: piston_rod_part
    order_part4: pulley_part
    order_part5: disk_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, any]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [0.21, -0.25, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: order_part1
        pose:
          xyz: [-0.18, -0.14, 0]
          rpy: [0, 0, -1.6121]
      part_2:
        type: order_part4
        pose:
          xyz: [0.07, -0.09, 0]
          rpy: ['pi', 0, 0]
      part_3:
        type: order_part3
        pose:
          xyz: [-0.14, 0.02, 0]
          rpy: [0, 0, '-pi/2']
      part_4:
        type: order_part2
        pose:
          xyz: [0.03, 0.1, 0]
          rpy: [0, 0, 0]
      part_5:
        type: order_part1
        pose:
          xyz: [0.13, 0.22, 0]
          rpy: [0, 0, -2.1451]
      part_6:
        type: order_part1
        pose:
          xyz: [0.01, -0.27, 0]
          rpy: [0, 0, 0]
      part_7:
        type: order_part4
        pose:
          xyz: [-0.12, 0.19, 0]
          rpy: ['pi', 0, -0.3856]
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [agv2, any]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [-0.14, 0.02, 0]
          rpy: [0, 0, '-pi/2']
      part_1:
        type: order_part1
        pose:
          xyz: [-0.18, -0.14, 0]
          rpy: [0, 0, -1.6121]
      part_2:
        type: order_part3
        pose:
          xyz: [0.21, -0.25, 0]
          rpy: [0, 0, 'pi']
      part_3:
        type: order_part1
        pose:
          xyz: [0.01, -0.27, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part2
        pose:
          xyz: [0.03, 0.1, 0]
          rpy: [0, 0, 0]
      part_5:
        type: order_part4
        pose:
          xyz: [0.07, -0.07, 0]
          rpy: ['pi', 0, '-3*pi/4']
      part_6:
        type: order_part2
        pose:
          xyz: [0.14, 0.09, 0]
          rpy: [0, 0, '-pi/4']
      part_7:
        type: order_part4
        pose:
          xyz: [-0.12, 0.2, 0]
          rpy: [0, 0, 1.7166]
  order_1:
    announcement_condition: time
    announcement_condition_value: 75.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part4
        pose:
          xyz: [-0.08, -0.21, 0]
          rpy: ['pi', 0, -1.0715]
      part_1:
        type: order_part3
        pose:
          xyz: [0.08, -0.11, 0]
          rpy: [0, 0, 1.0977]
      part_2:
        type: order_part3
        pose:
          xyz: [0.13, -0.3, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: order_part5
        pose:
          xyz: [-0.17, -0.03, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: order_part1
        pose:
          xyz: [0.02, 0.05, 0]
          rpy: [0, 0, 0.7545]
      part_5:
        type: order_part1
        pose:
          xyz: [-0.14, 0.18, 0]
          rpy: [0, 0, 0.8515]
      part_6:
        type: order_part1
        pose:
          xyz: [0.11, 0.27, 0]
          rpy: [0, 0, 'pi']
      part_7:
        type: order_part5
        pose:
          xyz: [0.17, -0.01, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin3:
    models:
      pulley_part:
        xyz_start: [0.47, 0.245, 0]
        xyz_end: [0.47, 0.245, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 1
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.14, 0.15, 0]
        xyz_end: [0.46, 0.455, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.085, 0.115, 0]
        xyz_end: [0.52, 0.475, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 3
  bin1:
    models:
      disk_part:
        xyz_start: [0.175, 0.335, 0]
        xyz_end: [0.325, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.135, 0.345, 0]
        xyz_end: [0.455, 0.345, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1
  bin5:
    models:
      gear_part:
        xyz_start: [0.365, 0.355, 0]
        xyz_end: [0.525, 0.545, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gear_part
        pose:
          xyz: [-0.06, 1.05, 0.72]
          rpy: [0, 0, 2.6451]
      extra_part_1:
        type: disk_part
        pose:
          xyz: [-0.315, -2.076, 0.72]
          rpy: [0, 0, 0.0157]

belt_models:
  gear_part:
    12.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -1.8944]
  gasket_part:
    27.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]
    39.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 1.7161]

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [-0.12, -0.11, 0.15]
        rpy: [0, 0, -0.3109]
      product_type_to_drop: order_part5
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.4, -0.4, 0]
      max:
        xyz: [0.4, 0.4, 0.5]
      destination:
        xyz: [-0.13, 0.2, 0.15]
        rpy: [0, 0, 0.4702]
      product_type_to_drop: order_part3

sensor_blackout:
  product_count: 2
  duration: 30

faulty_products:
  - pulley_part_103
  - pulley_part_28

random_seed: 817
