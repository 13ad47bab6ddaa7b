# raekit challenge: the conveyor as a source for an order still to come. Pulleys come only on
# the belt, in the first minute (two of them); the order that wants one is announced at 90 s,
# long after both have passed the cell. An arm that stores a passing pulley in a bin while it
# has nothing else to do (MethodOptions::stock_spare) fills it; one that waits for the order
# finds no pulley left.
time_limit: 300
options:
  belt_population_cycles: 2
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
        type: gear_part
        pose: {xyz: [-0.1, -0.1, 0], rpy: [0, 0, 0]}
  order_1:
    announcement_condition: time
    announcement_condition_value: 90.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: pulley_part
        pose: {xyz: [0.0, 0.1, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      gear_part:
        xyz_start: [0.15, 0.15, 0]
        xyz_end: [0.45, 0.45, 0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
belt_models:
  pulley_part:
    5.0:
      pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
random_seed: 1
