# "in" places an object inside an open container: the bowl is a floor and walls (its category's
# shape, `container`; a box is one only when its entry says `shape: container`). The block must end
# on the bowl's floor, within its walls, with no contact on the way in.
name: put_block_in_bowl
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
  - {name: red_block, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, -0.2, 0.745]}}
  - {name: bowl, category: bowl, color: blue, size: [0.24, 0.24, 0.08], pose: {xyz: [0.72, 0.2, 0.76]}}
language:
  - {time: 0.0, text: "pick up the red block and put it in the bowl"}
expect:
  place: {object: red_block, inside: bowl}
  collision_free: true
