# bad order: YAML anchors make 15 frames of the same 15 models: 225 models to spawn from a
# 40-line file (the limit is 200, so that a short file cannot make the loader allocate without
# bound: a thousand frames of a thousand models would be a million parts)
time_limit: 500
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    products:
      part_0:
        type: gear_part
        pose: {xyz: [0.1, -0.2, 0]}
models_to_spawn:
  frame_a:
    models: &m
      g1: {type: gear_part, pose: {xyz: [0.1, 0.1, 0]}}
      g2: {type: gear_part, pose: {xyz: [0.2, 0.1, 0]}}
      g3: {type: gear_part, pose: {xyz: [0.3, 0.1, 0]}}
      g4: {type: gear_part, pose: {xyz: [0.4, 0.1, 0]}}
      g5: {type: gear_part, pose: {xyz: [0.5, 0.1, 0]}}
      g6: {type: gear_part, pose: {xyz: [0.6, 0.1, 0]}}
      g7: {type: gear_part, pose: {xyz: [0.7, 0.1, 0]}}
      g8: {type: gear_part, pose: {xyz: [0.8, 0.1, 0]}}
      g9: {type: gear_part, pose: {xyz: [0.9, 0.1, 0]}}
      g10: {type: gear_part, pose: {xyz: [0.0, 0.1, 0]}}
      g11: {type: gear_part, pose: {xyz: [0.1, 0.1, 0]}}
      g12: {type: gear_part, pose: {xyz: [0.2, 0.1, 0]}}
      g13: {type: gear_part, pose: {xyz: [0.3, 0.1, 0]}}
      g14: {type: gear_part, pose: {xyz: [0.4, 0.1, 0]}}
      g15: {type: gear_part, pose: {xyz: [0.5, 0.1, 0]}}
  frame_b: {models: *m}
  frame_c: {models: *m}
  frame_d: {models: *m}
  frame_e: {models: *m}
  frame_f: {models: *m}
  frame_g: {models: *m}
  frame_h: {models: *m}
  frame_i: {models: *m}
  frame_j: {models: *m}
  frame_k: {models: *m}
  frame_l: {models: *m}
  frame_m: {models: *m}
  frame_n: {models: *m}
  frame_o: {models: *m}
