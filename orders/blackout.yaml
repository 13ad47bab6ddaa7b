# raekit challenge: sensor blackout. Once one product is on a tray the sensors go dark for 25 s:
# act on the kept belief (no deletions), defer the quality checks, check before delivering.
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
        type: gear_part
        pose: {xyz: [0.1, -0.1, 0], rpy: [0, 0, 0]}
      part_1:
        type: piston_rod_part
        pose: {xyz: [-0.1, -0.2, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      gear_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.2, 0.2, 0.0]
        num_models_x: 1
        num_models_y: 1
      piston_rod_part:
        xyz_start: [0.4, 0.4, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        num_models_x: 1
        num_models_y: 1
sensor_blackout:
  product_count: 1
  duration: 25
random_seed: 1
