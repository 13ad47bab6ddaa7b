# raekit generate: profile ariac2019-finals seed 21; challenges: drops, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv2, agv1; 4 products per shipment: 3 gear_part, 1 piston_rod_part
# - drop: piston_rod_part held over agv2's tray falls onto it
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 5
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv1]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.07, -0.03, 0]
          rpy: [0, 0, -2.2839]
      part_1:
        type: gear_part
        pose:
          xyz: [0.16, 0.08, 0]
          rpy: [0, 0, 0]
      part_2:
        type: gear_part
        pose:
          xyz: [-0.04, 0.3, 0]
          rpy: [0, 0, 2.4405]
      part_3:
        type: gear_part
        pose:
          xyz: [0.11, -0.22, 0]
          rpy: [0, 0, 'pi']

models_over_bins:
  bin3:
    models:
      piston_rod_part:
        xyz_start: [0.165, 0.23, 0]
        xyz_end: [0.37, 0.415, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      disk_part:
        xyz_start: [0.305, 0.275, 0]
        xyz_end: [0.48, 0.445, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      gear_part:
        xyz_start: [0.175, 0.275, 0]
        xyz_end: [0.375, 0.535, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 3

models_to_spawn:
  world:
    models:
      extra_part_0:
        type: gasket_part
        pose:
          xyz: [-0.29, 1.17, 0.72]
          rpy: [0, 0, 1.3862]

belt_models:
  gear_part:
    33.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

drops:
  drop_regions:
    above_agv_2:
      frame: agv2::kit_tray_2
      min:
        xyz: [-0.4, -0.3, 0]
      max:
        xyz: [0.4, 0.3, 0.5]
      destination:
        xyz: [0.02, 0.24, 0.15]
        rpy: [0, 0, -0.3948]
      product_type_to_drop: piston_rod_part

random_seed: 247
