# The tucked-start twin of put_cube_slowly.yaml (issue 17: a user does not choose where the arm is).
# Speed: "slowly" keeps the end effector slow near the objects (the task), not while the arm
# unfolds far from everything (within 0.2 m of the table, where the planner caps it).
name: put_cube_slowly_from_tucked
random_seed: 0
# Longer than the original's 20 s: the unfold from tucked passes 0.4 m under the table top in
# front of it, within 0.2 m of the table, where it is slow too (measured: the task needs ~30 s).
duration: 40.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  # tucked (Fetch's tuck_arm pose): the planner unfolds the arm first
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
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
