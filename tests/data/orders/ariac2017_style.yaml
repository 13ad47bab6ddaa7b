# A 2017-style trial (kit_count, parts, wanted_parts, belt_parts, faulty_parts, part_type_to_drop)
# written for raekit's tests.
time_limit: 300
options:
  belt_population_cycles: 2
  model_type_aliases:
    order_part1: gear_part
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    kit_count: 1
    parts:
      part_0:
        type: order_part1
        pose:
          xyz: [0.1, 0.1, 0]
          rpy: [0, 0, 0]
  order_1:
    announcement_condition: wanted_parts
    announcement_condition_value: 1
    parts:
      part_0:
        type: pulley_part
        pose:
          xyz: [0, 0, 0]
          rpy: ['pi', 0, 0]
models_over_bins:
  bin4:
    models:
      order_part1:
        xyz_start: [0.1, 0.1, 0.0]
        xyz_end: [0.5, 0.1, 0.0]
        num_models_x: 3
        num_models_y: 1
belt_parts:
  pulley_part:
    5.0:
      pose:
        xyz: [0, 0, 0.1]
        rpy: [0, 0, 0]
  gear_part:
    2.5:
      pose:
        xyz: [0, 0.1, 0.1]
        rpy: [0, 0, 0]
models_to_spawn:
  world:
    models:
      spare_gear:
        type: gear_part
        pose:
          xyz: [1.0, 2.0, 0.9]
faulty_parts:
  - gear_part_2
  - gear_part_2
  - gear_part_9
drops:
  drop_regions:
    over_bin4:
      min:
        xyz: [-0.1, -0.1, 0.0]
      max:
        xyz: [0.1, 0.1, 0.3]
      destination:
        xyz: [0, 0, 0.1]
      part_type_to_drop: order_part1
raekit:
  faulty_fraction: 0.25
  belt_jitter: 0.5
  default_engine: rae-plan
