# A distance in inches: 10 inches = 0.254 m to the robot's right of the green block.
name: put_cube_10_inches_right_of_green
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
  holding: cube
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cube, category: cube, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, -0.3, 0.745]}}
  - {name: green_block, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.15, 0.745]}}
language:
  - {time: 0.0, text: "put the cube 10 inches to the right of the green block"}
expect:
  place: {object: cube, on: table, near: [0.7, -0.104, 0.745], within_m: 0.03}
  collision_free: true
