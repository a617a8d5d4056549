# The paper's Fig. 5: "put the cube on the table", then, as the arm nears the laptop, "don't put it there".
name: put_cube_dont_put_on_laptop
random_seed: 0
duration: 15.0                  # simulated seconds (a slow first plan still leaves time to finish)
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}   # Fetch base on the floor, facing +x
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
  holding: cube                 # optional: this object starts in the gripper (its pose is then ignored)
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}  # where the person giving commands stands
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: laptop, category: laptop, color: gray, size: [0.33, 0.23, 0.02], pose: {xyz: [0.8, 0.2, 0.73], rpy_deg: [0, 0, 15]}}
  - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
language:
  - {time: 0.0, text: "put the cube on the table"}
  - {time: 2.5, text: "don't put it there"}
expect:                          # what a successful run must show (used for metrics)
  place: {object: cube, on: table}
  avoid: [laptop]
  collision_free: true
