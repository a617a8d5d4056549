# Two cups, a can and a plate.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: simple_cups
description: "Two cups, a can and a plate."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: white_cup, category: cup, color: white, size: [0.07, 0.07, 0.09], pose: {xyz: [0.62, -0.25, 0.765]}}
  - {name: red_cup, category: cup, color: red, size: [0.07, 0.07, 0.09], pose: {xyz: [0.7, 0.25, 0.765]}}
  - {name: can, category: can, color: blue, size: [0.066, 0.066, 0.12], pose: {xyz: [0.8, 0, 0.78]}}
  - {name: plate, category: plate, color: yellow, size: [0.2, 0.2, 0.02], pose: {xyz: [0.86, -0.3, 0.73]}}
language: []
expect: {}
