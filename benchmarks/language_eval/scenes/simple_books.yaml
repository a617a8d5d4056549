# A red book, a silver laptop, a mug, a yellow block and an orange block.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: simple_books
description: "A red book, a silver laptop, a mug, a yellow block and an orange block."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: book, category: book, color: red, size: [0.15, 0.22, 0.03], pose: {xyz: [0.82, -0.25, 0.735]}}
  - {name: laptop, category: laptop, color: silver, size: [0.33, 0.23, 0.02], pose: {xyz: [0.82, 0.22, 0.73]}}
  - {name: mug, category: mug, color: white, size: [0.08, 0.08, 0.1], pose: {xyz: [0.62, 0, 0.77]}}
  - {name: yellow_block, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, -0.38, 0.745]}}
  - {name: orange_block, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, 0.4, 0.745]}}
language: []
expect: {}
