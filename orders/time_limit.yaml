# raekit challenge: the time limit. Four products but only 90 s: stop filling in time and deliver
# what is on the tray (the rest is lost, out of time).
time_limit: 90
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
        type: gear_part
        pose: {xyz: [0.1, -0.25, 0], rpy: [0, 0, 0]}
      part_1:
        type: gear_part
        pose: {xyz: [-0.1, -0.25, 0], rpy: [0, 0, 0]}
      part_2:
        type: gear_part
        pose: {xyz: [0.1, -0.05, 0], rpy: [0, 0, 0]}
      part_3:
        type: gear_part
        pose: {xyz: [-0.1, -0.05, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      gear_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        num_models_x: 2
        num_models_y: 2
random_seed: 1
