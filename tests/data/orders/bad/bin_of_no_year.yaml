# bad order: bin17, a bin of no ARIAC year's cell (2020's had the most: bin1..bin16)
time_limit: 500
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    products:
      part_0:
        type: gear_part_red
        pose:
          xyz: [0.1, -0.2, 0]
models_over_bins:
  bin17:
    models:
      gear_part_red:
        xyz_start: [0.1, 0.1, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        num_models_x: 2
        num_models_y: 2
