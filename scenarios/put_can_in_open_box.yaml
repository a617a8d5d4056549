# An open box: the scenario entry says `shape: container` (a box is closed unless it does), so it is
# a floor and four walls 1 cm thick, and "in" sets the can down on its floor, inside the walls; the
# walls are obstacles the arm and the can keep clear of on the way in and out.
name: put_can_in_open_box
random_seed: 0
duration: 30.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: can, category: can, color: green, size: [0.066, 0.066, 0.12], pose: {xyz: [0.68, 0.22, 0.78]}}
  - {name: box, category: box, color: brown, size: [0.26, 0.22, 0.1], pose: {xyz: [0.7, -0.22, 0.77]},
     shape: container}
language:
  - {time: 0.0, text: "put the green can in the box"}
expect:
  place: {object: can, inside: box}
  collision_free: true
