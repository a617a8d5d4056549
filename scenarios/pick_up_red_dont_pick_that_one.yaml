# The paper's Fig. 4: "pick up one of the red objects" reaches for the nearest red object;
# "don't pick up that one" switches to the other red object.
name: pick_up_red_dont_pick_that_one
random_seed: 0
duration: 14.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: red_near, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, -0.15, 0.745]}}
  - {name: red_far, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.78, 0.2, 0.745]}}
  - {name: blue_block, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.0, 0.745]}}
language:
  - {time: 0.0, text: "pick up one of the red objects"}
  - {time: 0.5, text: "don't pick up that one"}
expect:
  pick: {object: red_far}
  collision_free: true
