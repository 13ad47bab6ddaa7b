# A drop box whose corners are given max-first: Gazebo sorts them, so do we (was a bad case).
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
drops:
  drop_regions:
    box:
      frame: agv1::kit_tray_1
      min:
        xyz: [0.4, -0.4, 0.0]
      max:
        xyz: [-0.4, 0.4, 0.5]
      destination:
        xyz: [1, 1, 0.15]
        rpy: [0, 0, 0]
      product_type_to_drop: gear_part
