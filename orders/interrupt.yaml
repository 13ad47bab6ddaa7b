# raekit challenge: order interruption (ARIAC 2019). order_0 wants two gears and a piston rod on
# agv1. As soon as one product an order_1 also wants is on a tray (the first gear), order_1 is
# announced: a later order has priority (docs/domain.md). order_0 pauses after its current
# transfer, order_1 is built on agv2 (agv1 holds order_0's tray) and delivered, then order_0
# resumes on agv1 with the gear already placed.
time_limit: 600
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
        type: gear_part
        pose: {xyz: [-0.1, -0.15, 0], rpy: [0, 0, 0]}
      part_2:
        type: piston_rod_part
        pose: {xyz: [-0.12, 0.0, 0], rpy: [0, 0, 0]}
  order_1:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 1
    destinations: [any]
    products:
      part_0:
        type: gear_part
        pose: {xyz: [0.1, 0.1, 0], rpy: [0, 0, 0]}
      part_1:
        type: gasket_part
        pose: {xyz: [-0.1, 0.12, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin3:
    models:
      gasket_part:
        xyz_start: [0.15, 0.45, 0.0]
        xyz_end: [0.45, 0.45, 0.0]
        num_models_x: 2
        num_models_y: 1
  bin4:
    models:
      gear_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        num_models_x: 2
        num_models_y: 2
      piston_rod_part:
        xyz_start: [0.15, 0.45, 0.0]
        xyz_end: [0.45, 0.45, 0.0]
        num_models_x: 2
        num_models_y: 1
random_seed: 1
