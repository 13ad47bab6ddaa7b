# raekit challenge: a heavy part from the belt. The pulley (0.6 kg) exists only on the conveyor
# (a new one every 10 s): gripped there, the belt drags it until it is lifted clear, so the grasp
# (approach, retreat) must be quick enough that it neither tows the arm nor slides off-centre.
time_limit: 300
options:
  belt_population_cycles: 4
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0.0
    shipment_count: 1
    destinations: [agv1]
    products:
      part_0:
        type: pulley_part
        pose: {xyz: [0.1, -0.1, 0], rpy: [0, 0, 0]}
belt_models:
  pulley_part:
    10.0:
      pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
random_seed: 1
