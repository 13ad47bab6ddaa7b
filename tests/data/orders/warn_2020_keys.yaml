# A 2020-style trial: shelves and aisles are not modelled (warnings), the rest is read.
time_limit: -1
options:
  insert_models_over_bins: true
  insert_models_over_shelves: true
  gazebo_state_logging: true
shelf_layout:
  row_1: ['base', 0, 'base']
  row_2: ['pulley', 'base', 0]
orders:
  order_0:
    announcement_condition: wanted_products
    announcement_condition_value: 1
    shipment_count: 1
    products:
      part_0:
        type: disk_part
        pose:
          xyz: [0.1, 0.1, 0]
          rpy: ['-pi/4 + pi/4', 0, '(1+1)*pi/4']
models_over_bins:
  bin2:
    models:
      disk_part:
        xyz_start: [0.1, 0.1, 0.0]
        xyz_end: [0.5, 0.5, 0.0]
        num_models_x: 3
        num_models_y: 1
  bin9:
    models:
      disk_part:
        xyz_start: [0.1, 0.1, 0.0]
        xyz_end: [0.5, 0.5, 0.0]
        num_models_x: 2
        num_models_y: 2
