# raekit challenge: faulty parts. Two gears for agv1; the first gear of bin5 is faulty (only the
# quality-control sensor over the tray can tell): it must be thrown away and replaced.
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
        type: gear_part
        pose: {xyz: [-0.1, -0.2, 0], rpy: [0, 0, 'pi/2']}
models_over_bins:
  bin5:
    models:
      gear_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        num_models_x: 2
        num_models_y: 2
faulty_products:
  - gear_part_15  # ARIAC's name (random_seed 1) of the first gear of bin5 (raekit parts)
random_seed: 1
