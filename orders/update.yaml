# raekit challenge: an order update. order_0 wants three gears on agv1; at 45 s (two gears on the
# tray, the third in hand) its update wants one of the gears and a piston rod instead, on any AGV:
# rework the tray (keep the gear in place, remove the unwanted one, add the piston rod).
time_limit: 500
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
        pose: {xyz: [-0.1, -0.2, 0], rpy: [0, 0, 0]}
      part_2:
        type: gear_part
        pose: {xyz: [0.1, -0.28, 0], rpy: [0, 0, 0]}
  order_0_update_0:
    announcement_condition: time
    announcement_condition_value: 45.0
    shipment_count: 1
    destinations: [any]
    products:
      part_0:
        type: gear_part
        pose: {xyz: [0.1, -0.1, 0], rpy: [0, 0, 0]}
      part_1:
        type: piston_rod_part
        pose: {xyz: [-0.1, 0.0, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      gear_part:
        xyz_start: [0.15, 0.2, 0.0]
        xyz_end: [0.45, 0.2, 0.0]
        num_models_x: 3
        num_models_y: 1
      piston_rod_part:
        xyz_start: [0.2, 0.45, 0.0]
        xyz_end: [0.4, 0.45, 0.0]
        num_models_x: 2
        num_models_y: 1
random_seed: 1
