# raekit challenge: grip slips. Each grip lets go with probability 0.8 once the cup has carried
# the part 3-40 cm after it took hold (raekit.grip_slip_prob, World): mostly while lifting, so the part falls back into its
# bin (or on the floor), sometimes on the way to the tray. The dropped-part recovery
# (recover_part: m_repick_dropped where the cameras now see the part, or m_fetch_another; after a
# drop on the way, place_part's m_recover) must still fill the three slots. With 0.8 the World's
# draws give slips on every seed 1..3 (seed 2: from the third grip on). Known World defect:
# the physics may go unstable a few seconds after a slipped gear fell (seed 1 at t = 92.9 s).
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
        type: gear_part
        pose: {xyz: [0.1, -0.25, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      gear_part:
        xyz_start: [0.15, 0.15, 0.0]
        xyz_end: [0.45, 0.45, 0.0]
        num_models_x: 3
        num_models_y: 2
  bin4:
    models:
      gear_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        num_models_x: 2
        num_models_y: 2
raekit:
  grip_slip_prob: 0.8
random_seed: 1
