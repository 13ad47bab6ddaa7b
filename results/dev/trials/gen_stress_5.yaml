# raekit generate: profile stress seed 5; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv1; 8 products per shipment: 2 disk_part, 2 gear_part, 2 piston_rod_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced after 2 unwanted products: 2 shipments to agv2, agv2; 8 products per shipment: 3 gasket_part, 2 gear_part, 2 piston_rod_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 1 wanted product: 2 shipments to any, agv1; 8 products per shipment: 2 disk_part, 2 gasket_part, 2 piston_rod_part, 2 pulley_part
# - belt-only type: pulley_part (2 per cycle, 6 cycles; none in the bins)
# - hand-off: piston_rod_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: gear_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: gear_part held over agv1's tray falls onto it
# - drop: piston_rod_part held over agv2's tray falls onto it
# - sensor blackout after 2 products for 75 s
# - too few: 8 good gasket_part for 10 wanted
# - faulty: gasket_part_128, gasket_part_70, gear_part_20
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 6
  model_type_aliases:
    order_part1: pulley_part
    order_part2: disk_part
    order_part3: gasket_part
    order_part4: gear_part
    order_part5: piston_rod_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv1]
    products:
      part_0:
        type: order_part1
        pose:
          xyz: [-0.12, 0, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: order_part5
        pose:
          xyz: [0.2, -0.01, 0]
          rpy: [0, 0, 'pi']
      part_2:
        type: order_part5
        pose:
          xyz: [0.12, 0.12, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: order_part1
        pose:
          xyz: [0.06, -0.17, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part2
        pose:
          xyz: [0.01, 0.25, 0]
          rpy: [0, 0, 0]
      part_5:
        type: order_part2
        pose:
          xyz: [-0.14, 0.24, 0]
          rpy: [0, 0, '3*pi/4']
      part_6:
        type: order_part4
        pose:
          xyz: [0.16, 0.28, 0]
          rpy: [0, 0, 2.7348]
      part_7:
        type: order_part4
        pose:
          xyz: [-0.19, -0.3, 0]
          rpy: [0, 0, 2.7515]
  order_0_update_0:
    announcement_condition: unwanted_products
    announcement_condition_value: 2
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: order_part4
        pose:
          xyz: [0.16, 0.28, 0]
          rpy: [0, 0, 2.7348]
      part_1:
        type: order_part5
        pose:
          xyz: [-0.12, 0.17, 0]
          rpy: [0, 0, '-pi/2']
      part_2:
        type: order_part3
        pose:
          xyz: [0.09, 0.02, 0]
          rpy: [0, 0, 0.1459]
      part_3:
        type: order_part5
        pose:
          xyz: [-0.2, -0.24, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part4
        pose:
          xyz: [-0.15, 0.27, 0]
          rpy: [0, 0, '-pi/4']
      part_5:
        type: order_part3
        pose:
          xyz: [0.08, 0.2, 0]
          rpy: [0, 0, -0.7921]
      part_6:
        type: order_part1
        pose:
          xyz: [0.1, -0.21, 0]
          rpy: ['pi', 0, -2.3635]
      part_7:
        type: order_part3
        pose:
          xyz: [-0.11, -0.03, 0]
          rpy: [0, 0, 'pi/2']
  order_1:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [any, agv1]
    products:
      part_0:
        type: order_part5
        pose:
          xyz: [0.15, 0.21, 0]
          rpy: [0, 0, 1.1313]
      part_1:
        type: order_part3
        pose:
          xyz: [-0.11, 0.29, 0]
          rpy: [0, 0, 0]
      part_2:
        type: order_part3
        pose:
          xyz: [-0.09, -0.23, 0]
          rpy: [0, 0, '3*pi/4']
      part_3:
        type: order_part5
        pose:
          xyz: [-0.15, 0.19, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: order_part1
        pose:
          xyz: [0.12, -0.13, 0]
          rpy: [0, 0, -1.4225]
      part_5:
        type: order_part2
        pose:
          xyz: [0.17, 0.06, 0]
          rpy: [0, 0, 2.1545]
      part_6:
        type: order_part2
        pose:
          xyz: [0.03, 0.14, 0]
          rpy: [0, 0, -2.2875]
      part_7:
        type: order_part1
        pose:
          xyz: [-0.12, 0.01, 0]
          rpy: ['pi', 0, 2.2726]

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.07, 0.13, 0]
        xyz_end: [0.505, 0.49, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 3
  bin2:
    models:
      disk_part:
        xyz_start: [0.085, 0.33, 0]
        xyz_end: [0.52, 0.49, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.13, 0.09, 0]
        xyz_end: [0.405, 0.22, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      disk_part:
        xyz_start: [0.33, 0.255, 0]
        xyz_end: [0.33, 0.255, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 1
        num_models_y: 1
  bin5:
    models:
      gasket_part:
        xyz_start: [0.21, 0.07, 0]
        xyz_end: [0.46, 0.31, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin6:
    models:
      gear_part:
        xyz_start: [0.305, 0.275, 0]
        xyz_end: [0.48, 0.525, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: disk_part
        pose:
          xyz: [-0.435, 0.603, 0.72]
          rpy: [0, 0, -1.8869]

belt_models:
  disk_part:
    3.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/4']
  pulley_part:
    9.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.3120]
    36.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -3.0597]

drops:
  drop_regions:
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [-0.12, -0.03, 0.15]
        rpy: [0, 0, -0.1184]
      product_type_to_drop: order_part4
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.4, -0.3, 0]
      max:
        xyz: [0.4, 0.3, 0.5]
      destination:
        xyz: [-0.05, -0.05, 0.15]
        rpy: [0, 0, -0.4881]
      product_type_to_drop: order_part5

sensor_blackout:
  product_count: 2
  duration: 75

faulty_products:
  - gasket_part_128
  - gasket_part_70
  - gear_part_20

random_seed: 827
