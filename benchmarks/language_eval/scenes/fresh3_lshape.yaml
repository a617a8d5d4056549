# An L of nine red, blue and yellow blocks: a row of six along the speaker's edge and a leg of three running from its speaker's-left end towards the robot; a plate with a yellow block on it and a blue mug.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh3_lshape
description: "An L of nine blocks in three colours, a plate with a block on it and a mug."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: a01, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, -0.36, 0.745]}}
  - {name: a02, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, -0.24, 0.745]}}
  - {name: a03, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, -0.12, 0.745]}}
  - {name: a04, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, 0.0, 0.745]}}
  - {name: a05, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, 0.12, 0.745]}}
  - {name: a06, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, 0.24, 0.745]}}
  - {name: a07, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.83, -0.36, 0.745]}}
  - {name: a08, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.71, -0.36, 0.745]}}
  - {name: a09, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.59, -0.36, 0.745]}}
  - {name: a10, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [0.7, 0.25, 0.73]}}
  - {name: a11, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.25, 0.765]}}
  - {name: a12, category: mug, color: blue, size: [0.08, 0.08, 0.1], pose: {xyz: [0.62, 0.0, 0.77]}}
language: []
expect: {}
