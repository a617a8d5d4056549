# The tucked-start twin of move_can_stop_dont_put_there.yaml (issue 17: a user does not choose where the arm is).
# The paper's Fig. 1: "move the can on the table", then "stop" while the can is on its way,
# then "don't put it there": the can goes elsewhere.
name: move_can_stop_dont_put_there_from_tucked
random_seed: 0
# The events come 5.1 s later than in the original: from tucked the fingers close on the can at
# 7.7 s instead of 2.6 s (measured, planning latency 0.3 s), so 'stop' still comes mid-carry.
duration: 15.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  # tucked (Fetch's tuck_arm pose): the planner unfolds the arm first
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: can, category: can, color: red, size: [0.066, 0.066, 0.12], pose: {xyz: [0.6, -0.5, 0.78]}}
  - {name: book, category: book, color: blue, size: [0.22, 0.3, 0.03], pose: {xyz: [0.72, 0.1, 0.735]}}
language:
  - {time: 0.0, text: "move the can on the table"}
  - {time: 8.25, text: "stop"}
  - {time: 9.9, text: "don't put it there"}
expect:
  place: {object: can, on: table}
  collision_free: true
