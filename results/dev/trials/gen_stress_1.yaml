# raekit generate: profile stress seed 1; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv1; 8 products per shipment: 6 disk_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced at 50 s: 2 shipments to agv2, agv2; 8 products per shipment: 3 disk_part, 3 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 4 unwanted products: 2 shipments to any, agv1; 8 products per shipment: 3 disk_part, 3 gasket_part, 2 gear_part
# - belt-only type: gasket_part (1 per cycle, 8 cycles; none in the bins)
# - hand-off: gear_part is only in bin1, which only arm2 reaches; agv1 wants it
# - drop: disk_part held over agv2's tray falls onto it
# - sensor blackout after 1 products for 25 s
# - too few: 5 good piston_rod_part for 6 wanted
# - faulty: piston_rod_part_4
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 8
  model_type_aliases:
    order_part1: piston_rod_part
    order_part2: gasket_part
    order_part3: pulley_part
    order_part4: gear_part
    order_part5: disk_part
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv1]
    products:
      part_0:
        type: order_part3
        pose:
          xyz: [-0.12, -0.13, 0]
          rpy: ['pi', 0, 1.0838]
      part_1:
        type: order_part5
        pose:
          xyz: [-0.17, 0.26, 0]
          rpy: [0, 0, -0.8183]
      part_2:
        type: order_part5
        pose:
          xyz: [0.09, -0.27, 0]
          rpy: [0, 0, -2.6904]
      part_3:
        type: order_part5
        pose:
          xyz: [0.17, -0.14, 0]
          rpy: [0, 0, -2.8265]
      part_4:
        type: order_part5
        pose:
          xyz: [-0.17, 0.07, 0]
          rpy: [0, 0, -1.8763]
      part_5:
        type: order_part5
        pose:
          xyz: [0.17, 0.02, 0]
          rpy: [0, 0, 2.2650]
      part_6:
        type: order_part5
        pose:
          xyz: [0.02, 0.01, 0]
          rpy: [0, 0, 0]
      part_7:
        type: order_part3
        pose:
          xyz: [0.05, 0.22, 0]
          rpy: ['pi', 0, -1.3332]
  order_0_update_0:
    announcement_condition: time
    announcement_condition_value: 50.0
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: order_part5
        pose:
          xyz: [-0.17, 0.26, 0]
          rpy: [0, 0, -0.8183]
      part_1:
        type: order_part3
        pose:
          xyz: [-0.12, -0.13, 0]
          rpy: ['pi', 0, 1.0838]
      part_2:
        type: order_part5
        pose:
          xyz: [0.09, -0.27, 0]
          rpy: [0, 0, -2.6904]
      part_3:
        type: order_part5
        pose:
          xyz: [0.17, -0.14, 0]
          rpy: [0, 0, -2.8265]
      part_4:
        type: order_part1
        pose:
          xyz: [0.15, 0.26, 0]
          rpy: [0, 0, 0.7285]
      part_5:
        type: order_part1
        pose:
          xyz: [0.12, -0.02, 0]
          rpy: [0, 0, 'pi/2']
      part_6:
        type: order_part1
        pose:
          xyz: [-0.2, 0.09, 0]
          rpy: [0, 0, -0.0704]
      part_7:
        type: order_part3
        pose:
          xyz: [0.01, 0.14, 0]
          rpy: [0, 0, 1.6045]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 4
    shipment_count: 2
    destinations: [any, agv1]
    products:
      part_0:
        type: order_part2
        pose:
          xyz: [0.08, -0.13, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: order_part5
        pose:
          xyz: [0.02, 0.01, 0]
          rpy: [0, 0, 1.0931]
      part_2:
        type: order_part4
        pose:
          xyz: [-0.13, -0.3, 0]
          rpy: [0, 0, '-3*pi/4']
      part_3:
        type: order_part5
        pose:
          xyz: [0.15, 0.16, 0]
          rpy: [0, 0, 0]
      part_4:
        type: order_part4
        pose:
          xyz: [-0.2, 0.3, 0]
          rpy: [0, 0, '-pi/2']
      part_5:
        type: order_part2
        pose:
          xyz: [-0.03, 0.19, 0]
          rpy: [0, 0, 0]
      part_6:
        type: order_part2
        pose:
          xyz: [-0.14, -0.14, 0]
          rpy: [0, 0, -0.8475]
      part_7:
        type: order_part5
        pose:
          xyz: [0.09, -0.27, 0]
          rpy: [0, 0, 'pi']

models_over_bins:
  bin4:
    models:
      pulley_part:
        xyz_start: [0.145, 0.15, 0]
        xyz_end: [0.445, 0.415, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.1, 0.475, 0]
        xyz_end: [0.5, 0.555, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 2
      disk_part:
        xyz_start: [0.34, 0.11, 0]
        xyz_end: [0.52, 0.11, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
  bin3:
    models:
      disk_part:
        xyz_start: [0.085, 0.08, 0]
        xyz_end: [0.52, 0.515, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 4
  bin5:
    models:
      disk_part:
        xyz_start: [0.355, 0.1, 0]
        xyz_end: [0.52, 0.29, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      disk_part:
        xyz_start: [0.115, 0.18, 0]
        xyz_end: [0.515, 0.39, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 2
  bin1:
    models:
      gear_part:
        xyz_start: [0.34, 0.2, 0]
        xyz_end: [0.49, 0.5, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gear_part
        pose:
          xyz: [-0.165, -2.151, 0.72]
          rpy: [0, 0, -2.3998]
      extra_part_1:
        type: gear_part
        pose:
          xyz: [-0.52, -2.161, 0.72]
          rpy: [0, 0, 0]
      extra_part_2:
        type: gear_part
        pose:
          xyz: [-0.345, -2.096, 0.72]
          rpy: [0, 0, -2.4022]

belt_models:
  gasket_part:
    12.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0.3480]
  disk_part:
    27.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.0285]
  pulley_part:
    36.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 2.7061]

drops:
  drop_regions:
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [-0.01, 0.21, 0.15]
        rpy: [0, 0, 0.2582]
      product_type_to_drop: order_part5

sensor_blackout:
  product_count: 1
  duration: 25

faulty_products:
  - piston_rod_part_4

