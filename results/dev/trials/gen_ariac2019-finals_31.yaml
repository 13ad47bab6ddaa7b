# raekit generate: profile ariac2019-finals seed 31; challenges: blackout, handoff, opposite-agvs
# - order_0, announced at 0 s: 2 shipments to agv1, agv2; 5 products per shipment: 2 disk_part, 2 piston_rod_part, 1 pulley_part
# - hand-off: piston_rod_part is only in bin1, which only arm2 reaches; agv1 wants it
# - hand-off: disk_part is only in bin6, which only arm1 reaches; agv2 wants it
# - sensor blackout after 1 products for 80 s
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
        type: piston_rod_part
        pose:
          xyz: [0, 0.29, 0]
          rpy: [0, 0, 'pi/2']
      part_1:
        type: piston_rod_part
        pose:
          xyz: [-0.08, -0.07, 0]
          rpy: [0, 0, 1.4190]
      part_2:
        type: disk_part
        pose:
          xyz: [0, -0.22, 0]
          rpy: [0, 0, 'pi/2']
      part_3:
        type: disk_part
        pose:
          xyz: [0.14, -0.02, 0]
          rpy: [0, 0, -1.9975]
      part_4:
        type: pulley_part
        pose:
          xyz: [-0.08, 0.11, 0]
          rpy: [0, 0, -1.8225]

models_over_bins:
  bin1:
    models:
      piston_rod_part:
        xyz_start: [0.32, 0.105, 0]
        xyz_end: [0.47, 0.495, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin2:
    models:
      pulley_part:
        xyz_start: [0.21, 0.415, 0]
        xyz_end: [0.465, 0.415, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.39, 0.2, 0]
        xyz_end: [0.39, 0.2, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 1
        num_models_y: 1
  bin6:
    models:
      disk_part:
        xyz_start: [0.19, 0.32, 0]
        xyz_end: [0.37, 0.515, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2

belt_models:
  pulley_part:
    39.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

sensor_blackout:
  product_count: 1
  duration: 80

random_seed: 199
