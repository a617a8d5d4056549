# A desk: laptop, cup, red block, book, green can.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: simple_desk
description: "A desk: laptop, cup, red block, book, green can."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: laptop, category: laptop, color: gray, size: [0.33, 0.23, 0.02], pose: {xyz: [0.8, 0.2, 0.73]}}
  - {name: cup, category: cup, color: white, size: [0.07, 0.07, 0.09], pose: {xyz: [0.65, -0.1, 0.765]}}
  - {name: red_block, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
  - {name: book, category: book, color: blue, size: [0.15, 0.22, 0.03], pose: {xyz: [0.88, -0.12, 0.735]}}
  - {name: can, category: can, color: green, size: [0.066, 0.066, 0.12], pose: {xyz: [0.62, 0.42, 0.78]}}
language: []
expect: {}
