# A ring of eight blocks (red, blue, green) around a gray bowl; two yellow blocks, a red block and a green cup outside it.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh_ring
description: "A ring of eight blocks in three colours around a bowl, with four objects outside the ring."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: q01, category: bowl, color: gray, size: [0.15, 0.15, 0.06], pose: {xyz: [0.8, 0, 0.75]}}
  - {name: q02, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.97, 0, 0.745]}}
  - {name: q03, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, 0.12, 0.745]}}
  - {name: q04, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.17, 0.745]}}
  - {name: q05, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, 0.12, 0.745]}}
  - {name: q06, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.63, 0, 0.745]}}
  - {name: q07, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, -0.12, 0.745]}}
  - {name: q08, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, -0.17, 0.745]}}
  - {name: q09, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, -0.12, 0.745]}}
  - {name: q10, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [1.0, -0.4, 0.745]}}
  - {name: q11, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.42, 0.745]}}
  - {name: q12, category: cup, color: green, size: [0.07, 0.07, 0.09], pose: {xyz: [1.0, 0.38, 0.765]}}
  - {name: q13, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, -0.38, 0.745]}}
language: []
expect: {}
