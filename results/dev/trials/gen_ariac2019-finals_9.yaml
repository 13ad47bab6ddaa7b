# raekit generate: profile ariac2019-finals seed 9; challenges: faulty, flipped, belt-only-type, handoff
# - order_0, announced at 0 s: 2 shipments to agv2, agv2; 3 products per shipment: 1 disk_part, 1 gasket_part, 1 pulley_part
# - belt-only type: gasket_part (1 per cycle, 6 cycles; none in the bins)
# - hand-off: disk_part is only in bin6, which only arm1 reaches; agv2 wants it
# - faulty: pulley_part_3, pulley_part_2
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
        type: gasket_part
        pose:
          xyz: [-0.03, -0.2, 0]
          rpy: [0, 0, -1.4687]
      part_1:
        type: pulley_part
        pose:
          xyz: [-0.06, 0.13, 0]
          rpy: ['pi', 0, 2.9028]
      part_2:
        type: disk_part
        pose:
          xyz: [0.17, -0.13, 0]
          rpy: [0, 0, '-pi/2']

models_over_bins:
  bin1:
    models:
      pulley_part:
        xyz_start: [0.13, 0.17, 0]
        xyz_end: [0.44, 0.425, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin2:
    models:
      pulley_part:
        xyz_start: [0.15, 0.415, 0]
        xyz_end: [0.425, 0.415, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      pulley_part:
        xyz_start: [0.14, 0.16, 0]
        xyz_end: [0.41, 0.465, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.17, 0.085, 0]
        xyz_end: [0.355, 0.17, 0]
        rpy: [0, 0, 'pi/2']
        num_models_x: 2
        num_models_y: 2
  bin6:
    models:
      disk_part:
        xyz_start: [0.155, 0.12, 0]
        xyz_end: [0.345, 0.28, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2

belt_models:
  gear_part:
    6.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -2.6714]
  gasket_part:
    30.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -2.3938]

faulty_products:
  - pulley_part_3
  - pulley_part_2

