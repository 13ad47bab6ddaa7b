# raekit generate: profile stress seed 10; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv2; 8 products per shipment: 1 disk_part, 3 gasket_part, 2 gear_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced after 1 wanted product: 2 shipments to agv1, agv1; 8 products per shipment: 1 disk_part, 2 gasket_part, 1 gear_part, 2 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 2 unwanted products: 2 shipments to agv1, agv1; 8 products per shipment: 3 disk_part, 1 gasket_part, 2 gear_part, 2 piston_rod_part
# - belt-only type: gasket_part (2 per cycle, 6 cycles; none in the bins)
# - hand-off: piston_rod_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: gear_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: gasket_part held over agv2's tray falls onto it
# - drop: piston_rod_part held over agv1's tray falls onto it
# - sensor blackout after 2 products for 30 s
# - too few: 3 good pulley_part for 4 wanted
# - faulty: pulley_part_9
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 6
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [-0.19, 0.15, 0]
          rpy: [0, 0, 'pi']
      part_1:
        type: gasket_part
        pose:
          xyz: [-0.12, 0.28, 0]
          rpy: [0, 0, 'pi']
      part_2:
        type: disk_part
        pose:
          xyz: [0.17, 0.26, 0]
          rpy: [0, 0, -1.7117]
      part_3:
        type: gasket_part
        pose:
          xyz: [-0.12, 0, 0]
          rpy: [0, 0, -0.7599]
      part_4:
        type: pulley_part
        pose:
          xyz: [0.04, 0.11, 0]
          rpy: [0, 0, -0.2704]
      part_5:
        type: gear_part
        pose:
          xyz: [0.18, -0.29, 0]
          rpy: [0, 0, 'pi/4']
      part_6:
        type: gasket_part
        pose:
          xyz: [-0.15, -0.23, 0]
          rpy: [0, 0, 1.8754]
      part_7:
        type: pulley_part
        pose:
          xyz: [0.05, -0.16, 0]
          rpy: ['pi', 0, -0.4877]
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [agv1, agv1]
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [0.17, 0.26, 0]
          rpy: [0, 0, -1.7117]
      part_1:
        type: pulley_part
        pose:
          xyz: [0.05, -0.16, 0]
          rpy: ['pi', 0, -0.4877]
      part_2:
        type: gasket_part
        pose:
          xyz: [-0.12, 0.28, 0]
          rpy: [0, 0, 'pi']
      part_3:
        type: pulley_part
        pose:
          xyz: [0.04, 0.11, 0]
          rpy: ['pi', 0, -0.2704]
      part_4:
        type: gear_part
        pose:
          xyz: [-0.14, 0.16, 0]
          rpy: [0, 0, 'pi']
      part_5:
        type: gasket_part
        pose:
          xyz: [-0.12, -0.06, 0]
          rpy: [0, 0, '-3*pi/4']
      part_6:
        type: piston_rod_part
        pose:
          xyz: [-0.15, -0.25, 0]
          rpy: [0, 0, '-pi/4']
      part_7:
        type: piston_rod_part
        pose:
          xyz: [0.21, -0.01, 0]
          rpy: [0, 0, 0]
  order_1:
    announcement_condition: unwanted_products
    announcement_condition_value: 2
    shipment_count: 2
    destinations: [agv1, agv1]
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [0.08, -0.26, 0]
          rpy: [0, 0, 0]
      part_1:
        type: gear_part
        pose:
          xyz: [-0.01, -0.05, 0]
          rpy: [0, 0, 'pi/2']
      part_2:
        type: piston_rod_part
        pose:
          xyz: [0.06, 0.01, 0]
          rpy: [0, 0, -2.3330]
      part_3:
        type: gear_part
        pose:
          xyz: [-0.12, 0.28, 0]
          rpy: [0, 0, -2.9058]
      part_4:
        type: disk_part
        pose:
          xyz: [-0.12, 0.14, 0]
          rpy: [0, 0, -0.4009]
      part_5:
        type: piston_rod_part
        pose:
          xyz: [-0.11, -0.2, 0]
          rpy: [0, 0, -1.0554]
      part_6:
        type: gasket_part
        pose:
          xyz: [0.11, 0.21, 0]
          rpy: [0, 0, 2.9199]
      part_7:
        type: disk_part
        pose:
          xyz: [-0.14, -0.07, 0]
          rpy: [0, 0, -2.9358]

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.11, 0.1, 0]
        xyz_end: [0.5, 0.5, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 3
  bin5:
    models:
      disk_part:
        xyz_start: [0.08, 0.095, 0]
        xyz_end: [0.515, 0.27, 0]
        rpy: [0, 0, 0]
        num_models_x: 4
        num_models_y: 2
  bin2:
    models:
      disk_part:
        xyz_start: [0.11, 0.425, 0]
        xyz_end: [0.11, 0.425, 0]
        rpy: [0, 0, 0]
        num_models_x: 1
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.15, 0.15, 0]
        xyz_end: [0.425, 0.39, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      disk_part:
        xyz_start: [0.085, 0.145, 0]
        xyz_end: [0.425, 0.505, 0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 3
  bin6:
    models:
      gear_part:
        xyz_start: [0.2, 0.205, 0]
        xyz_end: [0.48, 0.415, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: disk_part
        pose:
          xyz: [-0.26, -1.31, 0.72]
          rpy: [0, 0, -3.0992]
      extra_part_1:
        type: gear_part
        pose:
          xyz: [-0.535, 1.831, 0.72]
          rpy: [0, 0, 2.1557]
      extra_part_2:
        type: gear_part
        pose:
          xyz: [-0.525, 2.036, 0.72]
          rpy: [0, 0, -1.5863]

belt_models:
  disk_part:
    3.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '-pi/4']
  gasket_part:
    9.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 2.9286]
    39.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]

drops:
  drop_regions:
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [0, -0.02, 0.15]
        rpy: [0, 0, -0.0458]
      product_type_to_drop: gasket_part
    above_agv_1:
      frame: agv1::kit_tray_1
      min:
        xyz: [-0.3, -0.3, 0]
      max:
        xyz: [0.3, 0.3, 0.5]
      destination:
        xyz: [-0.14, 0.13, 0.15]
        rpy: [0, 0, -0.1681]
      product_type_to_drop: piston_rod_part

sensor_blackout:
  product_count: 2
  duration: 30

faulty_products:
  - pulley_part_9

random_seed: 551
