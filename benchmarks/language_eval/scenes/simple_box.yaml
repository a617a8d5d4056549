# A box, a bowl, a bottle and two blue blocks.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: simple_box
description: "A box, a bowl, a bottle and two blue blocks."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: box, category: box, color: brown, size: [0.15, 0.15, 0.12], pose: {xyz: [0.84, 0, 0.78]}}
  - {name: bowl, category: bowl, color: white, size: [0.15, 0.15, 0.06], pose: {xyz: [0.66, 0.32, 0.75]}}
  - {name: block_a, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, -0.15, 0.745]}}
  - {name: block_b, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, -0.36, 0.745]}}
  - {name: bottle, category: bottle, color: green, size: [0.07, 0.07, 0.22], pose: {xyz: [0.64, 0.08, 0.83]}}
language: []
expect: {}
