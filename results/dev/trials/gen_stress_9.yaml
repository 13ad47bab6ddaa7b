# raekit generate: profile stress seed 9; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, any; 8 products per shipment: 4 disk_part, 2 piston_rod_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced after 5 wanted products: 2 shipments to agv1, any; 7 products per shipment: 3 disk_part, 2 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced at 65 s: 2 shipments to agv2, agv1; 8 products per shipment: 3 disk_part, 1 gasket_part, 2 gear_part, 2 pulley_part
# - belt-only type: pulley_part (2 per cycle, 10 cycles; none in the bins)
# - hand-off: piston_rod_part is only in bin1, which only arm2 reaches; agv1 wants it
# - drop: gear_part held over bin2 falls back into it
# - sensor blackout after 2 products for 70 s
# - too few: 2 good gear_part for 4 wanted
# - faulty: gear_part_4, gear_part_5, gear_part_3, piston_rod_part_4, piston_rod_part_7
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 10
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
    destinations: [agv1, any]
    products:
      part_0:
        type: order_part4
        pose:
          xyz: [0.16, 0.1, 0]
          rpy: [0, 0, -0.6421]
      part_1:
        type: order_part5
        pose:
          xyz: [0.11, 0.27, 0]
          rpy: [0, 0, '3*pi/4']
      part_2:
        type: order_part4
        pose:
          xyz: [-0.16, -0.09, 0]
          rpy: [0, 0, 2.4852]
      part_3:
        type: order_part2
        pose:
          xyz: [-0.03, -0.22, 0]
          rpy: [0, 0, 2.7152]
      part_4:
        type: order_part5
        pose:
          xyz: [0.17, -0.24, 0]
          rpy: [0, 0, -2.6561]
      part_5:
        type: order_part5
        pose:
          xyz: [0.16, -0.08, 0]
          rpy: [0, 0, 2.6961]
      part_6:
        type: order_part5
        pose:
          xyz: [-0.04, 0.03, 0]
          rpy: [0, 0, 'pi/4']
      part_7:
        type: order_part2
        pose:
          xyz: [-0.09, 0.22, 0]
          rpy: ['pi', 0, 0]
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 5
    shipment_count: 2
    destinations: [agv1, any]
    products:
      part_0:
        type: order_part5
        pose:
          xyz: [0.17, -0.24, 0]
          rpy: [0, 0, -2.6561]
      part_1:
        type: order_part5
        pose:
          xyz: [0.11, 0.27, 0]
          rpy: [0, 0, '3*pi/4']
      part_2:
        type: order_part4
        pose:
          xyz: [0.16, 0.1, 0]
          rpy: [0, 0, -0.6421]
      part_3:
        type: order_part2
        pose:
          xyz: [-0.09, 0.22, 0]
          rpy: ['pi', 0, 0]
      part_4:
        type: order_part4
        pose:
          xyz: [-0.17, -0.24, 0]
          rpy: [0, 0, -2.8436]
      part_5:
        type: order_part5
        pose:
          xyz: [0.02, -0.24, 0]
          rpy: [0, 0, -1.6498]
      part_6:
        type: order_part2
        pose:
          xyz: [-0.01, -0.04, 0]
          rpy: ['pi', 0, 'pi']
  order_1:
    announcement_condition: time
    announcement_condition_value: 65.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [0.2, -0.3, 0]
          rpy: [0, 0, 0]
      part_1:
        type: order_part3
        pose:
          xyz: [0.02, -0.25, 0]
          rpy: [0, 0, 0]
      part_2:
        type: order_part2
        pose:
          xyz: [0.11, -0.04, 0]
          rpy: [0, 0, '-pi/4']
      part_3:
        type: order_part5
        pose:
          xyz: [0.13, 0.23, 0]
          rpy: [0, 0, '3*pi/4']
      part_4:
        type: order_part2
        pose:
          xyz: [-0.09, 0.15, 0]
          rpy: ['pi', 0, 0]
      part_5:
        type: order_part1
        pose:
          xyz: [-0.2, 0.3, 0]
          rpy: [0, 0, 2.8546]
      part_6:
        type: order_part5
        pose:
          xyz: [-0.17, -0.09, 0]
          rpy: [0, 0, '-3*pi/4']
      part_7:
        type: order_part5
        pose:
          xyz: [-0.17, -0.27, 0]
          rpy: [0, 0, 1.4979]

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.105, 0.175, 0]
        xyz_end: [0.495, 0.345, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 3
  bin2:
    models:
      gear_part:
        xyz_start: [0.095, 0.44, 0]
        xyz_end: [0.515, 0.44, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 5
        num_models_y: 1
  bin3:
    models:
      gasket_part:
        xyz_start: [0.165, 0.245, 0]
        xyz_end: [0.295, 0.465, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      disk_part:
        xyz_start: [0.085, 0.08, 0]
        xyz_end: [0.52, 0.515, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 4
  bin6:
    models:
      disk_part:
        xyz_start: [0.095, 0.085, 0]
        xyz_end: [0.485, 0.445, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: disk_part
        pose:
          xyz: [-0.41, 1.075, 0.72]
          rpy: [0, 0, 'pi/2']
      extra_part_1:
        type: gasket_part
        pose:
          xyz: [-0.085, 0.99, 0.72]
          rpy: [0, 0, -1.3554]
      extra_part_2:
        type: disk_part
        pose:
          xyz: [-0.15, 1.18, 0.72]
          rpy: [0, 0, -2.9897]

belt_models:
  pulley_part:
    12.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '-pi/2']
    30.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -2.2535]

drops:
  drop_regions:
    over_bin2:
      min:
        xyz: [-0.6, -1.45, 0.8]
      max:
        xyz: [0, -0.85, 1.1]
      destination:
        xyz: [-0.38, -1.22, 0.76]
        rpy: [0, 0, -0.1890]
      product_type_to_drop: order_part1

sensor_blackout:
  product_count: 2
  duration: 70

faulty_products:
  - gear_part_4
  - gear_part_5
  - gear_part_3
  - piston_rod_part_4
  - piston_rod_part_7

