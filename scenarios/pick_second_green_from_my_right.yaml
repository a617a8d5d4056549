# Perspective and ordinals in clutter: five green blocks in a row (y = 0.28 ... -0.28); the speaker faces the robot, so the speaker's right is the robot's left (+y): green_2 is second from the speaker's right, green_4 second from the robot's right.
name: pick_second_green_from_my_right
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: green_1, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, 0.28, 0.745]}}
  - {name: green_2, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, 0.14, 0.745]}}
  - {name: green_3, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, 0.0, 0.745]}}
  - {name: green_4, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, -0.14, 0.745]}}
  - {name: green_5, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, -0.28, 0.745]}}
  - {name: yellow_1, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.82, 0.22, 0.745]}}
  - {name: yellow_2, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.84, -0.05, 0.745]}}
  - {name: yellow_3, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, -0.25, 0.745]}}
  - {name: red_1, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.08, 0.745]}}
  - {name: red_2, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, 0.12, 0.745]}}
  - {name: red_3, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.78, -0.2, 0.745]}}
language:
  - {time: 0.0, text: "pick up the second green block from my right"}
expect:
  pick: {object: green_2}
  collision_free: true
