# "my left" is the speaker's: they face the robot, so their left is the robot's right (-y).
name: pick_red_on_my_left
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
  - {name: red_robot_left, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.25, 0.745]}}
  - {name: red_robot_right, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.25, 0.745]}}
language:
  - {time: 0.0, text: "pick up the red block on my left"}
expect:
  pick: {object: red_robot_right}
  collision_free: true
