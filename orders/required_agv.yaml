# raekit challenge: a required AGV. The shipment must go on agv2 (arm2's side); the gasket is in
# bin 6, which only arm1 reaches: hand it over through bin 3/4 (relay) or use the other gasket.
time_limit: 500
options:
  belt_population_cycles: 0
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv2]
    products:
      part_0:
        type: gasket_part
        pose: {xyz: [0.1, 0.15, 0], rpy: [0, 0, 0]}
      part_1:
        type: disk_part
        pose: {xyz: [-0.12, 0.2, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin6:
    models:
      gasket_part:
        xyz_start: [0.3, 0.2, 0.0]
        xyz_end: [0.3, 0.2, 0.0]
        num_models_x: 1
        num_models_y: 1
  bin2:
    models:
      disk_part:
        xyz_start: [0.3, 0.3, 0.0]
        xyz_end: [0.3, 0.3, 0.0]
        num_models_x: 1
        num_models_y: 1
random_seed: 1
