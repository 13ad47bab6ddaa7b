# raekit challenge: belt-only parts. The gear exists only on the conveyor (a new one every 20 s):
# the arm must wait for it and pick it from the moving belt.
time_limit: 400
options:
  belt_population_cycles: 6
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: gear_part
        pose: {xyz: [0.0, 0.0, 0], rpy: [0, 0, 0]}
      part_1:
        type: piston_rod_part
        pose: {xyz: [0.12, -0.2, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.3, 0.3, 0.0]
        xyz_end: [0.3, 0.3, 0.0]
        num_models_x: 1
        num_models_y: 1
belt_models:
  gear_part:
    20.0:
      pose: {xyz: [0.0, 0.0, 0.0], rpy: [0, 0, 0]}
random_seed: 1
