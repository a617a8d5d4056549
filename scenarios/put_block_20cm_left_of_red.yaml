# A metric distance (the paper's Sec. VI example): "put it 20 cm to the left of the red block".
name: put_block_20cm_left_of_red
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
  holding: blue_block
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: blue_block, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, -0.3, 0.745]}}
  - {name: red_block, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.15, 0.745]}}
language:
  - {time: 0.0, text: "put it 20 cm to the left of the red block"}
expect:
  place: {object: blue_block, on: table, near: [0.7, 0.05, 0.745], within_m: 0.03}
  collision_free: true
