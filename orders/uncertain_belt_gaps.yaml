# Wait for the belt, or relay from the other side? agv1's kit (arm1) needs three gears. Gears
# come on the belt every 30 s with 4 s (std dev) of arrival jitter, so for about half of each
# cycle no gear is on its way to arm1; three more sit in bin 1, which only arm2 reaches. The order
# is announced at 70 s, when the agent has seen two belt gears and its belt prior (learned from
# the belt camera: docs/rae_plan.md) expects the next ones. With no belt gear in arm1's reach,
# transfer can wait for the next one (m_direct(1) through m_await_belt) or have arm2 fetch one
# from bin 1 and hand it over (m_relay(2, 1)): which is cheaper depends on when the next gear
# comes, which RAE-Plan's rollouts sample from that prior. Grips slip with probability 0.05, 10%
# of the parts are faulty.

time_limit: 600

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 20

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 70.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: gear_part
        pose:
          xyz: [0.1, -0.2, 0]
          rpy: [0, 0, 0]
      part_1:
        type: gear_part
        pose:
          xyz: [-0.1, -0.2, 0]
          rpy: [0, 0, 0]
      part_2:
        type: gear_part
        pose:
          xyz: [0.0, 0.15, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin1:
    models:
      gear_part:
        xyz_start: [0.15, 0.3, 0.0]
        xyz_end: [0.45, 0.3, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 3
        num_models_y: 1

belt_models:
  gear_part:
    30.0:
      pose:
        xyz: [0.0, 0.0, 0.0]
        rpy: [0, 0, 0]

random_seed: 1

# Uncertainty turned up for the RAE vs RAE-Plan evaluation (scripts/evaluate).
raekit:
  faulty_fraction: 0.1
  grip_slip_prob: 0.05
  sensor_pos_noise: 0.001
  sensor_rot_noise: 0.01
  belt_speed: 0.2
  belt_jitter: 4.0
