# bad order: 21 belt parts per cycle and 100 cycles would be 2100 parts on the belt: more than
# raekit builds (limit 2000 parts in all; ARIAC's trials have at most a few hundred)
time_limit: 500
options:
  belt_population_cycles: 100
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    products:
      part_0:
        type: gear_part
        pose: {xyz: [0.1, -0.2, 0]}
belt_models:
  gear_part:
    1.0: {pose: {xyz: [0, 0, 0]}}
    2.0: {pose: {xyz: [0, 0, 0]}}
    3.0: {pose: {xyz: [0, 0, 0]}}
    4.0: {pose: {xyz: [0, 0, 0]}}
    5.0: {pose: {xyz: [0, 0, 0]}}
    6.0: {pose: {xyz: [0, 0, 0]}}
    7.0: {pose: {xyz: [0, 0, 0]}}
    8.0: {pose: {xyz: [0, 0, 0]}}
    9.0: {pose: {xyz: [0, 0, 0]}}
    10.0: {pose: {xyz: [0, 0, 0]}}
    11.0: {pose: {xyz: [0, 0, 0]}}
    12.0: {pose: {xyz: [0, 0, 0]}}
    13.0: {pose: {xyz: [0, 0, 0]}}
    14.0: {pose: {xyz: [0, 0, 0]}}
    15.0: {pose: {xyz: [0, 0, 0]}}
    16.0: {pose: {xyz: [0, 0, 0]}}
    17.0: {pose: {xyz: [0, 0, 0]}}
    18.0: {pose: {xyz: [0, 0, 0]}}
    19.0: {pose: {xyz: [0, 0, 0]}}
    20.0: {pose: {xyz: [0, 0, 0]}}
    21.0: {pose: {xyz: [0, 0, 0]}}
