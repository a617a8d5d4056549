# Negative selection in clutter (9 blocks in 3 colours and a cup): of the three red blocks, red_2 is the one that is not near the cup.
name: pick_red_not_near_cup_in_clutter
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
  - {name: cup, category: cup, color: white, size: [0.08, 0.08, 0.1], pose: {xyz: [0.78, 0.1, 0.770]}}
  - {name: red_1, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.16, 0.745]}}
  - {name: red_2, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, -0.28, 0.745]}}
  - {name: red_3, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.86, 0.03, 0.745]}}
  - {name: blue_1, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.0, 0.745]}}
  - {name: blue_2, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, 0.28, 0.745]}}
  - {name: blue_3, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, -0.15, 0.745]}}
  - {name: yellow_1, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, 0.3, 0.745]}}
  - {name: yellow_2, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, -0.25, 0.745]}}
  - {name: yellow_3, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.72, -0.08, 0.745]}}
language:
  - {time: 0.0, text: "pick up the red block that isn't near the cup"}
expect:
  pick: {object: red_2}
  collision_free: true
