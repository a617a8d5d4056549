# The paper's "move around obstacle": a tall box stands between the arm and the green block;
# the person guides the hand around it with "move right", "move up", "move left", "move down".
name: move_around_obstacle_guided
random_seed: 0
duration: 20.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: green_block, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.82, 0.1, 0.745]}}
  - {name: tall_box, category: box, color: brown, size: [0.08, 0.3, 0.2], pose: {xyz: [0.66, 0.05, 0.82]}}
language:
  - {time: 0.0, text: "pick up the green block"}
  - {time: 1.0, text: "move right"}
  - {time: 3.5, text: "move up"}
  - {time: 6.0, text: "move left"}
  - {time: 8.5, text: "move down"}
expect:
  pick: {object: green_block}
  collision_free: true
