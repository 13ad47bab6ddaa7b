# raekit challenge: a flipped part. part_0 must lie upside down: arm2 picks the pulley and hands
# it over to arm1, whose cup takes it by its underside (m_flip, 6 of 6). With --flip-tries 0 it
# is placed upright ("flipping not possible"), keeping its presence point and the bonus (5 of 6).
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
        type: pulley_part
        pose: {xyz: [0.1, -0.1, 0], rpy: ['pi', 0, 0]}
      part_1:
        type: gear_part
        pose: {xyz: [-0.1, -0.15, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      pulley_part:
        xyz_start: [0.3, 0.15, 0.0]
        xyz_end: [0.3, 0.15, 0.0]
        num_models_x: 1
        num_models_y: 1
      gear_part:
        xyz_start: [0.3, 0.45, 0.0]
        xyz_end: [0.3, 0.45, 0.0]
        num_models_x: 1
        num_models_y: 1
random_seed: 1
