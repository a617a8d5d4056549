# The paper's Fig. 1: "move the can on the table", then "stop" while the can is on its way (the
# arm carries it about 35 cm, from about 2.9 s to 4.6 s: "stop" at 3.15 s halts it near 3.6 s,
# 10 cm short of the spot), then "don't put it there": the can goes elsewhere.
name: move_can_stop_dont_put_there
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  # ready: the gripper points down over the front of the table, at (0.55, -0.2, 0.9)
  initial_positions: {shoulder_pan_joint: -0.346, shoulder_lift_joint: -1.208, upperarm_roll_joint: -0.028,
                      elbow_flex_joint: 1.574, forearm_roll_joint: 0.009, wrist_flex_joint: 1.184,
                      wrist_roll_joint: 0.0}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: can, category: can, color: red, size: [0.066, 0.066, 0.12], pose: {xyz: [0.6, -0.5, 0.78]}}
  - {name: book, category: book, color: blue, size: [0.22, 0.3, 0.03], pose: {xyz: [0.72, 0.1, 0.735]}}
language:
  - {time: 0.0, text: "move the can on the table"}
  - {time: 3.15, text: "stop"}
  - {time: 4.8, text: "don't put it there"}
expect:
  place: {object: can, on: table}
  collision_free: true
