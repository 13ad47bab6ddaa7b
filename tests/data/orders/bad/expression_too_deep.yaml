# bad order: an expression nested 40 deep (the evaluator stops at 32: a tiny grammar, bounded)
time_limit: 500
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.1, -0.2, 0]
          rpy: [0, 0, '((((((((((((((((((((((((((((((((((((((((pi))))))))))))))))))))))))))))))))))))))))']
