# raekit challenge: too few good parts. Three piston rods wanted, only two exist (one of them
# faulty): deliver what is possible and say what was lost.
time_limit: 400
options:
  belt_population_cycles: 0
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: piston_rod_part
        pose: {xyz: [0.1, -0.15, 0], rpy: [0, 0, 0]}
      part_1:
        type: piston_rod_part
        pose: {xyz: [-0.1, -0.15, 0], rpy: [0, 0, 0]}
      part_2:
        type: gear_part
        pose: {xyz: [0.0, 0.02, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      piston_rod_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.2, 0.0]
        num_models_x: 2
        num_models_y: 1
      gear_part:
        xyz_start: [0.3, 0.45, 0.0]
        xyz_end: [0.3, 0.45, 0.0]
        num_models_x: 1
        num_models_y: 1
faulty_products:
  - piston_rod_part_136  # ARIAC's name (random_seed 1) of the second piston rod (raekit parts)
random_seed: 1
