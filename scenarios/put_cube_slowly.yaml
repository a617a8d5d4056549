# Speed: "slowly" keeps the end effector slow near the objects (here the table: within 0.2 m of it).
name: put_cube_slowly
random_seed: 0
duration: 30.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  # ready: the gripper points down over the front of the table, at (0.55, -0.2, 0.9)
  initial_positions: {shoulder_pan_joint: -0.346, shoulder_lift_joint: -1.208, upperarm_roll_joint: -0.028,
                      elbow_flex_joint: 1.574, forearm_roll_joint: 0.009, wrist_flex_joint: 1.184,
                      wrist_roll_joint: 0.0}
  holding: cube
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
language:
  - {time: 0.0, text: "put the cube on the table slowly"}
expect:
  place: {object: cube, on: table}
  speed_limit: {max_mps: 0.12, near: table, within_m: 0.2}
  collision_free: true
