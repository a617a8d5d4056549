# A three-by-four grid of orange, purple and white blocks of three sizes with three empty places, and a pink cup outside it.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh3_grid
description: "A grid of nine blocks in three colours and three sizes with three gaps, and a pink cup."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: n01, category: block, color: orange, size: [0.07, 0.07, 0.07], pose: {xyz: [0.95, -0.3, 0.755]}}
  - {name: n02, category: block, color: purple, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, -0.1, 0.745]}}
  - {name: n03, category: block, color: orange, size: [0.035, 0.035, 0.035], pose: {xyz: [0.95, 0.3, 0.7375]}}
  - {name: n04, category: block, color: white, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, -0.1, 0.745]}}
  - {name: n05, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.1, 0.745]}}
  - {name: n06, category: block, color: purple, size: [0.07, 0.07, 0.07], pose: {xyz: [0.8, 0.3, 0.755]}}
  - {name: n07, category: block, color: purple, size: [0.035, 0.035, 0.035], pose: {xyz: [0.65, -0.3, 0.7375]}}
  - {name: n08, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, -0.1, 0.745]}}
  - {name: n09, category: block, color: white, size: [0.07, 0.07, 0.07], pose: {xyz: [0.65, 0.1, 0.755]}}
  - {name: n10, category: cup, color: pink, size: [0.07, 0.07, 0.09], pose: {xyz: [1.0, 0.45, 0.765]}}
language: []
expect: {}
