# Three stacks of blocks (two, three and two high), three loose blocks, a box with a block on it and a plate.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh_stacks
description: "Stacks of red, green and blue blocks, loose blocks, a box with a block on it and a plate."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: s01, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, 0.26, 0.745]}}
  - {name: s02, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, 0.26, 0.795]}}
  - {name: s03, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.72, -0.04, 0.745]}}
  - {name: s04, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.72, -0.04, 0.795]}}
  - {name: s05, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.72, -0.04, 0.845]}}
  - {name: s06, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, -0.3, 0.745]}}
  - {name: s07, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, -0.3, 0.795]}}
  - {name: s08, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, 0.2, 0.745]}}
  - {name: s09, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, -0.36, 0.745]}}
  - {name: s10, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.98, 0.02, 0.745]}}
  - {name: s11, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [0.88, 0.42, 0.73]}}
  - {name: s12, category: box, color: brown, size: [0.12, 0.12, 0.1], pose: {xyz: [0.62, 0.05, 0.77]}}
  - {name: s13, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.05, 0.845]}}
language: []
expect: {}
