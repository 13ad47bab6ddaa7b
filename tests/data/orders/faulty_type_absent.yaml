# a faulty part of a type not in the trial: ARIAC accepts it and marks nothing (a warning)
time_limit: 500
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 2
    destinations: [agv1, agv2]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.1, -0.2, 0]
          rpy: [0, 0, 'pi/2']
models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.1, 0.1, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
faulty_products:
  - gear_part_1
  - pulley_part_0
