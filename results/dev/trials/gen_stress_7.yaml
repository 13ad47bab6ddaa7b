# raekit generate: profile stress seed 7; challenges: faulty, flipped, drops, blackout, update, interruption, too-few, belt-only-type, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv1; 8 products per shipment: 2 disk_part, 2 gasket_part, 2 piston_rod_part, 2 pulley_part
# - order_0_update_0 (replaces order_0), announced after 6 wanted products: 2 shipments to agv2, agv2; 8 products per shipment: 2 disk_part, 2 gasket_part, 1 gear_part, 1 piston_rod_part, 2 pulley_part
# - order_1 (priority 3 in ARIAC 2019), announced after 1 wanted product: 2 shipments to agv2, agv2; 8 products per shipment: 2 disk_part, 6 piston_rod_part
# - belt-only type: gasket_part (1 per cycle, 8 cycles; none in the bins)
# - hand-off: disk_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: gear_part is only in bin6, which only arm1 reaches; agv2 wants it
# - drop: piston_rod_part held over bin2 falls back into it
# - drop: piston_rod_part held over agv2's tray falls onto it
# - sensor blackout after 3 products for 50 s
# - too few: 3 good pulley_part for 4 wanted
# - faulty: disk_part_5, pulley_part_2, pulley_part_5
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 8
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv1]
    products:
      part_0:
        type: gasket_part
        pose:
          xyz: [0.09, -0.02, 0]
          rpy: [0, 0, 'pi/4']
      part_1:
        type: disk_part
        pose:
          xyz: [0.17, 0.15, 0]
          rpy: [0, 0, '-pi/4']
      part_2:
        type: disk_part
        pose:
          xyz: [-0.17, 0.01, 0]
          rpy: [0, 0, 0]
      part_3:
        type: pulley_part
        pose:
          xyz: [-0.03, 0.15, 0]
          rpy: [0, 0, 'pi/2']
      part_4:
        type: pulley_part
        pose:
          xyz: [-0.09, -0.17, 0]
          rpy: [0, 0, 2.5390]
      part_5:
        type: piston_rod_part
        pose:
          xyz: [-0.16, 0.25, 0]
          rpy: [0, 0, 2.4953]
      part_6:
        type: piston_rod_part
        pose:
          xyz: [0.15, 0.29, 0]
          rpy: [0, 0, -1.7474]
      part_7:
        type: gasket_part
        pose:
          xyz: [0.1, -0.22, 0]
          rpy: [0, 0, 1.0294]
  order_0_update_0:
    announcement_condition: wanted_products
    announcement_condition_value: 6
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: pulley_part
        pose:
          xyz: [-0.03, 0.15, 0]
          rpy: ['pi', 0, 'pi/2']
      part_1:
        type: gasket_part
        pose:
          xyz: [0.1, -0.22, 0]
          rpy: [0, 0, 1.0294]
      part_2:
        type: pulley_part
        pose:
          xyz: [-0.09, -0.17, 0]
          rpy: ['pi', 0, 2.5390]
      part_3:
        type: piston_rod_part
        pose:
          xyz: [0.13, 0.3, 0]
          rpy: [0, 0, 1.6444]
      part_4:
        type: gasket_part
        pose:
          xyz: [0.14, -0.02, 0]
          rpy: [0, 0, 2.2454]
      part_5:
        type: gear_part
        pose:
          xyz: [-0.2, 0.22, 0]
          rpy: [0, 0, -2.4287]
      part_6:
        type: disk_part
        pose:
          xyz: [0.17, 0.15, 0]
          rpy: [0, 0, 'pi/2']
      part_7:
        type: disk_part
        pose:
          xyz: [-0.17, 0.01, 0]
          rpy: [0, 0, -2.8569]
  order_1:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [0.07, 0.31, 0]
          rpy: [0, 0, 'pi/2']
      part_1:
        type: piston_rod_part
        pose:
          xyz: [-0.08, 0.08, 0]
          rpy: [0, 0, 2.1391]
      part_2:
        type: piston_rod_part
        pose:
          xyz: [-0.12, -0.17, 0]
          rpy: [0, 0, -2.3510]
      part_3:
        type: piston_rod_part
        pose:
          xyz: [0.05, -0.17, 0]
          rpy: [0, 0, 0.8991]
      part_4:
        type: piston_rod_part
        pose:
          xyz: [0.07, 0.01, 0]
          rpy: [0, 0, '-pi/4']
      part_5:
        type: piston_rod_part
        pose:
          xyz: [0.13, 0.17, 0]
          rpy: [0, 0, -2.2637]
      part_6:
        type: disk_part
        pose:
          xyz: [-0.16, 0.27, 0]
          rpy: [0, 0, 0]
      part_7:
        type: disk_part
        pose:
          xyz: [0.16, -0.08, 0]
          rpy: [0, 0, -2.3357]

models_over_bins:
  bin1:
    models:
      disk_part:
        xyz_start: [0.125, 0.08, 0]
        xyz_end: [0.495, 0.515, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 4
  bin2:
    models:
      piston_rod_part:
        xyz_start: [0.35, 0.395, 0]
        xyz_end: [0.35, 0.395, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 1
        num_models_y: 1
  bin3:
    models:
      pulley_part:
        xyz_start: [0.18, 0.16, 0]
        xyz_end: [0.435, 0.45, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      pulley_part:
        xyz_start: [0.38, 0.39, 0]
        xyz_end: [0.38, 0.39, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 1
        num_models_y: 1
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.1, 0.055, 0]
        xyz_end: [0.49, 0.355, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 3
        num_models_y: 5
  bin6:
    models:
      gear_part:
        xyz_start: [0.245, 0.23, 0]
        xyz_end: [0.37, 0.335, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.2, 1.35, 0.72]
          rpy: [0, 0, 0]
      extra_part_1:
        type: gear_part
        pose:
          xyz: [-0.055, 1.736, 0.72]
          rpy: [0, 0, -2.9577]

belt_models:
  gasket_part:
    30.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '3*pi/4']

drops:
  drop_regions:
    over_bin2:
      min:
        xyz: [-0.6, -1.45, 0.8]
      max:
        xyz: [0, -0.85, 1.1]
      destination:
        xyz: [-0.3, -1.05, 0.76]
        rpy: [0, 0, 0.2421]
      product_type_to_drop: piston_rod_part
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.3, -0.4, 0]
      max:
        xyz: [0.3, 0.4, 0.5]
      destination:
        xyz: [0.11, -0.17, 0.15]
        rpy: [0, 0, -0.2685]
      product_type_to_drop: piston_rod_part

sensor_blackout:
  product_count: 3
  duration: 50

faulty_products:
  - disk_part_5
  - pulley_part_2
  - pulley_part_5

