# A red block, a green block and a box.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: simple_two_blocks
description: "A red block, a green block and a box."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: red_block, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, 0.2, 0.745]}}
  - {name: green_block, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, -0.2, 0.745]}}
  - {name: box, category: box, color: brown, size: [0.15, 0.15, 0.1], pose: {xyz: [0.85, 0, 0.77]}}
language: []
expect: {}
