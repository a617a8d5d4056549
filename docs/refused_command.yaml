# A conversation with a command the robot refuses and one it cannot carry out (for the replay's
# screenshot and its test): "put it on the table" with nothing held and nothing said before is not
# understood, the blue block is out of reach, the red block is picked up.
name: refused_and_failed_commands
random_seed: 0
duration: 9.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.6, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: red_block, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.2, 0.745]}}
  - {name: blue_block, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [1.3, 0.75, 0.745]}}
language:
  - {time: 0.0, text: "put it on the table"}
  - {time: 1.0, text: "pick up the blue block"}
  - {time: 3.0, text: "pick up the red block"}
expect:
  pick: {object: red_block}
  collision_free: true
