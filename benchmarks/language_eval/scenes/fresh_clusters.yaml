# Clusters of orange and blue blocks: a two-by-two square, a line of three, two lone blocks, a block on a book, a mug and a can.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh_clusters
description: "Orange and blue blocks in a square of four, a line of three and alone, with a mug, a can and a book."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: c01, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, 0.3, 0.745]}}
  - {name: c02, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, 0.36, 0.745]}}
  - {name: c03, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.3, 0.745]}}
  - {name: c04, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.36, 0.745]}}
  - {name: c05, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.96, -0.06, 0.745]}}
  - {name: c06, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.96, 0, 0.745]}}
  - {name: c07, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.96, 0.06, 0.745]}}
  - {name: c08, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, -0.38, 0.745]}}
  - {name: c09, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [1.0, 0.42, 0.745]}}
  - {name: c10, category: mug, color: white, size: [0.08, 0.08, 0.1], pose: {xyz: [0.78, -0.15, 0.77]}}
  - {name: c11, category: book, color: blue, size: [0.15, 0.22, 0.03], pose: {xyz: [0.88, -0.38, 0.735]}}
  - {name: c12, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, -0.38, 0.775]}}
  - {name: c13, category: can, color: red, size: [0.066, 0.066, 0.12], pose: {xyz: [0.78, 0.12, 0.78]}}
language: []
expect: {}
