# raekit challenge: dropped parts. A gear carried over the region before agv1's tray (it ends
# at y 2.6, 5 cm before the tray) is dropped (once) into bin 5; the arm recovers it (re-pick
# where the cameras see it, or another gear).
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
        pose: {xyz: [0.0, 0.0, 0], rpy: [0, 0, 0]}
models_over_bins:
  bin5:
    models:
      gear_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        num_models_x: 2
        num_models_y: 2
drops:
  drop_regions:
    before_tray_1:
      frame: world
      min: {xyz: [-0.6, 2.3, 0.8]}
      max: {xyz: [0.9, 2.6, 1.6]}
      destination: {xyz: [-0.3, 1.0, 0.75], rpy: [0, 0, 0]}
      product_type_to_drop: gear_part
random_seed: 1
