# An ordinal from a side: from the robot's right (-y), green_4 is first and green_3 second.
name: pick_second_green_from_your_right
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
  - {name: green_1, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.3, 0.745]}}
  - {name: green_2, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, 0.12, 0.745]}}
  - {name: green_3, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, -0.08, 0.745]}}
  - {name: green_4, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.28, 0.745]}}
  - {name: blue_1, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.82, 0.25, 0.745]}}
  - {name: yellow_1, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.82, 0.02, 0.745]}}
  - {name: blue_2, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.82, -0.21, 0.745]}}
  - {name: orange_1, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, 0.15, 0.745]}}
  - {name: orange_2, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.58, 0.0, 0.745]}}
  - {name: red_1, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, -0.1, 0.745]}}
language:
  - {time: 0.0, text: "pick up the second green block from your right"}
expect:
  pick: {object: green_3}
  collision_free: true
