# raekit generate: profile stress seed 8; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv2; 8 products per shipment: 3 gasket_part, 2 gear_part, 1 piston_rod_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced after 3 wanted products: 2 shipments to agv1, agv2; 7 products per shipment: 1 disk_part, 2 gasket_part, 1 gear_part, 2 piston_rod_part, 1 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 4 wanted products: 2 shipments to agv1, any; 8 products per shipment: 3 gasket_part, 3 gear_part, 2 pulley_part
# - belt-only type: gasket_part (2 per cycle, 7 cycles; none in the bins)
# - hand-off: disk_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: piston_rod_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: piston_rod_part held over agv2's tray falls onto it
# - sensor blackout after 2 products for 25 s
# - too few: 7 good gear_part for 8 wanted
# - faulty: gear_part_7, gear_part_9
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 7
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv2]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.14, -0.04, 0]
          rpy: [0, 0, 1.3555]
      part_1:
        type: gasket_part
        pose:
          xyz: [-0.18, 0.14, 0]
          rpy: [0, 0, 'pi/2']
      part_2:
        type: pulley_part
        pose:
          xyz: [-0.03, -0.07, 0]
          rpy: [0, 0, 0]
      part_3:
        type: gasket_part
        pose:
          xyz: [0.18, -0.22, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: gasket_part
        pose:
          xyz: [-0.13, -0.23, 0]
          rpy: [0, 0, '-pi/4']
      part_5:
        type: piston_rod_part
        pose:
          xyz: [-0.07, 0.26, 0]
          rpy: [0, 0, 0.9185]
      part_6:
        type: gear_part
        pose:
          xyz: [0.06, -0.27, 0]
          rpy: [0, 0, 2.0327]
      part_7:
        type: pulley_part
        pose:
          xyz: [0.12, 0.15, 0]
          rpy: [0, 0, -1.7169]
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 3
    shipment_count: 2
    destinations: [agv1, agv2]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.07, 0.26, 0]
          rpy: [0, 0, 0.9185]
      part_1:
        type: gear_part
        pose:
          xyz: [0.14, -0.04, 0]
          rpy: [0, 0, 1.3555]
      part_2:
        type: gasket_part
        pose:
          xyz: [-0.18, 0.14, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: gasket_part
        pose:
          xyz: [0.18, -0.22, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: disk_part
        pose:
          xyz: [-0.16, -0.27, 0]
          rpy: [0, 0, -3.0596]
      part_5:
        type: piston_rod_part
        pose:
          xyz: [0.07, 0.17, 0]
          rpy: [0, 0, '3*pi/4']
      part_6:
        type: pulley_part
        pose:
          xyz: [-0.05, -0.06, 0]
          rpy: ['pi', 0, -2.9664]
  order_1:
    announcement_condition: wanted_products
    announcement_condition_value: 4
    shipment_count: 2
    destinations: [agv1, any]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.1, 0.24, 0]
          rpy: [0, 0, -1.4063]
      part_1:
        type: gear_part
        pose:
          xyz: [-0.08, 0.24, 0]
          rpy: [0, 0, 0]
      part_2:
        type: gasket_part
        pose:
          xyz: [0.17, 0.06, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: gasket_part
        pose:
          xyz: [-0.14, -0.24, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: gear_part
        pose:
          xyz: [-0.18, -0.08, 0]
          rpy: [0, 0, -2.2947]
      part_5:
        type: gasket_part
        pose:
          xyz: [-0.19, 0.24, 0]
          rpy: [0, 0, '-pi/2']
      part_6:
        type: pulley_part
        pose:
          xyz: [0.12, -0.17, 0]
          rpy: [0, 0, -1.8825]
      part_7:
        type: pulley_part
        pose:
          xyz: [-0.04, 0.05, 0]
          rpy: ['pi', 0, 0]

models_over_bins:
  bin3:
    models:
      pulley_part:
        xyz_start: [0.175, 0.145, 0]
        xyz_end: [0.435, 0.45, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      pulley_part:
        xyz_start: [0.15, 0.175, 0]
        xyz_end: [0.445, 0.175, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1
  bin1:
    models:
      disk_part:
        xyz_start: [0.15, 0.09, 0]
        xyz_end: [0.325, 0.315, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.275, 0.355, 0]
        xyz_end: [0.495, 0.545, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 3
      pulley_part:
        xyz_start: [0.2, 0.17, 0]
        xyz_end: [0.45, 0.17, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 1
  bin2:
    models:
      pulley_part:
        xyz_start: [0.135, 0.455, 0]
        xyz_end: [0.425, 0.455, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.205, 0.195, 0]
        xyz_end: [0.45, 0.395, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: disk_part
        pose:
          xyz: [-0.085, -1.906, 0.72]
          rpy: [0, 0, -2.1709]
      extra_part_1:
        type: disk_part
        pose:
          xyz: [-0.465, -1.696, 0.72]
          rpy: [0, 0, -0.4561]
      extra_part_2:
        type: piston_rod_part
        pose:
          xyz: [-0.195, 2.141, 0.72]
          rpy: [0, 0, 1.4521]

belt_models:
  pulley_part:
    12.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '3*pi/4']
  gasket_part:
    18.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -0.5815]
    30.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '-pi/2']

drops:
  drop_regions:
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.4, -0.4, 0]
      max:
        xyz: [0.4, 0.4, 0.5]
      destination:
        xyz: [0.12, -0.07, 0.15]
        rpy: [0, 0, 0.1511]
      product_type_to_drop: piston_rod_part

sensor_blackout:
  product_count: 2
  duration: 25

faulty_products:
  - gear_part_7
  - gear_part_9

