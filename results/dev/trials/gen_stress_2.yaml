# raekit generate: profile stress seed 2; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv1; 8 products per shipment: 1 disk_part, 2 gasket_part, 1 gear_part, 2 piston_rod_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced at 30 s: 2 shipments to agv2, agv2; 8 products per shipment: 1 disk_part, 2 gasket_part, 1 gear_part, 2 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 1 unwanted product: 2 shipments to any, agv1; 8 products per shipment: 2 disk_part, 2 gear_part, 2 piston_rod_part, 2 pulley_part
# - belt-only type: gasket_part (1 per cycle, 8 cycles; none in the bins)
# - hand-off: gear_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: piston_rod_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: disk_part held over agv2's tray falls onto it
# - drop: gear_part held over agv1's tray falls onto it
# - sensor blackout after 2 products for 90 s
# - too few: 4 good disk_part for 6 wanted
# - faulty: disk_part_45, disk_part_146, piston_rod_part_135
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 8
  model_type_aliases:
    order_part1: pulley_part
    order_part2: disk_part
    order_part3: piston_rod_part
    order_part4: gasket_part
    order_part5: gear_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv1]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [0, -0.27, 0]
          rpy: [0, 0, '-pi/2']
      part_1:
        type: order_part1
        pose:
          xyz: [0.04, 0.13, 0]
          rpy: [0, 0, -1.6664]
      part_2:
        type: order_part4
        pose:
          xyz: [0.13, -0.21, 0]
          rpy: [0, 0, '3*pi/4']
      part_3:
        type: order_part1
        pose:
          xyz: [-0.12, -0.11, 0]
          rpy: ['pi', 0, -2.9751]
      part_4:
        type: order_part4
        pose:
          xyz: [-0.15, 0.19, 0]
          rpy: [0, 0, -1.9460]
      part_5:
        type: order_part3
        pose:
          xyz: [0.14, -0.01, 0]
          rpy: [0, 0, -0.7604]
      part_6:
        type: order_part5
        pose:
          xyz: [-0.15, -0.28, 0]
          rpy: [0, 0, 1.3511]
      part_7:
        type: order_part3
        pose:
          xyz: [0.21, 0.18, 0]
          rpy: [0, 0, 'pi']
  order_0_update_0:
    announcement_condition: time
    announcement_condition_value: 30.0
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: order_part4
        pose:
          xyz: [0.13, -0.21, 0]
          rpy: [0, 0, '3*pi/4']
      part_1:
        type: order_part2
        pose:
          xyz: [0, -0.27, 0]
          rpy: [0, 0, '-pi/2']
      part_2:
        type: order_part4
        pose:
          xyz: [-0.15, 0.19, 0]
          rpy: [0, 0, -1.9460]
      part_3:
        type: order_part1
        pose:
          xyz: [-0.12, -0.11, 0]
          rpy: ['pi', 0, -2.9751]
      part_4:
        type: order_part5
        pose:
          xyz: [-0.15, -0.28, 0]
          rpy: [0, 0, 1.3511]
      part_5:
        type: order_part3
        pose:
          xyz: [0.18, 0.04, 0]
          rpy: [0, 0, 0]
      part_6:
        type: order_part1
        pose:
          xyz: [0.01, 0.1, 0]
          rpy: [0, 0, 2.6222]
      part_7:
        type: order_part3
        pose:
          xyz: [0.21, 0.25, 0]
          rpy: [0, 0, 0]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [any, agv1]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [0.17, -0.1, 0]
          rpy: [0, 0, -2.8522]
      part_1:
        type: order_part3
        pose:
          xyz: [0.15, 0.13, 0]
          rpy: [0, 0, 2.1619]
      part_2:
        type: order_part1
        pose:
          xyz: [-0.01, -0.11, 0]
          rpy: ['pi', 0, 3.0969]
      part_3:
        type: order_part1
        pose:
          xyz: [-0.05, 0.18, 0]
          rpy: [0, 0, 2.3366]
      part_4:
        type: order_part2
        pose:
          xyz: [-0.17, -0.25, 0]
          rpy: [0, 0, -0.0223]
      part_5:
        type: order_part2
        pose:
          xyz: [0.16, -0.27, 0]
          rpy: [0, 0, 0.2502]
      part_6:
        type: order_part5
        pose:
          xyz: [0.15, 0.24, 0]
          rpy: [0, 0, -0.3408]
      part_7:
        type: order_part5
        pose:
          xyz: [0.01, -0.29, 0]
          rpy: [0, 0, -2.9544]

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.12, 0.225, 0]
        xyz_end: [0.39, 0.545, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 3
  bin2:
    models:
      disk_part:
        xyz_start: [0.09, 0.34, 0]
        xyz_end: [0.39, 0.51, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 2
  bin3:
    models:
      pulley_part:
        xyz_start: [0.2, 0.135, 0]
        xyz_end: [0.45, 0.435, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      pulley_part:
        xyz_start: [0.145, 0.175, 0]
        xyz_end: [0.43, 0.425, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      pulley_part:
        xyz_start: [0.295, 0.225, 0]
        xyz_end: [0.295, 0.225, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.165, 0.11, 0]
        xyz_end: [0.525, 0.5, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gear_part
        pose:
          xyz: [-0.445, -2.121, 0.72]
          rpy: [0, 0, '-pi/2']
      extra_part_1:
        type: gear_part
        pose:
          xyz: [-0.07, -1.761, 0.72]
          rpy: [0, 0, 'pi']

belt_models:
  gasket_part:
    33.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.6785]

drops:
  drop_regions:
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.3, -0.4, 0]
      max:
        xyz: [0.3, 0.4, 0.5]
      destination:
        xyz: [0.11, -0.05, 0.15]
        rpy: [0, 0, 0.0652]
      product_type_to_drop: order_part2
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.4, -0.3, 0]
      max:
        xyz: [0.4, 0.3, 0.5]
      destination:
        xyz: [-0.14, 0.21, 0.15]
        rpy: [0, 0, -0.3585]
      product_type_to_drop: order_part5

sensor_blackout:
  product_count: 2
  duration: 90

faulty_products:
  - disk_part_45
  - disk_part_146
  - piston_rod_part_135

random_seed: 610
