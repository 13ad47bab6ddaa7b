# raekit generate: profile ariac2019-finals seed 33; challenges: faulty, belt-only-type, handoff
# - order_0, announced at 0 s: 2 shipments to agv1, any; 6 products per shipment: 2 gear_part, 4 piston_rod_part
# - belt-only type: piston_rod_part (2 per cycle, 7 cycles; none in the bins)
# - hand-off: gear_part is only in bin1, which only arm2 reaches; agv1 wants it
# - faulty: gear_part_4, gear_part_3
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
    destinations: [agv1, any]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [-0.15, -0.26, 0]
          rpy: [0, 0, 1.0307]
      part_1:
        type: piston_rod_part
        pose:
          xyz: [0.02, -0.08, 0]
          rpy: [0, 0, -1.2823]
      part_2:
        type: gear_part
        pose:
          xyz: [0.12, 0.03, 0]
          rpy: [0, 0, 0]
      part_3:
        type: piston_rod_part
        pose:
          xyz: [0.13, -0.25, 0]
          rpy: [0, 0, 'pi']
      part_4:
        type: piston_rod_part
        pose:
          xyz: [-0.12, -0.06, 0]
          rpy: [0, 0, 2.4901]
      part_5:
        type: piston_rod_part
        pose:
          xyz: [0.01, 0.15, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.395, 0.115, 0]
        xyz_end: [0.51, 0.335, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 3
  bin3:
    models:
      pulley_part:
        xyz_start: [0.135, 0.155, 0]
        xyz_end: [0.385, 0.445, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 2
        num_models_y: 2
  bin4:
    models:
      disk_part:
        xyz_start: [0.09, 0.175, 0]
        xyz_end: [0.5, 0.475, 0]
        rpy: [0, 0, 'pi/4']
        num_models_x: 3
        num_models_y: 3
  bin5:
    models:
      disk_part:
        xyz_start: [0.255, 0.085, 0]
        xyz_end: [0.415, 0.245, 0]
        rpy: [0, 0, '-pi/4']
        num_models_x: 2
        num_models_y: 2

belt_models:
  piston_rod_part:
    21.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, -1.4032]
    36.0:
      pose:
        xyz: [0.0, 0.0, 0.1]
        rpy: [0, 0, 0]

faulty_products:
  - gear_part_4
  - gear_part_3

