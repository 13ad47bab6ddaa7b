# A deadline that the route choice decides (RAE-Plan issue: "the arbitrary choice fails and
# RAE-Plan's does not"). The cell of uncertain_relay.yaml without its uncertainty: agv2 is
# required, the gaskets are in bin 6 (arm1 only) and bin 3 (both arms), so transfer(gasket) is
# m_direct(2) from bin 3 or m_relay(1, 2) from bin 6 through a hand-off in bin 3/4 (two grasps,
# more than twice the time). The disks are in bin 2 (arm2). The time limit lets the direct route
# finish and not the relay: an arbitrary choice of the relay loses the shipment. (74 s since the
# empty transits run at the UR10's limits: the direct route's kit is done at 25 s and the relay's
# first slot at 32 s, and filling stops 45 s before the limit, MethodOptions::time_reserve; at
# 80 s the relay made it too. 80 s since the grasp got quicker, 90 s before.)

time_limit: 74

options:
  insert_models_over_bins: true
  spawn_extra_models: false
  belt_population_cycles: 0

orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv2]
    products:
      part_0:
        type: gasket_part
        pose:
          xyz: [0.1, 0.15, 0]
          rpy: [0, 0, 0]
      part_1:
        type: disk_part
        pose:
          xyz: [-0.12, 0.2, 0]
          rpy: [0, 0, 0]

models_over_bins:
  bin6:
    models:
      gasket_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2
  bin3:
    models:
      gasket_part:
        xyz_start: [0.15, 0.45, 0.0]
        xyz_end: [0.15, 0.45, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 1
        num_models_y: 1
  bin2:
    models:
      disk_part:
        xyz_start: [0.2, 0.2, 0.0]
        xyz_end: [0.4, 0.4, 0.0]
        rpy: [0, 0, 0]
        num_models_x: 2
        num_models_y: 2

random_seed: 1

raekit:
  faulty_fraction: 0.0
  grip_slip_prob: 0.0
  sensor_pos_noise: 0.001
  sensor_rot_noise: 0.01
  belt_speed: 0.2
