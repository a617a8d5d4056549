# Clutter (12 blocks in 3 colours, each colour 4 times) and a relative clause: blue_3 is the only blue block next to the plate.
name: pick_blue_next_to_plate_in_clutter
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
  - {name: plate, category: plate, color: white, size: [0.22, 0.22, 0.02], pose: {xyz: [0.84, -0.22, 0.730]}}
  - {name: blue_1, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.28, 0.745]}}
  - {name: blue_2, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.05, 0.745]}}
  - {name: blue_3, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.82, -0.08, 0.745]}}
  - {name: blue_4, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, -0.3, 0.745]}}
  - {name: red_1, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, 0.18, 0.745]}}
  - {name: red_2, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, 0.22, 0.745]}}
  - {name: red_3, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.70, -0.18, 0.745]}}
  - {name: red_4, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, 0.02, 0.745]}}
  - {name: green_1, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.58, 0.05, 0.745]}}
  - {name: green_2, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.3, 0.745]}}
  - {name: green_3, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, 0.12, 0.745]}}
  - {name: green_4, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, -0.3, 0.765]}}
language:
  - {time: 0.0, text: "pick up the blue block that is next to the plate"}
expect:
  pick: {object: blue_3}
  collision_free: true
