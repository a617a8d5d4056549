# Two rows of green and red blocks along the table and two yellow blocks between the rows.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: clutter_rows
description: "Two rows of green and red blocks along the table and two yellow blocks between the rows."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.5, 1, 0.72], pose: {xyz: [0.8, 0, 0.36]}}
  - {name: r01, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, 0.36, 0.745]}}
  - {name: r02, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, 0.24, 0.745]}}
  - {name: r03, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, 0.12, 0.745]}}
  - {name: r04, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, 0, 0.745]}}
  - {name: r05, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, -0.12, 0.745]}}
  - {name: r06, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, -0.24, 0.745]}}
  - {name: r07, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, -0.36, 0.745]}}
  - {name: r08, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, 0.3, 0.745]}}
  - {name: r09, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, 0.18, 0.745]}}
  - {name: r10, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, 0.06, 0.745]}}
  - {name: r11, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, -0.06, 0.745]}}
  - {name: r12, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, -0.18, 0.745]}}
  - {name: r13, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, -0.3, 0.745]}}
  - {name: r14, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.77, 0.2, 0.745]}}
  - {name: r15, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.77, -0.2, 0.745]}}
language: []
expect: {}
