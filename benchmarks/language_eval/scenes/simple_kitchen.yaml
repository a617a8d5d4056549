# A kitchen counter: plate, bowl, mug, bottle, green block; a person stands at the robot's right.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: simple_kitchen
description: "A kitchen counter: plate, bowl, mug, bottle, green block; a person stands at the robot's right."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: plate, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [0.82, -0.2, 0.73]}}
  - {name: bowl, category: bowl, color: blue, size: [0.15, 0.15, 0.06], pose: {xyz: [0.82, 0.18, 0.75]}}
  - {name: mug, category: mug, color: red, size: [0.08, 0.08, 0.1], pose: {xyz: [0.64, 0.32, 0.77]}}
  - {name: bottle, category: bottle, color: green, size: [0.07, 0.07, 0.22], pose: {xyz: [0.64, -0.4, 0.83]}}
  - {name: green_block, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.02, 0.745]}}
  - {name: person, category: person, color: black, size: [0.4, 0.4, 1.7], pose: {xyz: [1.05, -1, 0.85]}}
language: []
expect: {}
