# Orientation: "keep it upright" while carrying a cup.
name: put_cup_upright
random_seed: 0
duration: 14.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  # ready: the gripper points down over the front of the table, at (0.55, -0.2, 0.9)
  initial_positions: {shoulder_pan_joint: -0.346, shoulder_lift_joint: -1.208, upperarm_roll_joint: -0.028,
                      elbow_flex_joint: 1.574, forearm_roll_joint: 0.009, wrist_flex_joint: 1.184,
                      wrist_roll_joint: 0.0}
  holding: cup
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cup, category: cup, color: white, size: [0.07, 0.07, 0.09], pose: {xyz: [0.6, -0.3, 0.765]}}
  - {name: plate, category: plate, color: green, size: [0.2, 0.2, 0.02], pose: {xyz: [0.75, 0.15, 0.73]}}
language:
  - {time: 0.0, text: "put the cup on the plate and keep it upright"}
expect:
  place: {object: cup, on: plate}
  upright: {tolerance_deg: 15}
  collision_free: true
