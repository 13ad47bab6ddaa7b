# raekit generate: profile ariac2019-finals seed 29; challenges: faulty, handoff
# - order_0, announced at 0 s: 2 shipments to agv2, agv2; 1 product per shipment: 1 piston_rod_part
# - hand-off: piston_rod_part is only in bin6, which only arm1 reaches; agv2 wants it
# - faulty: piston_rod_part_87, piston_rod_part_54
# - time limit: 500 s

time_limit: 500

options:
  insert_models_over_bins: true
  spawn_extra_models: true
  belt_population_cycles: 9
  gazebo_state_logging: true

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv2, agv2]
    products:
      part_0:
        type: piston_rod_part
        pose:
          xyz: [-0.05, -0.06, 0]
          rpy: [0, 0, '-pi/2']

models_over_bins:
  bin6:
    models:
      piston_rod_part:
        xyz_start: [0.095, 0.21, 0]
        xyz_end: [0.475, 0.42, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 3
        num_models_y: 2
  bin5:
    models:
      disk_part:
        xyz_start: [0.08, 0.155, 0]
        xyz_end: [0.515, 0.155, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 4
        num_models_y: 1
  bin2:
    models:
      gasket_part:
        xyz_start: [0.065, 0.36, 0]
        xyz_end: [0.525, 0.36, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 5
        num_models_y: 1

belt_models:
  pulley_part:
    3.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, '-pi/4']
  gasket_part:
    21.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 'pi/2']

faulty_products:
  - piston_rod_part_87
  - piston_rod_part_54

random_seed: 748
